// A step of the full Pendulum stack (task, tank, monitor, force field, time limit, Extended State) must not
// allocate: it runs at the physics rate. Counts global operator new, so it is a binary of its own.
#include <gtest/gtest.h>

#include "../support/allocation_counter.hpp"


#include <vector>

#include "stack/registry.hpp"
#include "wrappers/force_field.hpp"


namespace etank {
namespace {

TEST(StepAllocation, ResetAndStepAllocateNothing) {
  stack::EnvConfig config;
  config.tank_mode = core::TankMode::extended_state;
  config.tank.initial_energy_j = 0.5;  // depletes on the way: both gate paths are exercised
  config.force_field = wrappers::parse_force_field("rod:0,1,-1@10");
  auto env = stack::make_env(config);
  env->reset(0);
  const long before = testing_support::allocations_so_far();
  bool depleted = false;
  const double action[1] = {1.0};
  for (int episode = 0; episode < 3; ++episode) {
    env->reset(episode);
    for (int k = 0; k < 500; ++k) depleted = env->step(action).info.tank_depleted || depleted;
  }
  EXPECT_EQ(testing_support::allocations_so_far() - before, 0);
  EXPECT_TRUE(depleted);
}

// The Door with the arm and gripper as tank ports, each port limited and the level in a cosine band: the
// ported tank's gate factors per joint and its per-port books allocate nothing either.
TEST(StepAllocation, ADoorStepWithTankPortsAllocatesNothing) {
  stack::EnvConfig config;
  config.name = "door";
  config.tank_mode = core::TankMode::inference;
  config.tank.initial_energy_j = 3.0;
  config.tank.smooth_band_j = 2.0;
  config.tank_ports = {{"arm", 7, 5.0}, {"gripper", 2, 1.0}};
  auto env = stack::make_env(config);
  std::vector<double> action(env->spec().action_size, 0.8);
  env->reset(0);
  const long before = testing_support::allocations_so_far();
  double arm_spent_j = 0.0;
  for (int k = 0; k < 200; ++k) arm_spent_j = env->step(action).info.tank_port_spent_j[0];
  env->reset(1);
  EXPECT_EQ(testing_support::allocations_so_far() - before, 0);
  EXPECT_GT(arm_spent_j, 0.0);
}

// door_robosuite's controller keeps its PID memory and gripper command in arrays sized at construction: its
// steps and resets (which clear that memory) allocate nothing, with the gate switching at depletion.
TEST(StepAllocation, ARobosuiteDoorStepAllocatesNothing) {
  stack::EnvConfig config;
  config.name = "door_robosuite";
  config.tank_mode = core::TankMode::inference;
  config.tank.initial_energy_j = 2.0;
  auto env = stack::make_env(config);
  std::vector<double> action(env->spec().action_size, 0.8);
  env->reset(0);
  const long before = testing_support::allocations_so_far();
  bool depleted = false;
  for (int k = 0; k < 100; ++k) depleted = env->step(action).info.tank_depleted || depleted;
  env->reset(1);
  env->step(action);
  EXPECT_EQ(testing_support::allocations_so_far() - before, 0);
  EXPECT_TRUE(depleted);
}

}  // namespace
}  // namespace etank
