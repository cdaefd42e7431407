// Energy books at the physics rate: the tank is fed exactly the torque MuJoCo applied and the displacement of
// the same substep; MuJoCo's own mechanical energy closes the balance on a lossless model.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "envs/pendulum.hpp"
#include "sim/model.hpp"

namespace etank {
namespace {

std::unique_ptr<sim::MujocoEnv> make_pendulum_env(const char* asset, tank::UpdateRule rule, bool gate = false,
                                                  double initial_energy_j = 1e6) {
  sim::PhysicsOptions options;
  options.tank.initial_energy_j = initial_energy_j;
  options.tank.rule = rule;
  options.gate_enabled = gate;
  return envs::make_pendulum(sim::find_asset(asset), options);
}

std::vector<double> random_actions(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> actions(count);
  for (double& a : actions) a = uniform(rng);
  return actions;
}

// A plain mj_step loop on an independent copy of the model, started from the environment's initial state.
struct RawTrajectory {
  std::vector<double> q_after_step;
  std::vector<double> mech_energy_after_step;  // from a fresh mj_forward of each state
  double spent_no_refill_j = 0.0;              // Σ_substeps max(0, τ·Δq)
  double work_exact_j = 0.0;                   // Σ_substeps τ·Δq
};

RawTrajectory run_raw(const char* asset, double q0, const std::vector<double>& actions, int substeps) {
  sim::ModelPtr model = sim::load_model(sim::find_asset(asset));
  sim::DataPtr data = sim::make_data(*model);
  mj_resetData(model.get(), data.get());
  data->qpos[0] = q0;
  mj_forward(model.get(), data.get());
  RawTrajectory raw;
  for (double action : actions) {
    data->ctrl[0] = action;
    for (int s = 0; s < substeps; ++s) {
      const double q_before = data->qpos[0];
      mj_step(model.get(), data.get());
      const double work = data->qfrc_actuator[0] * (data->qpos[0] - q_before);
      raw.work_exact_j += work;
      raw.spent_no_refill_j += std::max(0.0, work);
    }
    raw.q_after_step.push_back(data->qpos[0]);
    mj_forward(model.get(), data.get());
    raw.mech_energy_after_step.push_back(data->energy[0] + data->energy[1]);
  }
  return raw;
}

class SubstepAccounting : public ::testing::TestWithParam<tank::UpdateRule> {};

TEST_P(SubstepAccounting, SummedSubstepDeltaEEqualsTorqueTimesDisplacementOfTheRawTrajectory) {
  const tank::UpdateRule rule = GetParam();
  auto env = make_pendulum_env(envs::kPendulumAsset, rule);
  const double q0 = env->reset(7).info.q[0];
  const std::vector<double> actions = random_actions(300, 11);
  double summed_delta_e = 0.0;
  std::vector<double> q, mech_energy;
  for (double a : actions) {
    const double action[1] = {a};
    const core::StepResult step = env->step(action);
    summed_delta_e += step.info.delta_e_j;
    q.push_back(step.info.q[0]);
    mech_energy.push_back(step.info.mech_energy_j);
  }
  const RawTrajectory raw = run_raw(envs::kPendulumAsset, q0, actions, 2);
  // The environment's split of mj_step (step1 / actuation / RK4) integrates the very same trajectory.
  for (std::size_t k = 0; k < actions.size(); ++k) {
    ASSERT_EQ(q[k], raw.q_after_step[k]) << "step " << k;
    ASSERT_NEAR(mech_energy[k], raw.mech_energy_after_step[k], 1e-12) << "step " << k;
  }
  const double expected = rule == tank::UpdateRule::no_refill ? raw.spent_no_refill_j : raw.work_exact_j;
  EXPECT_NEAR(summed_delta_e, expected, 1e-12 * std::max(1.0, std::abs(expected)));
  EXPECT_NEAR(env->energy_tank().level(), 1e6 - expected, 1e-6);
  EXPECT_GT(raw.spent_no_refill_j, raw.work_exact_j);  // the random policy also did negative work
}

INSTANTIATE_TEST_SUITE_P(Rules, SubstepAccounting,
                         ::testing::Values(tank::UpdateRule::no_refill, tank::UpdateRule::exact));

TEST(EnergyAccounting, LosslessMechanicalEnergyChangeEqualsActuatorWork) {
  auto env = make_pendulum_env("pendulum_lossless.xml", tank::UpdateRule::exact);
  double energy_before = env->reset(5).info.mech_energy_j;
  const std::vector<double> actions = random_actions(500, 3);
  double largest_step_error = 0.0, total_work = 0.0;
  const double energy_start = energy_before;
  for (double a : actions) {
    const double action[1] = {a};
    const core::StepResult step = env->step(action);
    // With the exact rule Δe is the actuator work wᵀΔq, so ΔE = Δe up to the RK4 error.
    largest_step_error =
        std::max(largest_step_error, std::abs(step.info.mech_energy_j - energy_before - step.info.delta_e_j));
    total_work += step.info.delta_e_j;
    energy_before = step.info.mech_energy_j;
  }
  RecordProperty("largest_step_error_j", ::testing::PrintToString(largest_step_error));
  // RK4 at 0.01 s: about 1e-10 J per step measured; 1e-8 J leaves room for other seeds, not for a bug
  // (a gear or interval mistake is off by whole joules).
  EXPECT_LT(largest_step_error, 1e-8);
  EXPECT_NEAR(energy_before - energy_start, total_work, 1e-7);
  EXPECT_GT(std::abs(total_work), 0.1);  // the check is not vacuous
}

TEST(EnergyAccounting, DampedModelDissipatesSoTheResidualIsNegative) {
  auto env = make_pendulum_env(envs::kPendulumAsset, tank::UpdateRule::exact);
  env->reset(5);
  const double action[1] = {1.0};
  for (int k = 0; k < 200; ++k) {
    const core::StepResult step = env->step(action);
    ASSERT_LE(step.info.passivity_residual_j, 1e-9) << "step " << k;
  }
  EXPECT_LT(env->passivity_monitor().max_residual_j(), 0.0);
}

TEST(EnergyAccounting, GateGivesZeroTorqueAfterDepletionForTheRestOfTheEpisode) {
  auto env = make_pendulum_env(envs::kPendulumAsset, tank::UpdateRule::no_refill, /*gate=*/true,
                               /*initial_energy_j=*/0.3);
  env->reset(1);
  const double action[1] = {1.0};
  int depleted_at = -1;
  for (int k = 0; k < 500; ++k) {
    const core::StepResult step = env->step(action);
    if (depleted_at < 0) {
      if (step.info.tank_depleted) depleted_at = k;
      continue;
    }
    ASSERT_EQ(step.info.tau[0], 0.0) << "step " << k;
    ASSERT_EQ(env->data().qfrc_actuator[0], 0.0) << "step " << k;
    ASSERT_EQ(step.info.delta_e_j, 0.0) << "step " << k;
    ASSERT_TRUE(step.info.tank_depleted);
  }
  ASSERT_GE(depleted_at, 0) << "a full-torque policy must empty a 0.3 J tank";
  EXPECT_LE(env->energy_tank().level(), 0.0);
  EXPECT_NEAR(env->energy_tank().spent(), 0.3 - env->energy_tank().level(), 1e-15);
}

TEST(EnergyAccounting, WithoutGateTheTorqueFlowsOnAndTheTankGoesNegative) {
  auto env = make_pendulum_env(envs::kPendulumAsset, tank::UpdateRule::no_refill, /*gate=*/false, 0.3);
  env->reset(1);
  const double action[1] = {1.0};
  core::StepResult step;
  for (int k = 0; k < 500; ++k) step = env->step(action);
  EXPECT_TRUE(step.info.tank_depleted);
  EXPECT_DOUBLE_EQ(step.info.tau[0], 5.0);
  EXPECT_LT(env->energy_tank().level(), -0.3);  // ê keeps being measured: the way e* is estimated
}

TEST(EnergyAccounting, ExternalWrenchWorkEqualsTheEnergyItInjects) {
  auto env = make_pendulum_env("pendulum_lossless.xml", tank::UpdateRule::exact);
  env->reset(2);
  const int rod = env->body_id("rod");
  const double force_n[3] = {0.0, 4.0, -3.0};
  const double torque_nm[3] = {0.5, 0.0, 0.0};
  double energy_before = env->mechanical_energy_j();
  double largest_error = 0.0, total_port_work = 0.0;
  const double zero_action[1] = {0.0};
  for (int k = 0; k < 500; ++k) {
    env->set_external_wrench(rod, force_n, torque_nm);
    const core::StepResult step = env->step(zero_action);
    largest_error =
        std::max(largest_error, std::abs(step.info.mech_energy_j - energy_before - step.info.port_work_j));
    total_port_work += std::abs(step.info.port_work_j);
    energy_before = step.info.mech_energy_j;
  }
  RecordProperty("largest_step_error_j", ::testing::PrintToString(largest_error));
  EXPECT_LT(largest_error, 1e-8);
  EXPECT_GT(total_port_work, 1.0);  // the wrench did move the rod
}

}  // namespace
}  // namespace etank
