// A step of the full Pendulum stack (task, tank, monitor, force field, time limit, Extended State) must not
// allocate: it runs at the physics rate. Counts global operator new, so it is a binary of its own.
#include <gtest/gtest.h>

#include "../support/allocation_counter.hpp"


#include "stack/registry.hpp"
#include "wrappers/force_field.hpp"


namespace etank {
namespace {

TEST(StepAllocation, ResetAndStepAllocateNothing) {
  stack::EnvConfig config;
  config.tank_mode = tank::TankMode::extended_state;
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

}  // namespace
}  // namespace etank
