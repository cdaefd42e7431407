// `etank bench`: quick in-binary speed figures (the Google Benchmark suite under bench/ is the reference).
#include <fmt/format.h>

#include <chrono>
#include <stdexcept>
#include <vector>

#include "cli/commands.hpp"
#include "runtime/platform.hpp"
#include "tank/energy_tank.hpp"

namespace etank::cli {
namespace {

double tank_step_ns(int dofs, int iterations) {
  tank::TankConfig config;
  config.initial_energy_j = 1e300;  // never depletes: measures the open-gate path
  tank::EnergyTank energy_tank(config);
  std::vector<double> w(dofs, 0.5), w_bar(dofs), q0(dofs, 0.1), q1(dofs, 0.1001);
  int faults = 0;  // read as a torque loop reads the statuses: each tick's, every tick
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < iterations; ++i) {
    const tank::TickStatus gated = energy_tank.gate(w, w_bar);
    const tank::TankUpdate booked = energy_tank.update(w_bar, q0, q1);
    faults += static_cast<int>(tank::is_fault(gated) | tank::is_fault(booked.status));
  }
  const auto stop = std::chrono::steady_clock::now();
  if (faults > 0) throw std::logic_error(fmt::format("etank bench tank: {} ticks faulted", faults));
  volatile double sink = energy_tank.level();
  (void)sink;
  return std::chrono::duration<double, std::nano>(stop - start).count() / iterations;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Quick speed figures (see bench/ for the full suite)");
  // Figures depend on the BLAS kernel and thread counts: every report starts with them (printed by each
  // benchmark once its own settings, e.g. the learner's BLAS threads, are made).
  auto* tank_bench = bench->add_subcommand("tank", "ns per gate+update");
  tank_bench->callback([] {
    fmt::print("{}\n", runtime::platform_summary_line());
    for (int dofs : {1, 7}) fmt::print("tank gate+update, {} DoF: {:.1f} ns\n", dofs, tank_step_ns(dofs, 5000000));
  });
#ifdef ETANK_HAVE_RL
  add_bench_learner_command(*bench);
#endif
  bench->require_subcommand(1);
}

}  // namespace etank::cli
