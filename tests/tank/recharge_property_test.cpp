// The recharging tank (tank/energy_tank.hpp: recharging) over random torques, displacements, variants, ports and
// window lengths (rapidcheck): the window bound, the charge's own bound, exact books, and the plain tank bit for
// bit when the recharge is off.
#include <gtest/gtest.h>

#include "tick_checked.hpp"
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <vector>

#include "tank/configured_tank.hpp"
#include "tank/energy_books.hpp"
#include "tank/energy_tank.hpp"

namespace etank::tank {
namespace {

using Quanta = EnergyBooks::Quanta;

struct Tick {
  std::vector<double> torque_nm;
  std::vector<double> velocity_rad_s;  // at the interval's start: what a power limit reads
  std::vector<double> displacement_rad;
};

rc::Gen<double> bounded(double scale) {
  return rc::gen::map(rc::gen::inRange(-1000, 1001), [scale](int v) { return scale * v / 1000.0; });
}

rc::Gen<std::vector<Tick>> ticks(int dofs) {
  const auto vector = [dofs](double scale) { return rc::gen::container<std::vector<double>>(dofs, bounded(scale)); };
  return rc::gen::container<std::vector<Tick>>(
      rc::gen::build<Tick>(rc::gen::set(&Tick::torque_nm, vector(50.0)), rc::gen::set(&Tick::velocity_rad_s, vector(5.0)),
                           rc::gen::set(&Tick::displacement_rad, vector(0.05))));
}

// Any variant beside the recharge: either rule (e_max is there anyway), band, profile, power limit, refill stop.
rc::Gen<TankConfig> recharging_config() {
  return rc::gen::apply(
      [](int e0_cj, int headroom_cj, int eps_cj, int band_cj, bool exact, bool cosine, int limit_w, bool stop,
         int recharge_dw) {
        TankConfig c;
        c.threshold_j = eps_cj / 100.0;
        c.initial_energy_j = c.threshold_j + e0_cj / 100.0;
        c.max_energy_j = c.initial_energy_j + headroom_cj / 100.0;
        c.rule = exact ? UpdateRule::exact : UpdateRule::no_refill;
        c.smooth_band_j = band_cj / 100.0;
        c.smooth_profile = cosine ? GateProfile::cosine : GateProfile::linear;
        if (limit_w > 0) c.power_limit_w = static_cast<double>(limit_w);
        if (exact && stop) c.refill_stop_j = c.threshold_j + 0.5 * (*c.max_energy_j - c.threshold_j);
        c.recharge_w = recharge_dw / 10.0;
        return c;
      },
      rc::gen::inRange(1, 2000), rc::gen::inRange(0, 2000), rc::gen::inRange(0, 100), rc::gen::element(0, 0, 10, 50),
      rc::gen::arbitrary<bool>(), rc::gen::arbitrary<bool>(), rc::gen::element(0, 0, 1, 20, 500),
      rc::gen::arbitrary<bool>(), rc::gen::inRange(1, 5000));
}

// The plain tank (no ports) or two ports over the dofs: the recharge is the tanks' shared rule.
std::vector<TankPort> ports_over(int dofs, bool ported) {
  if (!ported || dofs < 2) return {};
  return {{"a", static_cast<std::size_t>(dofs / 2), std::nullopt},
          {"b", static_cast<std::size_t>(dofs - dofs / 2), std::nullopt}};
}

// One tick as a torque loop runs it: the gate (with q̇ when a power limit needs it), then the update.
void run_tick(ConfiguredTank& tank, const Tick& tick, std::vector<double>& factor, std::vector<double>& gated) {
  passed(tank.gate_factors(tick.torque_nm, tick.velocity_rad_s, factor));
  for (std::size_t i = 0; i < gated.size(); ++i) gated[i] = factor[i] * tick.torque_nm[i];
  energy_of(tank.update_with_displacement(gated, tick.displacement_rad));
}

double joules(Quanta q) { return EnergyBooks::to_joules(q); }

// The bound: over every window of W seconds the energy that leaves through the ports (ê minus the
// ports' accepted refills) is at most e_max − e_end + P_in·W, and e_end never falls below ε − one tick's outflow,
// so at most e_max + P_in·W wherever the level stays >= 0.
RC_GTEST_PROP(RechargeProperties, EnergyOutOverEveryWindowIsAtMostEmaxPlusPinW, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const TankConfig config = *recharging_config();
  const double period_s = *rc::gen::element(0.001, 0.002, 0.01, 0.05);
  ConfiguredTank tank(config, ports_over(dofs, *rc::gen::arbitrary<bool>()), period_s);
  const auto trajectory = *ticks(dofs);
  const double e_max = *config.max_energy_j;
  const Quanta capacity_quanta =  // e_max − e0 in quanta, as the charger rounds it (detail/charger.hpp)
      EnergyBooks::inflow_unchecked(e_max).quanta - EnergyBooks::outflow_unchecked(config.initial_energy_j).quanta;
  // After tick k (k = 0: before any): the books and the level, exact.
  std::vector<Quanta> spent{0}, port_refilled{0}, change{0};
  std::vector<double> level{tank.level()}, largest_outflow{0.0};
  std::vector<double> factor(dofs), gated(dofs);
  for (const Tick& tick : trajectory) {
    const Quanta spent_before = tank.books().spent_quanta();
    run_tick(tank, tick, factor, gated);
    const EnergyBooks& b = tank.books();
    const Quanta recharged = tank.recharged_quanta();
    spent.push_back(b.spent_quanta());
    port_refilled.push_back(b.refilled_quanta() - recharged);
    change.push_back(b.change_quanta());
    level.push_back(tank.level());
    largest_outflow.push_back(std::max(largest_outflow.back(), joules(b.spent_quanta() - spent_before)));
    RC_ASSERT(b.change_quanta() == b.refilled_quanta() - b.spent_quanta());  // the books' identity
    // The charge never takes the exact level past e_max (its quanta); level() rounds it, twice (energy_tank.hpp).
    // The exact rule's own saturation works in doubles, so only the no_refill rule is held to the quantum.
    RC_ASSERT(tank.level() <= e_max * (1.0 + 1e-15));
    if (config.rule == UpdateRule::no_refill) RC_ASSERT(b.change_quanta() <= capacity_quanta);
    RC_ASSERT(tank.recharged() <= config.recharge_w * period_s * static_cast<double>(level.size() - 1) * (1 + 1e-12));
  }
  const std::size_t n = level.size() - 1;
  const std::size_t window_ticks = *rc::gen::inRange<std::size_t>(1, std::max<std::size_t>(n, 1) + 1);
  // Rounding: the quanta are exact; only their conversion to joules and P_in·W round (relative 2⁻⁵²).
  const double slack_j = 1e-12 * (e_max + config.recharge_w * period_s * static_cast<double>(n) + 1.0);
  for (std::size_t start = 0; start + window_ticks <= n; ++start) {
    const std::size_t end = start + window_ticks;
    const double out_j = joules((spent[end] - spent[start]) - (port_refilled[end] - port_refilled[start]));
    const double window_s = period_s * static_cast<double>(window_ticks);
    RC_ASSERT(out_j <= e_max - level[end] + config.recharge_w * window_s + slack_j);
    RC_ASSERT(level[end] >= config.threshold_j - largest_outflow[end] - slack_j);  // the overshoot, at most a tick's
    if (level[end] >= 0.0) RC_ASSERT(out_j <= e_max + config.recharge_w * window_s + slack_j);
  }
}

// P_in = 0: whatever the tick period, every variant, rule and port layout is the tank without a recharge, bit
// for bit (the factors, the update's energy, every book), and it books no recharge.
RC_GTEST_PROP(RechargeProperties, WithTheRechargeOffTheTankIsThePlainTankBitForBit, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  TankConfig config = *recharging_config();
  config.recharge_w = 0.0;
  if (config.rule == UpdateRule::no_refill) config.max_energy_j.reset();  // e_max only with a recharge there
  const bool ported = *rc::gen::arbitrary<bool>();
  ConfiguredTank plain(config, ports_over(dofs, ported));
  ConfiguredTank periodic(config, ports_over(dofs, ported), *rc::gen::element(0.001, 0.01, 0.5));
  std::vector<double> factor_a(dofs), factor_b(dofs), a(dofs), b(dofs);
  for (const Tick& tick : *ticks(dofs)) {
    passed(plain.gate_factors(tick.torque_nm, tick.velocity_rad_s, factor_a));
    passed(periodic.gate_factors(tick.torque_nm, tick.velocity_rad_s, factor_b));
    RC_ASSERT(std::memcmp(factor_a.data(), factor_b.data(), factor_a.size() * sizeof(double)) == 0);
    for (int i = 0; i < dofs; ++i) a[i] = b[i] = factor_a[i] * tick.torque_nm[i];
    const double out_a = energy_of(plain.update_with_displacement(a, tick.displacement_rad));
    const double out_b = energy_of(periodic.update_with_displacement(b, tick.displacement_rad));
    RC_ASSERT(std::memcmp(&out_a, &out_b, sizeof out_a) == 0);
    RC_ASSERT(plain.level() == periodic.level());
    RC_ASSERT(plain.books().spent_quanta() == periodic.books().spent_quanta());
    RC_ASSERT(plain.books().refilled_quanta() == periodic.books().refilled_quanta());
    RC_ASSERT(periodic.recharged() == 0.0);
  }
}

}  // namespace
}  // namespace etank::tank
