// The per-step tank calls must not allocate: a real-time torque loop cannot afford the heap.
#include <gtest/gtest.h>

#include "../support/allocation_counter.hpp"

#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/passivity_monitor.hpp"


namespace etank::tank {
namespace {

TEST(TankAllocation, GateUpdateAndMonitorAllocateNothing) {
  TankConfig config;
  config.initial_energy_j = 5.0;
  EnergyTank tank(config);
  PassivityMonitor monitor(1e-6);
  const std::vector<double> w(7, 1.0), q0(7, 0.0), q1(7, 0.01), dq(7, -0.01);
  std::vector<double> w_bar(7);
  const long before = testing_support::allocations_so_far();
  for (int k = 0; k < 1000; ++k) {  // crosses depletion on the way
    tank.gate(w, w_bar);
    tank.update(w_bar, q0, q1);
    tank.update_with_displacement(w_bar, dq);
    monitor.record(1.0, 0.5, 0.0);
    (void)tank.level();
    (void)tank.spent();
    (void)tank.depleted();
  }
  tank.reset();
  EXPECT_EQ(testing_support::allocations_so_far() - before, 0);
  EXPECT_GT(tank.level(), 0.0);
  // Sanity: the counter does see allocations.
  auto* probe = new std::vector<double>(3);
  delete probe;
  EXPECT_GT(testing_support::allocations_so_far() - before, 0);
}

}  // namespace
}  // namespace etank::tank
