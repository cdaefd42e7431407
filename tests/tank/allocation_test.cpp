// The per-step tank calls must not allocate: a real-time torque loop cannot afford the heap.
#include <gtest/gtest.h>

#include "tick_checked.hpp"

#include "../support/allocation_counter.hpp"

#include <limits>
#include <vector>

#include "tank/configured_tank.hpp"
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
    passed(tank.gate(w, w_bar));
    energy_of(tank.update(w_bar, q0, q1));
    energy_of(tank.update_with_displacement(w_bar, dq));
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

TEST(TankAllocation, AConfiguredTankOfPortsGatesAndUpdatesWithoutAllocating) {
  TankConfig config;
  config.initial_energy_j = 5.0;
  config.smooth_band_j = 1.0;
  config.power_limit_w = 30.0;
  ConfiguredTank tank(config, {{"arm", 5, 20.0}, {"gripper", 2, std::nullopt}});
  const std::vector<double> w(7, 1.0), qdot(7, 2.0), dq(7, 0.01);
  std::vector<double> factors(7), w_bar(7);
  const long before = testing_support::allocations_so_far();
  for (int k = 0; k < 1000; ++k) {  // through the band and past depletion
    passed(tank.gate_factors(w, qdot, factors));
    for (int i = 0; i < 7; ++i) w_bar[i] = factors[i] * w[i];
    energy_of(tank.update_with_displacement(w_bar, dq));
    (void)tank.port_spent(0);
    (void)tank.level_change_j();
  }
  tank.reset();
  EXPECT_EQ(testing_support::allocations_so_far() - before, 0);
  EXPECT_EQ(tank.level(), 5.0);
}

// The recharge is arithmetic on the books, plain and ported: no allocation either, through depletion and back.
TEST(TankAllocation, RechargingTanksAllocateNothing) {
  TankConfig config;
  config.initial_energy_j = 1.0;
  config.max_energy_j = 2.0;
  config.recharge_w = 5.0;
  EnergyTank plain(config, 0.002);
  ConfiguredTank ported(config, {{"arm", 5, std::nullopt}, {"gripper", 2, std::nullopt}}, 0.002);
  const std::vector<double> w(7, 1.0), qdot(7, 2.0), dq(7, 0.01);
  std::vector<double> factors(7), w_bar(7);
  const long before = testing_support::allocations_so_far();
  for (int k = 0; k < 1000; ++k) {
    passed(plain.gate(w, w_bar));
    energy_of(plain.update_with_displacement(w_bar, dq));
    passed(ported.gate_factors(w, qdot, factors));
    for (int i = 0; i < 7; ++i) w_bar[i] = factors[i] * w[i];
    energy_of(ported.update_with_displacement(w_bar, dq));
  }
  EXPECT_EQ(testing_support::allocations_so_far() - before, 0);
  EXPECT_GT(plain.recharged(), 0.0);
  EXPECT_GT(ported.recharged(), 0.0);
}

// A fault is a status, not an exception with a message: refusing a bad input, and every call while the tank
// is closed, allocates nothing either (a throw used to build a std::string).
TEST(TankAllocation, FaultsAndTheClosedTankAllocateNothing) {
  TankConfig config;
  config.initial_energy_j = 5.0;
  config.power_limit_w = 30.0;
  ConfiguredTank plain(config);
  ConfiguredTank ported(config, {{"arm", 5, 20.0}, {"gripper", 2, std::nullopt}});
  const std::vector<double> w(7, 1.0), qdot(7, 2.0), dq(7, 0.01);
  std::vector<double> bad = w, factors(7), longer(8);
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  const long before = testing_support::allocations_so_far();
  for (ConfiguredTank* tank : {&plain, &ported}) {
    for (int k = 0; k < 100; ++k) {
      EXPECT_TRUE(is_fault(tank->gate_factors(bad, qdot, factors)));  // latches, then stays closed
      EXPECT_TRUE(is_fault(tank->gate(w, factors)));                  // no q̇ for a limit
      EXPECT_TRUE(is_fault(tank->update_with_displacement(bad, dq).status));
      EXPECT_TRUE(is_fault(tank->gate_factors(w, qdot, longer)));
      tank->reset();
    }
  }
  EXPECT_EQ(testing_support::allocations_so_far() - before, 0);
  EXPECT_EQ(plain.fault_count(), 100u) << "one latch per round: the calls while closed are refusals, not faults";
  EXPECT_EQ(ported.fault_count(), 100u);
}

}  // namespace
}  // namespace etank::tank
