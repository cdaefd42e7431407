// The Pendulum task: spec, observation, reward, reset distribution and the tank's reset to e0.
#include "envs/pendulum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "stack/registry.hpp"
#include "io/error.hpp"
#include "sim/model.hpp"
#include "test_support.hpp"

namespace etank {
namespace {

using testing_support::pendulum_config;

std::unique_ptr<sim::MujocoEnv> make_raw_pendulum(double initial_energy_j = 1.0, bool gate = false) {
  sim::PhysicsOptions options;
  options.tank.initial_energy_j = initial_energy_j;
  options.gate_enabled = gate;
  return envs::make_pendulum(sim::find_asset(envs::kPendulumAsset), options);
}

TEST(Pendulum, SpecMatchesThePaper) {
  auto env = make_raw_pendulum();
  const core::EnvSpec& spec = env->spec();
  EXPECT_EQ(spec.name, "pendulum");
  EXPECT_EQ(spec.observation_size, 3u);
  EXPECT_EQ(spec.action_size, 1u);
  EXPECT_EQ(spec.joint_count, 1u);
  EXPECT_DOUBLE_EQ(spec.physics_dt_s, 0.01);
  EXPECT_DOUBLE_EQ(spec.control_dt_s, 0.02);
  EXPECT_EQ(spec.max_episode_steps, 500);
  EXPECT_GE(spec.reward_min, 0.0);
  ASSERT_EQ(spec.metric_names.size(), 1u);
  EXPECT_EQ(spec.metric_names[0], "position_error");
  EXPECT_EQ(env->model().opt.integrator, mjINT_RK4);
}

TEST(Pendulum, ObservationRewardAndMetricFollowTheirDefinitions) {
  auto env = make_raw_pendulum();
  env->reset(3);
  const double action[1] = {0.7};
  for (int k = 0; k < 20; ++k) {
    const core::StepResult step = env->step(action);
    const double beta = env->data().qpos[0];
    const double rate = env->data().qvel[0];
    ASSERT_EQ(step.observation.size(), 3u);
    EXPECT_DOUBLE_EQ(step.observation[0], std::sin(beta));
    EXPECT_DOUBLE_EQ(step.observation[1], std::cos(beta));
    EXPECT_DOUBLE_EQ(step.observation[2], std::tanh(rate));
    // Motor with gear 5, no force limit: 0.7 of full scale is 3.5 N·m.
    EXPECT_NEAR(step.info.tau[0], 3.5, 1e-12);
    const double expected =
        1.0 / (1.0 + std::abs(std::sin(beta) - 1.0) + 0.1 * std::abs(std::tanh(rate)) + 0.01 * 3.5);
    EXPECT_NEAR(step.reward, expected, 1e-12);
    EXPECT_GT(step.reward, 0.0);
    EXPECT_LE(step.reward, 1.0);
    EXPECT_DOUBLE_EQ(step.info.metrics[0], 1.0 - std::sin(beta));
    EXPECT_DOUBLE_EQ(step.info.q[0], beta);
    EXPECT_DOUBLE_EQ(step.info.qdot[0], rate);
  }
}

TEST(Pendulum, ResetDrawsTheInitialAngleFromThePapersDistribution) {
  auto env = make_raw_pendulum();
  env->reset(123);
  const int resets = 4000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < resets; ++i) {
    const core::ResetResult reset = env->reset();
    const double beta = reset.info.q[0];
    EXPECT_EQ(reset.info.qdot[0], 0.0);
    sum += beta;
    sum_sq += beta * beta;
  }
  const double mean = sum / resets;
  const double std_dev = std::sqrt(sum_sq / resets - mean * mean);
  // Standard errors: σ/√n ≈ 0.0025 rad for the mean, σ/√(2n) ≈ 0.0018 rad for the std; 4 standard errors.
  EXPECT_NEAR(mean, -std::numbers::pi / 2.0, 0.01);
  EXPECT_NEAR(std_dev, 0.05 * std::numbers::pi, 0.0072);
}

TEST(Pendulum, ResetRestoresTheTankToE0) {
  auto env = stack::make_env(pendulum_config(core::TankMode::inference, 0.5));
  for (int episode = 0; episode < 3; ++episode) {
    const core::ResetResult reset = env->reset(episode);
    EXPECT_EQ(reset.info.tank_level_j, 0.5);
    EXPECT_EQ(reset.info.energy_spent_j, 0.0);
    EXPECT_FALSE(reset.info.tank_depleted);
    const double action[1] = {1.0};
    double last_level = 0.5;
    for (int k = 0; k < 100; ++k) last_level = env->step(action).info.tank_level_j;
    EXPECT_LT(last_level, 0.5);  // the full-torque policy did spend energy before the next reset
  }
}

TEST(Pendulum, SameSeedSameTrajectory) {
  auto first = make_raw_pendulum();
  auto second = make_raw_pendulum();
  const core::ResetResult a = first->reset(42);
  const core::ResetResult b = second->reset(42);
  EXPECT_EQ(a.info.q[0], b.info.q[0]);
  const core::ResetResult c = second->reset(43);
  EXPECT_NE(a.info.q[0], c.info.q[0]);
}

TEST(Pendulum, RefusesAModelThatIsNotAPendulum) {
  sim::PhysicsOptions options;
  EXPECT_THROW(
      envs::make_pendulum(sim::find_asset("pendulum_lossless.xml").parent_path() / "nope.xml", options),
      UserError);
}

}  // namespace
}  // namespace etank
