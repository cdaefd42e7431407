// A step of the Cheetah stack (task, tank of two ports, monitor, time limit, Extended State) must not allocate:
// the substep hooks of its metrics run at the physics rate. Counts global operator new: a binary of its own.
#include <gtest/gtest.h>

#include <array>

#include "../support/allocation_counter.hpp"
#include "stack/registry.hpp"
#include "tank/tank_ports.hpp"

namespace etank {
namespace {

TEST(CheetahStepAllocation, ResetAndStepWithTheLegsAsPortsAllocateNothing) {
  stack::EnvConfig config;
  config.name = "cheetah";
  config.tank_mode = core::TankMode::extended_state;
  config.tank.initial_energy_j = 300.0;  // depletes on the way: both sides of the gate are exercised
  config.tank_ports = tank::parse_tank_ports("back:3,front:3");
  config.max_episode_steps = 200;
  auto env = stack::make_env(config);
  env->reset(0);
  // A gait-like square wave (a constant torque would pin the legs at their limits and spend little).
  const std::array<double, 6> forward = {1.0, -1.0, 0.5, -0.5, 1.0, -1.0};
  const std::array<double, 6> backward = {-1.0, 1.0, -0.5, 0.5, -1.0, 1.0};
  const long before = testing_support::allocations_so_far();
  bool depleted = false;
  double power_w = 0.0;
  for (int episode = 0; episode < 2; ++episode) {
    env->reset(episode);
    for (int k = 0; k < 200; ++k) {
      const core::StepResult step = env->step((k / 5) % 2 == 0 ? forward : backward);
      depleted = depleted || step.info.tank_depleted;
      power_w += step.info.metrics[1];
    }
  }
  EXPECT_EQ(testing_support::allocations_so_far() - before, 0);
  EXPECT_TRUE(depleted);
  EXPECT_GT(power_w, 0.0);
}

}  // namespace
}  // namespace etank
