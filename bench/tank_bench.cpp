// ns per gate + update: the cost the tank adds to one torque-loop tick.
#include <benchmark/benchmark.h>

#include <vector>

#include "tank/energy_tank.hpp"

namespace {

void BM_TankGateUpdate(benchmark::State& state) {
  const auto dofs = static_cast<std::size_t>(state.range(0));
  etank::tank::TankConfig config;
  config.initial_energy_j = 1e300;  // stays open: the common path
  etank::tank::EnergyTank tank(config);
  std::vector<double> w(dofs, 0.5), w_bar(dofs), q0(dofs, 0.1), q1(dofs, 0.1001);
  for (auto _ : state) {
    tank.gate(w, w_bar);
    benchmark::DoNotOptimize(tank.update(w_bar, q0, q1));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TankGateUpdate)->Arg(1)->Arg(7);

}  // namespace
