// The sampled PBC theorem (eq:passivityEnvDisc) on a 1-DoF mass–spring–damper
//   m ẍ + c ẋ + k x = τ_c + F(t)
// driven by piecewise-constant torque from a destabilising controller (negative damping) and an external
// force. The plant is integrated finely (RK4, 2000 substeps per interval) together with the port work ∫Fẋ.
#include <gtest/gtest.h>

#include "tick_checked.hpp"

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/multi_port_tank.hpp"
#include "tank/passivity_monitor.hpp"

namespace etank::tank {
namespace {

constexpr double kMass = 1.0, kDamping = 0.05, kStiffness = 4.0;
constexpr double kInterval = 0.05;
constexpr int kSubsteps = 2000;

double external_force(double t) { return 0.3 * std::sin(3.0 * t); }

struct Plant {
  double x = 0.1, v = 0.0, t = 0.0;
  double energy() const { return 0.5 * kMass * v * v + 0.5 * kStiffness * x * x; }
};

// Advances one interval with constant control torque; returns the work the external force injected and, if
// asked, the largest |acceleration| met inside the interval (at the RK4 stages).
double advance(Plant& p, double torque, double* max_acceleration = nullptr) {
  const double h = kInterval / kSubsteps;
  double port_work = 0.0;
  using S = std::array<double, 3>;  // x, v, ∫F v dt
  double largest_a = 0.0;
  auto deriv = [&](const S& s, double t) {
    const double f = external_force(t);
    const double a = (torque + f - kDamping * s[1] - kStiffness * s[0]) / kMass;
    largest_a = std::max(largest_a, std::abs(a));
    return S{s[1], a, f * s[1]};
  };
  S s{p.x, p.v, 0.0};
  for (int i = 0; i < kSubsteps; ++i) {
    const double t = p.t + i * h;
    const S k1 = deriv(s, t);
    S s2, s3, s4;
    for (int j = 0; j < 3; ++j) s2[j] = s[j] + 0.5 * h * k1[j];
    const S k2 = deriv(s2, t + 0.5 * h);
    for (int j = 0; j < 3; ++j) s3[j] = s[j] + 0.5 * h * k2[j];
    const S k3 = deriv(s3, t + 0.5 * h);
    for (int j = 0; j < 3; ++j) s4[j] = s[j] + h * k3[j];
    const S k4 = deriv(s4, t + h);
    for (int j = 0; j < 3; ++j) s[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  port_work = s[2];
  if (max_acceleration != nullptr) *max_acceleration = largest_a;
  p.x = s[0];
  p.v = s[1];
  p.t += kInterval;
  return port_work;
}

// Negative damping: pumps energy into the plant at every interval.
double destabilising_controller(const Plant& p) { return 2.0 * p.v + 0.5 * p.x; }

TEST(SampledPbcTheorem, WithTheTankEveryResidualIsWithinIntegratorAccuracy) {
  TankConfig config;
  config.initial_energy_j = 2.0;
  EnergyTank tank(config);
  PassivityMonitor monitor(1e-9);
  Plant plant;
  for (int k = 0; k < 2000; ++k) {
    const double w[1] = {destabilising_controller(plant)};
    double w_bar[1];
    passed(tank.gate(w, w_bar));
    const double storage_before = plant.energy() + tank.level();
    const double q0[1] = {plant.x};
    const double port_work = advance(plant, w_bar[0]);
    const double q1[1] = {plant.x};
    energy_of(tank.update(w_bar, q0, q1));
    monitor.record(storage_before, plant.energy() + tank.level(), port_work);
  }
  EXPECT_TRUE(tank.depleted()) << "the controller must have tried to exceed its budget";
  EXPECT_EQ(monitor.violations(), 0u) << "largest residual " << monitor.max_residual_j() << " J";
  EXPECT_LE(monitor.max_residual_j(), 1e-9);
  EXPECT_LT(plant.energy(), 2.0 + 0.5 + 5.0) << "storage stays bounded by e0 + E0 + port supply";
}

TEST(SampledPbcTheorem, WithoutTheTankTheSameControllerInjectsUnboundedEnergy) {
  Plant plant;
  const double initial = plant.energy();
  double energy_at_half = 0.0;
  for (int k = 0; k < 2000; ++k) {
    advance(plant, destabilising_controller(plant));
    if (k == 999) energy_at_half = plant.energy();
  }
  EXPECT_GT(energy_at_half, 1e3 * initial);
  EXPECT_GT(plant.energy(), 1e3 * energy_at_half) << "storage keeps growing: no bound";
}

// ---- The tank variants of issue 18 on the same destabilised plant -----------------------------------------

struct Variant {
  std::string name;
  TankConfig config;
};

std::vector<Variant> variants() {
  TankConfig paper;
  paper.initial_energy_j = 2.0;
  std::vector<Variant> list{{"paper", paper}};
  TankConfig linear = paper;
  linear.smooth_band_j = 0.5;
  linear.smooth_profile = GateProfile::linear;
  list.push_back({"linear band 0.5 J", linear});
  TankConfig cosine = linear;
  cosine.smooth_profile = GateProfile::cosine;
  list.push_back({"cosine band 0.5 J", cosine});
  TankConfig limited = paper;
  limited.power_limit_w = 0.5;
  list.push_back({"power limit 0.5 W", limited});
  TankConfig refill = paper;
  refill.rule = UpdateRule::exact;
  refill.max_energy_j = 2.5;
  refill.refill_stop_j = 1.5;
  list.push_back({"exact rule, refill stop 1.5 J, e_max 2.5 J", refill});
  TankConfig all = cosine;
  all.power_limit_w = 0.5;
  all.threshold_j = 0.1;
  list.push_back({"cosine band + power limit + ε 0.1 J", all});
  return list;
}

struct VariantRun {
  double max_residual_j = -1e300;
  std::size_t violations = 0;
  double final_plant_energy_j = 0.0;
  double final_level_j = 0.0;
  double largest_excess_j = -1e300;  // max over intervals of outflow − (P_max T + ½|w̄| a_max T²)
  double largest_gate_jump_nm = 0.0;  // max over intervals of |α_k − α_{k−1}|·|w_k|: the gate's own step
  int intervals_fading = 0;           // intervals with 0 < α < 1
};

VariantRun run_variant(const TankConfig& config, int intervals) {
  EnergyTank tank(config);
  PassivityMonitor monitor(1e-9);
  Plant plant;
  VariantRun run;
  double previous_factor = 1.0;
  for (int k = 0; k < intervals; ++k) {
    const double w[1] = {destabilising_controller(plant)};
    const double qdot[1] = {plant.v};
    double w_bar[1];
    passed(tank.gate(w, qdot, w_bar));
    const double storage_before = plant.energy() + tank.level_change_j();
    const double q0[1] = {plant.x};
    double max_acceleration = 0.0;
    const double port_work = advance(plant, w_bar[0], &max_acceleration);
    const double q1[1] = {plant.x};
    const double outflow = energy_of(tank.update(w_bar, q0, q1));
    monitor.record(storage_before, plant.energy() + tank.level_change_j(), port_work);
    if (config.power_limit_w) {
      const double bound =
          *config.power_limit_w * kInterval + 0.5 * std::abs(w_bar[0]) * max_acceleration * kInterval * kInterval;
      run.largest_excess_j = std::max(run.largest_excess_j, outflow - bound);
    }
    // The torque step the gate makes, apart from the controller's own change between intervals.
    const double factor = w[0] != 0.0 ? w_bar[0] / w[0] : previous_factor;
    run.largest_gate_jump_nm = std::max(run.largest_gate_jump_nm, std::abs(factor - previous_factor) * std::abs(w[0]));
    if (factor > 0.0 && factor < 1.0) ++run.intervals_fading;
    previous_factor = factor;
  }
  run.max_residual_j = monitor.max_residual_j();
  run.violations = monitor.violations();
  run.final_plant_energy_j = plant.energy();
  run.final_level_j = tank.level();
  return run;
}

TEST(SampledPbcTheorem, EveryTankVariantKeepsEveryResidualWithinIntegratorAccuracy) {
  for (const auto& variant : variants()) {
    const VariantRun run = run_variant(variant.config, 800);
    EXPECT_EQ(run.violations, 0u) << variant.name << ": largest residual " << run.max_residual_j << " J";
    EXPECT_LE(run.max_residual_j, 1e-9) << variant.name;
    const double e_max = variant.config.max_energy_j.value_or(variant.config.initial_energy_j);
    EXPECT_LT(run.final_plant_energy_j, e_max + 0.5 + 5.0) << variant.name << ": storage bounded";
    EXPECT_LE(run.final_level_j, variant.config.threshold_j + variant.config.smooth_band_j + 1e-3)
        << variant.name << ": the controller must have spent its budget down to the band";
    if (variant.config.power_limit_w) {
      EXPECT_LE(run.largest_excess_j, 1e-12)
          << variant.name << ": outflow per interval <= P_max T + ½|w̄| a_max T² (gate_shaping.hpp)";
    }
  }
}

TEST(SampledPbcTheorem, ThePowerLimitBoundIsTightEnoughToMatter) {
  // Without the second-order term the bound is exceeded: the prediction from the velocity is not exact,
  // which is why gate_shaping.hpp states the bound with a_max.
  TankConfig limited;
  limited.initial_energy_j = 2.0;
  limited.power_limit_w = 0.5;
  EnergyTank tank(limited);
  Plant plant;
  double largest_ratio = 0.0;  // outflow / (P_max T)
  for (int k = 0; k < 800; ++k) {
    const double w[1] = {destabilising_controller(plant)}, qdot[1] = {plant.v};
    double w_bar[1];
    passed(tank.gate(w, qdot, w_bar));
    const double q0[1] = {plant.x};
    advance(plant, w_bar[0]);
    const double q1[1] = {plant.x};
    largest_ratio = std::max(largest_ratio, energy_of(tank.update(w_bar, q0, q1)) / (0.5 * kInterval));
  }
  EXPECT_GT(largest_ratio, 1.0) << "the limit is active and the velocity-held prediction is not exact";
  EXPECT_LT(largest_ratio, 1.2) << "but it is off by a second-order term only";
}

TEST(SampledPbcTheorem, TwoPortsSharingOneTankKeepTheCombinedStorageWithinIntegratorAccuracy) {
  TankConfig shared;
  shared.initial_energy_j = 2.0;
  shared.smooth_band_j = 0.3;
  MultiPortTank tank(shared, {{"left", 1, 0.5}, {"right", 1, std::nullopt}});
  PassivityMonitor monitor(1e-9);
  Plant left, right;
  right.x = -0.2;
  for (int k = 0; k < 800; ++k) {
    const double w[2] = {destabilising_controller(left), destabilising_controller(right)};
    const double qdot[2] = {left.v, right.v};
    double w_bar[2];
    passed(tank.gate(w, qdot, w_bar));
    const double storage_before = left.energy() + right.energy() + tank.level_change_j();
    const double q0[2] = {left.x, right.x};
    const double port_work = advance(left, w_bar[0]) + advance(right, w_bar[1]);
    const double dq[2] = {left.x - q0[0], right.x - q0[1]};
    energy_of(tank.update_with_displacement(w_bar, dq));
    monitor.record(storage_before, left.energy() + right.energy() + tank.level_change_j(), port_work);
  }
  EXPECT_EQ(monitor.violations(), 0u) << "largest residual " << monitor.max_residual_j() << " J";
  EXPECT_GT(tank.port_spent(0), 0.0);
  EXPECT_GT(tank.port_spent(1), 0.0);
  EXPECT_LE(tank.level(), 0.3 + 1e-3);
  EXPECT_EQ(tank.books().spent_quanta(), tank.port_books(0).spent_quanta() + tank.port_books(1).spent_quanta());
}

// Issue 18: the torque jump at depletion, measured as the step the gate itself makes in one interval,
// |α_k − α_{k−1}|·|w_k|. The hard switch drops the full torque in one interval; a band of 1 J (half of e0)
// spreads the drop over the intervals the level takes to cross it.
TEST(SampledPbcTheorem, TheSmoothBandMakesTheTorqueJumpAtDepletionSmaller) {
  TankConfig hard_config;
  hard_config.initial_energy_j = 2.0;
  TankConfig linear_config = hard_config, cosine_config = hard_config;
  linear_config.smooth_band_j = cosine_config.smooth_band_j = 1.0;
  linear_config.smooth_profile = GateProfile::linear;
  cosine_config.smooth_profile = GateProfile::cosine;
  const VariantRun hard = run_variant(hard_config, 1000);
  const VariantRun linear = run_variant(linear_config, 1000);
  const VariantRun cosine = run_variant(cosine_config, 1000);
  std::printf("gate's torque step: hard switch %.4f N·m; band 1 J: linear %.4f N·m (%d intervals fading), "
              "cosine %.4f N·m (%d intervals fading)\n",
              hard.largest_gate_jump_nm, linear.largest_gate_jump_nm, linear.intervals_fading,
              cosine.largest_gate_jump_nm, cosine.intervals_fading);
  EXPECT_EQ(hard.intervals_fading, 0);
  RecordProperty("hard_jump_nm", std::to_string(hard.largest_gate_jump_nm));
  RecordProperty("linear_jump_nm", std::to_string(linear.largest_gate_jump_nm));
  RecordProperty("cosine_jump_nm", std::to_string(cosine.largest_gate_jump_nm));
  EXPECT_LT(linear.largest_gate_jump_nm, 0.5 * hard.largest_gate_jump_nm);
  EXPECT_LT(cosine.largest_gate_jump_nm, 0.5 * hard.largest_gate_jump_nm);
}

}  // namespace
}  // namespace etank::tank
