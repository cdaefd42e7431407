// Properties of the no_refill tank over random torques and trajectories (rapidcheck).
#include <gtest/gtest.h>

#include "tick_checked.hpp"
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "tank/configured_tank.hpp"
#include "tank/energy_tank.hpp"
#include "tank/multi_port_tank.hpp"

namespace etank::tank {
namespace {

struct Step {
  std::vector<double> torque_nm;
  std::vector<double> displacement_rad;
};

// Values in a physically plausible range, built from integers so shrinking gives readable cases.
rc::Gen<double> bounded(double scale) {
  return rc::gen::map(rc::gen::inRange(-1000, 1001), [scale](int v) { return scale * v / 1000.0; });
}

rc::Gen<std::vector<Step>> trajectory(int dofs) {
  const auto step = rc::gen::build<Step>(
      rc::gen::set(&Step::torque_nm, rc::gen::container<std::vector<double>>(dofs, bounded(50.0))),
      rc::gen::set(&Step::displacement_rad, rc::gen::container<std::vector<double>>(dofs, bounded(0.2))));
  return rc::gen::container<std::vector<Step>>(step);
}

RC_GTEST_PROP(TankProperties, NoRefillLevelNeverRisesSpentNeverFallsAndTheyAddUpToE0, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const double e0 = *rc::gen::map(rc::gen::inRange(1, 100000), [](int v) { return v / 100.0; });
  const auto steps = *trajectory(dofs);
  TankConfig config;
  config.initial_energy_j = e0;
  EnergyTank tank(config);
  std::vector<double> gated(dofs);
  for (const auto& step : steps) {
    const double level_before = tank.level();
    const double spent_before = tank.spent();
    passed(tank.gate(step.torque_nm, gated));
    energy_of(tank.update_with_displacement(gated, step.displacement_rad));
    RC_ASSERT(tank.level() <= level_before);
    RC_ASSERT(tank.spent() >= spent_before);
    RC_ASSERT(std::abs(tank.level() + tank.spent() - e0) <= 1e-9 * (1.0 + tank.spent()));
  }
}

RC_GTEST_PROP(TankProperties, AfterDepletionEveryGatedTorqueIsZero, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const double eps = *rc::gen::map(rc::gen::inRange(0, 100), [](int v) { return v / 100.0; });
  const auto steps = *trajectory(dofs);
  TankConfig config;
  config.initial_energy_j = eps + 0.5;
  config.threshold_j = eps;
  EnergyTank tank(config);
  std::vector<double> gated(dofs);
  bool was_depleted = false;
  for (const auto& step : steps) {
    const bool open = passed(tank.gate(step.torque_nm, gated));
    if (was_depleted) {
      RC_ASSERT(!open);
      for (double w : gated) RC_ASSERT(w == 0.0);
    }
    energy_of(tank.update_with_displacement(gated, step.displacement_rad));
    was_depleted = was_depleted || tank.depleted();
  }
}

RC_GTEST_PROP(TankProperties, ExactRuleKeepsTheBookBalancedAndRespectsMaxEnergy, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const auto steps = *trajectory(dofs);
  TankConfig config;
  config.initial_energy_j = 10.0;
  config.rule = UpdateRule::exact;
  config.max_energy_j = 12.0;
  EnergyTank tank(config);
  for (const auto& step : steps) {
    energy_of(tank.update_with_displacement(step.torque_nm, step.displacement_rad));
    RC_ASSERT(tank.level() <= 12.0 + 1e-12);
    RC_ASSERT(std::abs(tank.level() - (10.0 - tank.spent() + tank.refilled())) <= 1e-9 * (1.0 + tank.spent()));
  }
}

// ---- Every variant of issue 18, the same properties ----------------------------------------------------

struct VelocityStep {
  std::vector<double> torque_nm;
  std::vector<double> velocity_rad_s;  // at the interval's start
  std::vector<double> deviation_rad;   // Δq − q̇T: what the velocity does not predict
};

constexpr double kInterval = 0.01;  // T [s]

rc::Gen<std::vector<VelocityStep>> velocity_trajectory(int dofs) {
  const auto step = rc::gen::build<VelocityStep>(
      rc::gen::set(&VelocityStep::torque_nm, rc::gen::container<std::vector<double>>(dofs, bounded(50.0))),
      rc::gen::set(&VelocityStep::velocity_rad_s, rc::gen::container<std::vector<double>>(dofs, bounded(5.0))),
      rc::gen::set(&VelocityStep::deviation_rad, rc::gen::container<std::vector<double>>(dofs, bounded(1e-3))));
  return rc::gen::container<std::vector<VelocityStep>>(step);
}

// A random variant: band (0 or not), profile, power limit (or none), threshold.
rc::Gen<TankConfig> variant_config() {
  return rc::gen::apply(
      [](int e0_cj, int eps_cj, int band_cj, bool cosine, int limit_w) {
        TankConfig c;
        c.threshold_j = eps_cj / 100.0;
        c.initial_energy_j = c.threshold_j + e0_cj / 100.0;
        c.smooth_band_j = band_cj / 100.0;
        c.smooth_profile = cosine ? GateProfile::cosine : GateProfile::linear;
        if (limit_w > 0) c.power_limit_w = static_cast<double>(limit_w);
        return c;
      },
      rc::gen::inRange(1, 2000), rc::gen::inRange(0, 100), rc::gen::element(0, 0, 10, 50, 300),
      rc::gen::arbitrary<bool>(), rc::gen::element(0, 0, 1, 20, 500));
}

double norm(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

RC_GTEST_PROP(TankVariantProperties, NoRefillBooksExactLevelFallsSpentRisesZeroAfterDepletionOutflowBounded, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const TankConfig config = *variant_config();
  const auto steps = *velocity_trajectory(dofs);
  EnergyTank tank(config);
  std::vector<double> gated(dofs), dq(dofs);
  bool was_depleted = false;
  for (const auto& step : steps) {
    const double level_before = tank.level();
    const double spent_before = tank.spent();
    const bool open = passed(tank.gate(step.torque_nm, step.velocity_rad_s, gated));
    if (was_depleted) {
      RC_ASSERT(!open);
      for (double w : gated) RC_ASSERT(w == 0.0);
    }
    for (int i = 0; i < dofs; ++i) dq[i] = step.velocity_rad_s[i] * kInterval + step.deviation_rad[i];
    const double outflow = energy_of(tank.update_with_displacement(gated, dq));
    RC_ASSERT(tank.level() <= level_before);
    RC_ASSERT(tank.spent() >= spent_before);
    const auto& books = tank.books();
    RC_ASSERT(books.change_quanta() + books.spent_quanta() - books.refilled_quanta() == 0);
    RC_ASSERT(books.refilled_quanta() == 0);
    RC_ASSERT(tank.level() == config.initial_energy_j + tank.level_change_j());
    if (config.power_limit_w) {
      // gate_shaping.hpp: w̄ᵀΔq − P_max T <= ‖w̄‖ ‖Δq − q̇T‖ (plus the books' rounding up, < 1e-15 J here).
      const double bound = *config.power_limit_w * kInterval + norm(gated) * norm(step.deviation_rad);
      RC_ASSERT(outflow <= bound * (1.0 + 1e-12) + 1e-15);
    }
    was_depleted = was_depleted || tank.depleted();
  }
}

RC_GTEST_PROP(TankVariantProperties, AZeroBandIsTheHardGateBitForBit, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const double eps = *rc::gen::map(rc::gen::inRange(0, 100), [](int v) { return v / 100.0; });
  const auto steps = *trajectory(dofs);
  TankConfig config;
  config.initial_energy_j = eps + 0.5;
  config.threshold_j = eps;
  config.smooth_band_j = 0.0;
  config.smooth_profile = *rc::gen::element(GateProfile::linear, GateProfile::cosine);
  EnergyTank tank(config);
  std::vector<double> gated(dofs);
  for (const auto& step : steps) {
    const bool open = passed(tank.gate(step.torque_nm, gated));
    // The paper's gate, written out: w̄ = w if e > ε else 0.
    const bool paper_open = tank.level() > eps;
    RC_ASSERT(open == paper_open);
    for (int i = 0; i < dofs; ++i) {
      const double paper = paper_open ? step.torque_nm[i] : 0.0;
      RC_ASSERT(std::memcmp(&gated[i], &paper, sizeof paper) == 0);
    }
    energy_of(tank.update_with_displacement(gated, step.displacement_rad));
  }
}

RC_GTEST_PROP(TankVariantProperties, RefillStopAndEmaxHoldAndTheBooksStayExact, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const auto steps = *trajectory(dofs);
  TankConfig config;
  config.initial_energy_j = 10.0;
  config.rule = UpdateRule::exact;
  config.max_energy_j = 12.0;
  config.refill_stop_j = *rc::gen::map(rc::gen::inRange(1, 120), [](int v) { return v / 10.0; });
  EnergyTank tank(config);
  for (const auto& step : steps) {
    const double level_before = tank.level();
    const double refilled_before = tank.refilled();
    energy_of(tank.update_with_displacement(step.torque_nm, step.displacement_rad));
    if (level_before >= *config.refill_stop_j) RC_ASSERT(tank.refilled() == refilled_before);
    RC_ASSERT(tank.level() <= 12.0 + 1e-12);
    const auto& books = tank.books();
    RC_ASSERT(books.change_quanta() + books.spent_quanta() - books.refilled_quanta() == 0);
  }
}

// energy_tank.hpp, band level: inside a band the profile reads a level tracked in double, within 3 ulp of the
// largest of the levels before and after the interval and ε + b, plus 2⁻⁶⁴ J, of the exact level, and
// re-anchored to the books every interval. So over any trajectory (refills too) the factor lies between σ a
// little below and a little above the exact level (σ is monotone); its ends are the exact level's own.
// 1e-15: the depth's own roundings (1/b precomputed, the subtraction of ½), ≤ 3 ulps times σ' ≤ π/2.
RC_GTEST_PROP(TankVariantProperties, InsideABandTheFactorReadsALevelWithinItsStatedBoundOfTheExactOne, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const auto steps = *trajectory(dofs);
  TankConfig config;
  config.threshold_j = *rc::gen::element(0.0, 0.3, 1e3);
  config.smooth_band_j = *rc::gen::element(0.5, 7.0, 1e-3, 40.0);
  config.initial_energy_j = config.threshold_j + config.smooth_band_j * *rc::gen::element(0.5, 1.0, 3.0);
  config.smooth_profile = *rc::gen::element(GateProfile::linear, GateProfile::cosine);
  if (*rc::gen::arbitrary<bool>()) config.rule = UpdateRule::exact;
  EnergyTank tank(config);
  const double eps = config.threshold_j, band = config.smooth_band_j;
  std::vector<double> gated(dofs);
  double previous_level = tank.level();
  for (const auto& step : steps) {
    const double level = tank.level();
    // 2⁻⁵⁰·x >= 4 ulp(x) >= 3 ulp(x) + margin; 2⁻⁶³ J >= 2⁻⁶⁴ J.
    const double bound =
        std::max({std::fabs(previous_level), std::fabs(level), eps + band}) * 0x1p-50 + 0x1p-63;
    const double low = level_gate_factor(level - bound, eps, band, config.smooth_profile);
    const double high = level_gate_factor(level + bound, eps, band, config.smooth_profile);
    passed(tank.gate(step.torque_nm, gated));
    const double factor = tank.gate_factor();
    RC_ASSERT(factor >= low - 1e-15);
    RC_ASSERT(factor <= high + 1e-15);
    if (level <= eps) RC_ASSERT(factor == 0.0);
    if (level >= eps + band) RC_ASSERT(factor == 1.0);
    previous_level = level;
    energy_of(tank.update_with_displacement(gated, step.displacement_rad));
  }
}

RC_GTEST_PROP(TankVariantProperties, OnePortTankIsAnEnergyTankBitForBit, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  TankConfig config = *variant_config();
  const bool exact = *rc::gen::arbitrary<bool>();
  if (exact) {
    config.rule = UpdateRule::exact;
    config.max_energy_j = config.initial_energy_j + 1.0;
  }
  // The single tank's limit is the port's: the same factor, computed the same way.
  const std::optional<double> limit = config.power_limit_w;
  TankConfig shared = config;
  shared.power_limit_w.reset();
  const auto steps = *velocity_trajectory(dofs);
  EnergyTank single(config);
  MultiPortTank multi(shared, {{"all", static_cast<std::size_t>(dofs), limit}});
  std::vector<double> a(dofs), b(dofs), dq(dofs);
  for (const auto& step : steps) {
    passed(single.gate(step.torque_nm, step.velocity_rad_s, a));
    passed(multi.gate(step.torque_nm, step.velocity_rad_s, b));
    RC_ASSERT(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
    for (int i = 0; i < dofs; ++i) dq[i] = step.velocity_rad_s[i] * kInterval + step.deviation_rad[i];
    RC_ASSERT(energy_of(single.update_with_displacement(a, dq)) == energy_of(multi.update_with_displacement(b, dq)));
    RC_ASSERT(single.level() == multi.level());
    RC_ASSERT(single.books().spent_quanta() == multi.books().spent_quanta());
    RC_ASSERT(single.books().refilled_quanta() == multi.books().refilled_quanta());
  }
}

// The configuration an environment selects: a tank with one port, whichever of the total and the port's
// limit is set (or both), gives the plain tank's factors and books bit for bit, so `--tank-ports NAME:N` over
// every joint changes nothing but the logs' port columns.
RC_GTEST_PROP(TankVariantProperties, AConfiguredOnePortTankIsThePlainTankBitForBitWhicheverLimitIsSet, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  TankConfig config = *variant_config();
  if (*rc::gen::arbitrary<bool>()) {
    config.rule = UpdateRule::exact;
    config.max_energy_j = config.initial_energy_j + 1.0;
  }
  // Where the limit goes: 0 the total, 1 the port, 2 both (the port's looser: the total's binds).
  const int placement = *rc::gen::inRange(0, 3);
  TankConfig shared = config;
  std::optional<double> port_limit;
  if (config.power_limit_w && placement == 1) {
    shared.power_limit_w.reset();
    port_limit = config.power_limit_w;
  } else if (config.power_limit_w && placement == 2) {
    port_limit = 2.0 * *config.power_limit_w;
  }
  ConfiguredTank plain(config);
  ConfiguredTank one_port(shared, {{"all", static_cast<std::size_t>(dofs), port_limit}});
  RC_ASSERT(one_port.port_count() == 1u);
  const auto steps = *velocity_trajectory(dofs);
  std::vector<double> factor_a(dofs), factor_b(dofs), a(dofs), b(dofs), dq(dofs);
  for (const auto& step : steps) {
    passed(plain.gate_factors(step.torque_nm, step.velocity_rad_s, factor_a));
    passed(one_port.gate_factors(step.torque_nm, step.velocity_rad_s, factor_b));
    RC_ASSERT(std::memcmp(factor_a.data(), factor_b.data(), factor_a.size() * sizeof(double)) == 0);
    for (int i = 0; i < dofs; ++i) {
      a[i] = factor_a[i] * step.torque_nm[i];
      b[i] = factor_b[i] * step.torque_nm[i];
      dq[i] = step.velocity_rad_s[i] * kInterval + step.deviation_rad[i];
    }
    RC_ASSERT(energy_of(plain.update_with_displacement(a, dq)) == energy_of(one_port.update_with_displacement(b, dq)));
    RC_ASSERT(plain.level() == one_port.level());
    RC_ASSERT(plain.books().spent_quanta() == one_port.books().spent_quanta());
    RC_ASSERT(plain.books().refilled_quanta() == one_port.books().refilled_quanta());
    RC_ASSERT(one_port.port_books(0).spent_quanta() == one_port.books().spent_quanta());
  }
}

RC_GTEST_PROP(TankVariantProperties, MultiPortBooksAddUpExactlyAndEveryPortAndTheTotalAreBounded, ()) {
  const int ports = *rc::gen::inRange(1, 4);
  const int dofs_per_port = *rc::gen::inRange(1, 4);
  TankConfig shared = *variant_config();
  std::vector<TankPort> port_configs;
  for (int p = 0; p < ports; ++p) {
    port_configs.push_back({"port" + std::to_string(p), static_cast<std::size_t>(dofs_per_port),
                            *rc::gen::element(std::optional<double>{}, std::optional<double>{5.0})});
  }
  MultiPortTank tank(shared, port_configs);
  const int dofs = ports * dofs_per_port;
  const auto steps = *velocity_trajectory(dofs);
  std::vector<double> gated(dofs), dq(dofs);
  bool was_depleted = false;
  for (const auto& step : steps) {
    const double level_before = tank.level();
    const double spent_before = tank.spent();
    std::vector<double> port_spent_before(ports);
    for (int p = 0; p < ports; ++p) port_spent_before[p] = tank.port_spent(p);
    passed(tank.gate(step.torque_nm, step.velocity_rad_s, gated));
    if (was_depleted) for (double w : gated) RC_ASSERT(w == 0.0);
    for (int i = 0; i < dofs; ++i) dq[i] = step.velocity_rad_s[i] * kInterval + step.deviation_rad[i];
    energy_of(tank.update_with_displacement(gated, dq));
    RC_ASSERT(tank.level() <= level_before);
    EnergyBooks::Quanta port_sum = 0;
    for (int p = 0; p < ports; ++p) {
      RC_ASSERT(tank.port_spent(p) >= port_spent_before[p]);
      port_sum += tank.port_books(p).spent_quanta();
      if (port_configs[p].power_limit_w) {
        std::vector<double> w_p(gated.begin() + p * dofs_per_port, gated.begin() + (p + 1) * dofs_per_port);
        std::vector<double> d_p(step.deviation_rad.begin() + p * dofs_per_port,
                                step.deviation_rad.begin() + (p + 1) * dofs_per_port);
        const double bound = *port_configs[p].power_limit_w * kInterval + norm(w_p) * norm(d_p);
        RC_ASSERT(tank.port_spent(p) - port_spent_before[p] <= bound * (1.0 + 1e-9) + 1e-12);
      }
    }
    RC_ASSERT(port_sum == tank.books().spent_quanta());
    if (shared.power_limit_w) {  // the total's bound, over all ports: Σ_p ‖w̄_p‖‖d_p‖ <= ‖w̄‖‖d‖
      const double bound = *shared.power_limit_w * kInterval + norm(gated) * norm(step.deviation_rad);
      RC_ASSERT(tank.spent() - spent_before <= bound * (1.0 + 1e-9) + 1e-12);
    }
    const auto& books = tank.books();
    RC_ASSERT(books.change_quanta() + books.spent_quanta() - books.refilled_quanta() == 0);
    was_depleted = was_depleted || tank.depleted();
  }
}

}  // namespace
}  // namespace etank::tank
