// N ticks (gate + update) of one bench/tank_bench.cpp variant, for callgrind's instruction counts
// (callgrind.sh): the same tanks and inputs as the bench, built against either side of the fail-closed
// change (before it, gate returned a bool and update a double; after it, a TickStatus and a TankUpdate,
// which a loop reads every tick, as here).
//   tick_driver VARIANT TICKS     VARIANT: gate_update_1 gate_update_7 hard linear cosine power refill
//                                          two_ports two_ports_no_limit
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/multi_port_tank.hpp"
#if __has_include("tank/tick_status.hpp")
#define ETANK_TICK_STATUS 1
#endif

namespace {

using etank::tank::TankConfig;

TankConfig paper() {
  TankConfig config;
  config.initial_energy_j = 1e300;
  return config;
}

TankConfig banded(etank::tank::GateProfile profile) {
  TankConfig config;
  config.initial_energy_j = 1e6;
  config.threshold_j = 1e6 - 1e5;
  config.smooth_band_j = 2e5;
  config.smooth_profile = profile;
  return config;
}

volatile double sink;
volatile int faults;

template <class Tank>
[[gnu::noinline]] void run(Tank& tank, bool with_velocity, bool positions, std::size_t dofs, long ticks) {
  std::vector<double> w(dofs, 0.5), w_bar(dofs), qdot(dofs, 0.01), dq(dofs, 0.0001), q0(dofs, 0.1),
      q1(dofs, 0.1001);
  for (long k = 0; k < ticks; ++k) {
#ifdef ETANK_TICK_STATUS
    const auto gated = with_velocity ? tank.gate(w, qdot, w_bar) : tank.gate(w, w_bar);
    etank::tank::TankUpdate booked;
    if constexpr (requires { tank.update(w_bar, q0, q1); }) {
      booked = positions ? tank.update(w_bar, q0, q1) : tank.update_with_displacement(w_bar, dq);
    } else {
      booked = tank.update_with_displacement(w_bar, dq);
    }
    sink = booked.energy_j;
    if (etank::tank::is_fault(gated) | etank::tank::is_fault(booked.status)) [[unlikely]] faults = faults + 1;
#else
    if (with_velocity) {
      tank.gate(w, qdot, w_bar);
    } else {
      tank.gate(w, w_bar);
    }
    if constexpr (requires { tank.update(w_bar, q0, q1); }) {
      sink = positions ? tank.update(w_bar, q0, q1) : tank.update_with_displacement(w_bar, dq);
    } else {
      sink = tank.update_with_displacement(w_bar, dq);
    }
#endif
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  const std::string variant = argv[1];
  const long ticks = std::atol(argv[2]);
  using etank::tank::EnergyTank;
  using etank::tank::MultiPortTank;
  if (variant == "gate_update_1" || variant == "gate_update_7") {
    EnergyTank tank(paper());
    run(tank, false, true, variant == "gate_update_1" ? 1 : 7, ticks);
  } else if (variant == "hard") {
    EnergyTank tank(paper());
    run(tank, false, false, 7, ticks);
  } else if (variant == "linear" || variant == "cosine") {
    EnergyTank tank(banded(variant == "linear" ? etank::tank::GateProfile::linear : etank::tank::GateProfile::cosine));
    run(tank, false, false, 7, ticks);
  } else if (variant == "power") {
    TankConfig config = paper();
    config.power_limit_w = 1e-3;
    EnergyTank tank(config);
    run(tank, true, false, 7, ticks);
  } else if (variant == "refill") {
    TankConfig config = paper();
    config.rule = etank::tank::UpdateRule::exact;
    config.refill_stop_j = 2e300;
    EnergyTank tank(config);
    run(tank, false, false, 7, ticks);
  } else if (variant == "two_ports") {
    TankConfig config = paper();
    config.power_limit_w = 1e-3;
    MultiPortTank tank(config, {{"arm", 6, 1e-3}, {"gripper", 1, 1e-3}});
    run(tank, true, false, 7, ticks);
  } else if (variant == "two_ports_no_limit") {
    MultiPortTank tank(paper(), {{"arm", 6, std::nullopt}, {"gripper", 1, std::nullopt}});
    run(tank, false, false, 7, ticks);
  } else {
    return 2;
  }
  return faults == 0 ? 0 : 1;
}
