// Every registered task — the built-in ones and the example plugin's (examples/custom_task) — held to the same
// contract: what observe/compute_metrics write matches the spec's sizes, the same seed gives the same
// trajectory bit for bit, and a step allocates nothing. A new task, built in or registered from outside, is
// covered without a line here. Counts global operator new, so it is a binary of its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "envs/task_plugin.hpp"
#include "envs/task_registry.hpp"
#include "stack/registry.hpp"

namespace etank {
namespace {

std::vector<std::string> every_task() {
  static const std::vector<std::string> names = [] {
    envs::load_task_plugin(ETANK_TEST_REACHER_PLUGIN, envs::task_registry());
    return envs::task_registry().names();
  }();
  return names;
}

std::unique_ptr<core::Env> make_gated(const std::string& name) {
  stack::EnvConfig config;
  config.name = name;
  config.tank_mode = core::TankMode::inference;
  config.tank.initial_energy_j = 0.5;  // depletes on the way for most tasks: both gate branches run
  return stack::make_env(config);
}

// A fixed, varied action sequence in [-1, 1]: no random stream to share between the runs compared.
void fill_action(std::vector<double>& action, int step) {
  for (std::size_t i = 0; i < action.size(); ++i) action[i] = std::sin(0.37 * step + 1.3 * static_cast<double>(i));
}

std::vector<std::uint64_t> trajectory_bits(const std::string& name, std::uint64_t seed, int steps) {
  auto env = make_gated(name);
  std::vector<double> action(env->spec().action_size);
  std::vector<std::uint64_t> bits;
  for (double x : env->reset(seed).observation) bits.push_back(std::bit_cast<std::uint64_t>(x));
  for (int k = 0; k < steps; ++k) {
    fill_action(action, k);
    const core::StepResult step = env->step(action);
    for (double x : step.observation) bits.push_back(std::bit_cast<std::uint64_t>(x));
    bits.push_back(std::bit_cast<std::uint64_t>(step.reward));
    bits.push_back(std::bit_cast<std::uint64_t>(step.info.tank_level_j));
    for (double x : step.info.metrics) bits.push_back(std::bit_cast<std::uint64_t>(x));
  }
  return bits;
}

class EveryTask : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryTask, ObservationAndMetricsHaveTheSpecsSizes) {
  auto env = make_gated(GetParam());
  const core::EnvSpec& spec = env->spec();
  ASSERT_GT(spec.observation_size, 0u);
  const core::ResetResult reset = env->reset(3);  // the environment layer checks what the task writes here
  EXPECT_EQ(reset.observation.size(), spec.observation_size);
  EXPECT_EQ(reset.info.metrics.size(), spec.metric_names.size());
  std::vector<double> action(spec.action_size);
  for (int k = 0; k < 20; ++k) {
    fill_action(action, k);
    const core::StepResult step = env->step(action);
    ASSERT_EQ(step.observation.size(), spec.observation_size);
    ASSERT_EQ(step.info.metrics.size(), spec.metric_names.size());
    for (double x : step.observation) ASSERT_TRUE(std::isfinite(x));
    ASSERT_GE(step.reward, spec.reward_min);
    ASSERT_LE(step.reward, spec.reward_max);
  }
}

TEST_P(EveryTask, TheSameSeedGivesTheSameTrajectory) {
  const std::vector<std::uint64_t> first = trajectory_bits(GetParam(), 11, 60);
  EXPECT_EQ(first, trajectory_bits(GetParam(), 11, 60));
  // And the seed is honoured: every task draws its initial state from it.
  EXPECT_NE(first, trajectory_bits(GetParam(), 12, 60));
}

TEST_P(EveryTask, ResetsAndStepsAllocateNothing) {
  auto env = make_gated(GetParam());
  std::vector<double> action(env->spec().action_size);
  env->reset(0);
  env->step(action);
  const long before = testing_support::allocations_so_far();
  for (int episode = 0; episode < 2; ++episode) {
    env->reset(episode + 1);
    for (int k = 0; k < 60; ++k) {
      fill_action(action, k);
      env->step(action);
    }
  }
  EXPECT_EQ(testing_support::allocations_so_far() - before, 0);
}

INSTANTIATE_TEST_SUITE_P(Registered, EveryTask, ::testing::ValuesIn(every_task()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(EveryTaskList, HoldsTheBuiltInTasksAndThePlugins) {
  const std::vector<std::string> names = every_task();
  for (const char* name : {"pendulum", "door", "cheetah", "door_robosuite", "reacher"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
}

}  // namespace
}  // namespace etank
