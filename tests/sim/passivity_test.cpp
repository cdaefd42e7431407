// eq:passivityEnvDisc in closed loop: with the tank on, random and energy-pumping policies under a force
// field never produce a residual above the tolerance; with the tank off the pumping policy drives the energy
// up without bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "stack/registry.hpp"
#include "experiments/policy_factory.hpp"
#include "test_support.hpp"
#include "wrappers/force_field.hpp"

namespace etank {
namespace {

constexpr double kToleranceJ = 1e-6;

struct EpisodeEnergy {
  double max_residual_j = -1e300;
  int violations = 0;
  double initial_mech_energy_j = 0.0;
  double final_mech_energy_j = 0.0;
  double max_mech_energy_j = -1e300;
  double port_work_j = 0.0;  // Σ W_k
};

EpisodeEnergy run_episode(core::Env& env, core::Policy& policy, std::uint64_t seed) {
  EpisodeEnergy result;
  policy.reset(seed);
  core::ResetResult reset = env.reset(seed);
  result.initial_mech_energy_j = reset.info.mech_energy_j;
  std::span<const double> observation = reset.observation;
  double action[1];
  for (bool done = false; !done;) {
    policy.act(observation, action);
    const core::StepResult step = env.step(action);
    result.max_residual_j = std::max(result.max_residual_j, step.info.passivity_residual_j);
    result.violations += step.info.passivity_residual_j > kToleranceJ;
    result.port_work_j += step.info.port_work_j;
    result.final_mech_energy_j = step.info.mech_energy_j;
    result.max_mech_energy_j = std::max(result.max_mech_energy_j, step.info.mech_energy_j);
    observation = step.observation;
    done = step.terminated || step.truncated;
  }
  return result;
}

stack::EnvConfig config_for(const char* model, core::TankMode mode, double e0) {
  stack::EnvConfig config = testing_support::pendulum_config(mode, e0);
  config.model_file = model;
  config.force_field = wrappers::parse_force_field("rod:0,2,-1.5@50");
  config.passivity_tolerance_j = kToleranceJ;
  return config;
}

class PassivityWithTank : public ::testing::TestWithParam<const char*> {};

TEST_P(PassivityWithTank, RandomAndPumpingPoliciesKeepTheResidualBelowTolerance) {
  auto env = stack::make_env(config_for(GetParam(), core::TankMode::inference, 2.0));
  auto random = experiments::make_policy("random", env->spec(), 9);
  testing_support::EnergyPumpingPolicy pumping;
  for (core::Policy* policy : {random.get(), static_cast<core::Policy*>(&pumping)}) {
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      const EpisodeEnergy e = run_episode(*env, *policy, seed);
      EXPECT_EQ(e.violations, 0) << GetParam() << " seed " << seed << ", max residual " << e.max_residual_j;
      // Summed over the episode: E_N − E_0 <= e0 − e_N + ΣW <= e0 + ΣW (+ overshoot of the last interval).
      EXPECT_LE(e.max_mech_energy_j, e.initial_mech_energy_j + 2.0 + std::abs(e.port_work_j) + 1.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, PassivityWithTank,
                         ::testing::Values("pendulum.xml", "pendulum_lossless.xml"));

TEST(PassivityWithoutTank, PumpingDrivesTheEnergyUpWithoutBound) {
  // Lossless model, no gate: nothing limits the energy the pumping policy injects.
  testing_support::EnergyPumpingPolicy pumping;
  auto off = stack::make_env(config_for("pendulum_lossless.xml", core::TankMode::off, 2.0));
  const EpisodeEnergy free = run_episode(*off, pumping, 0);
  auto on = stack::make_env(config_for("pendulum_lossless.xml", core::TankMode::inference, 2.0));
  const EpisodeEnergy gated = run_episode(*on, pumping, 0);

  const double bound_j = gated.initial_mech_energy_j + 2.0 + std::abs(gated.port_work_j);
  RecordProperty("energy_gain_tank_off_j",
                 ::testing::PrintToString(free.final_mech_energy_j - free.initial_mech_energy_j));
  RecordProperty("max_energy_gain_tank_on_j",
                 ::testing::PrintToString(gated.max_mech_energy_j - gated.initial_mech_energy_j));
  RecordProperty("max_residual_tank_on_j", ::testing::PrintToString(gated.max_residual_j));
  EXPECT_LE(gated.max_mech_energy_j, bound_j + 1.0);
  // Pumping at 5 N·m for 10 s: hundreds of joules, far above what the tank would have allowed.
  EXPECT_GT(free.final_mech_energy_j - free.initial_mech_energy_j,
            50.0 * (bound_j - gated.initial_mech_energy_j));
  EXPECT_GT(free.final_mech_energy_j, free.max_mech_energy_j - 1e-9);  // still rising at the end
}

}  // namespace
}  // namespace etank

namespace etank {
namespace {

// Issue 19: the residual must not carry the rounding of a level near e0 (2⁻¹³ J at 1e12 J): the storage is
// built from the tank's exact change since e0.
TEST(PassivityLargeBudget, TheResidualAtE0OneTrillionIsAsSmallAsAtE0Two) {
  testing_support::EnergyPumpingPolicy pumping;
  double largest_j[2];
  int i = 0;
  for (double e0 : {2.0, 1e12}) {
    auto env = stack::make_env(config_for("pendulum.xml", core::TankMode::off, e0));
    const EpisodeEnergy e = run_episode(*env, pumping, 0);
    EXPECT_EQ(e.violations, 0) << "e0 = " << e0 << ": max residual " << e.max_residual_j;
    largest_j[i++] = e.max_residual_j;
  }
  EXPECT_EQ(largest_j[0], largest_j[1]) << "bit for bit: e0 is not in the residual";
  EXPECT_LT(largest_j[1], 1e-6);
}

// Issue 18: every tank variant in closed loop, Pendulum under the force field, energy-pumping policy.
TEST(PassivityTankVariants, BandsAndPowerLimitKeepTheResidualBelowToleranceAndFadeTheTorque) {
  testing_support::EnergyPumpingPolicy pumping;
  struct Variant {
    const char* name;
    double band_j;
    tank::GateProfile profile;
    std::optional<double> power_limit_w;
  };
  for (const Variant& v : {Variant{"linear band", 1.0, tank::GateProfile::linear, std::nullopt},
                           Variant{"cosine band", 1.0, tank::GateProfile::cosine, std::nullopt},
                           Variant{"power limit", 0.0, tank::GateProfile::cosine, 2.0},
                           Variant{"cosine band + power limit", 1.0, tank::GateProfile::cosine, 2.0}}) {
    stack::EnvConfig config = config_for("pendulum.xml", core::TankMode::inference, 2.0);
    config.tank.smooth_band_j = v.band_j;
    config.tank.smooth_profile = v.profile;
    config.tank.power_limit_w = v.power_limit_w;
    auto env = stack::make_env(config);
    pumping.reset(0);
    core::ResetResult reset = env->reset(0);
    std::span<const double> observation = reset.observation;
    double action[1];
    int violations = 0;
    double largest_power_w = 0.0;
    double last_level_j = 2.0;
    for (bool done = false; !done;) {
      pumping.act(observation, action);
      const core::StepResult step = env->step(action);
      violations += step.info.passivity_residual_j > kToleranceJ;
      largest_power_w = std::max(largest_power_w, step.info.delta_e_j / env->spec().control_dt_s);
      last_level_j = step.info.tank_level_j;
      observation = step.observation;
      done = step.terminated || step.truncated;
    }
    EXPECT_EQ(violations, 0) << v.name;
    EXPECT_LT(last_level_j, 1.0) << v.name << ": the pumping policy spends the budget into the band";
    if (v.power_limit_w) {
      // Per agent step (20 ms, 10 physics steps) the average outflow power stays near P_max: the bound of
      // gate_shaping.hpp holds per physics step up to a second-order term.
      EXPECT_LT(largest_power_w, *v.power_limit_w * 1.1) << v.name;
    }
  }
}

}  // namespace
}  // namespace etank
