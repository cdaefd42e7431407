// ns per gate + update: the cost the tank adds to one torque-loop tick, for each variant (issue 18).
// Arg: DoF. Each tank stays in its common path: open (the paper, the power limit, the refill rule) or, for
// the bands, inside the band (the profile is evaluated every tick) — a huge e0 with ε just below it.
#include <benchmark/benchmark.h>

#include <optional>
#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/multi_port_tank.hpp"

namespace {

using etank::tank::GateProfile;
using etank::tank::TankConfig;
using etank::tank::TankUpdate;
using etank::tank::TickStatus;

TankConfig paper() {
  TankConfig config;
  config.initial_energy_j = 1e300;  // stays open: the common path
  return config;
}

TankConfig banded(GateProfile profile) {
  TankConfig config;
  config.initial_energy_j = 1e6;
  config.threshold_j = 1e6 - 1e5;  // level stays inside [ε, ε + b] for the whole benchmark
  config.smooth_band_j = 2e5;
  config.smooth_profile = profile;
  return config;
}

// A torque loop reads both statuses every tick: so does the bench (a fault would end it).
bool faulted(TickStatus gated, const TankUpdate& booked) {
  return etank::tank::is_fault(gated) | etank::tank::is_fault(booked.status);
}

template <class Tank>
void run(benchmark::State& state, Tank& tank, bool with_velocity) {
  const auto dofs = static_cast<std::size_t>(state.range(0));
  std::vector<double> w(dofs, 0.5), w_bar(dofs), qdot(dofs, 0.01), dq(dofs, 0.0001);
  for (auto _ : state) {
    const TickStatus gated = with_velocity ? tank.gate(w, qdot, w_bar) : tank.gate(w, w_bar);
    const TankUpdate booked = tank.update_with_displacement(w_bar, dq);
    benchmark::DoNotOptimize(booked.energy_j);
    if (faulted(gated, booked)) [[unlikely]] {
      state.SkipWithError("tank fault");
      break;
    }
    benchmark::ClobberMemory();
  }
}

// The paper's tank through update(q_before, q_after), as the bench measured before the variants.
void BM_TankGateUpdate(benchmark::State& state) {
  const auto dofs = static_cast<std::size_t>(state.range(0));
  etank::tank::EnergyTank tank(paper());
  std::vector<double> w(dofs, 0.5), w_bar(dofs), q0(dofs, 0.1), q1(dofs, 0.1001);
  for (auto _ : state) {
    const TickStatus gated = tank.gate(w, w_bar);
    const TankUpdate booked = tank.update(w_bar, q0, q1);
    benchmark::DoNotOptimize(booked.energy_j);
    if (faulted(gated, booked)) [[unlikely]] {
      state.SkipWithError("tank fault");
      break;
    }
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TankGateUpdate)->Arg(1)->Arg(7);

void BM_TankVariant_HardGate(benchmark::State& state) {
  etank::tank::EnergyTank tank(paper());
  run(state, tank, false);
}
void BM_TankVariant_LinearBand(benchmark::State& state) {
  etank::tank::EnergyTank tank(banded(GateProfile::linear));
  run(state, tank, false);
}
void BM_TankVariant_CosineBand(benchmark::State& state) {
  etank::tank::EnergyTank tank(banded(GateProfile::cosine));
  run(state, tank, false);
}
void BM_TankVariant_PowerLimit(benchmark::State& state) {
  TankConfig config = paper();
  config.power_limit_w = 1e-3;  // active: wᵀq̇ = 0.005·DoF W
  etank::tank::EnergyTank tank(config);
  run(state, tank, true);
}
void BM_TankVariant_RefillStop(benchmark::State& state) {
  TankConfig config = paper();
  config.rule = etank::tank::UpdateRule::exact;
  config.refill_stop_j = 2e300;
  etank::tank::EnergyTank tank(config);
  run(state, tank, false);
}
void BM_TankVariant_Recharge(benchmark::State& state) {  // charging every tick, then held at e_max
  TankConfig config;
  config.initial_energy_j = 1e6;
  config.max_energy_j = 2e6;
  config.recharge_w = 1e3;  // 1 J per 1 ms tick, far above the 3.5e-4 J the bench's torque draws
  etank::tank::EnergyTank tank(config, 1e-3);
  run(state, tank, false);
}
void BM_TankVariant_TwoPorts(benchmark::State& state) {  // arm (DoF − 1) + gripper (1), each limited
  const auto dofs = static_cast<std::size_t>(state.range(0));
  TankConfig config = paper();
  config.power_limit_w = 1e-3;
  etank::tank::MultiPortTank tank(config, {{"arm", dofs - 1, 1e-3}, {"gripper", 1, 1e-3}});
  run(state, tank, true);
}
void BM_TankVariant_TwoPortsNoLimit(benchmark::State& state) {  // the same ports, no power limit at all
  const auto dofs = static_cast<std::size_t>(state.range(0));
  etank::tank::MultiPortTank tank(paper(), {{"arm", dofs - 1, std::nullopt}, {"gripper", 1, std::nullopt}});
  run(state, tank, false);
}
BENCHMARK(BM_TankVariant_HardGate)->Arg(7);
BENCHMARK(BM_TankVariant_LinearBand)->Arg(7);
BENCHMARK(BM_TankVariant_CosineBand)->Arg(7);
BENCHMARK(BM_TankVariant_PowerLimit)->Arg(7);
BENCHMARK(BM_TankVariant_RefillStop)->Arg(7);
BENCHMARK(BM_TankVariant_Recharge)->Arg(7);
BENCHMARK(BM_TankVariant_TwoPorts)->Arg(7);
BENCHMARK(BM_TankVariant_TwoPortsNoLimit)->Arg(7);

}  // namespace
