// The per-step tank calls must not allocate: a real-time torque loop cannot afford the heap.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/passivity_monitor.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace etank::tank {
namespace {

TEST(TankAllocation, GateUpdateAndMonitorAllocateNothing) {
  TankConfig config;
  config.initial_energy_j = 5.0;
  EnergyTank tank(config);
  PassivityMonitor monitor(1e-6);
  const std::vector<double> w(7, 1.0), q0(7, 0.0), q1(7, 0.01), dq(7, -0.01);
  std::vector<double> w_bar(7);
  const long before = g_allocations.load();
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
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(tank.level(), 0.0);
  // Sanity: the counter does see allocations.
  auto* probe = new std::vector<double>(3);
  delete probe;
  EXPECT_GT(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace etank::tank
