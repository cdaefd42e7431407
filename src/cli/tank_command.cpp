// `etank tank demo`: drives one tank with a synthetic 1-DoF trajectory and prints the energy table, so the
// update rules can be seen at work without any simulator.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

#include "cli/commands.hpp"
#include "io/error.hpp"
#include "tank/energy_tank.hpp"

namespace etank::cli {
namespace {

struct DemoOptions {
  int steps = 20;
  double dt_s = 0.1;
  double initial_energy_j = 0.5;
  double threshold_j = 0.0;
  std::string rule = "no_refill";
};

// q(t) = 0.3 sin(2π·0.5·t) rad, and a torque that pushes along the motion at first and against it later,
// so both positive and negative power (and, for the exact rule, refills) appear.
double joint_angle_rad(double t_s) { return 0.3 * std::sin(2.0 * std::numbers::pi * 0.5 * t_s); }
double torque_nm(double t_s) { return 2.0 * std::cos(2.0 * std::numbers::pi * 0.35 * t_s); }

void run_demo(const DemoOptions& options) {
  tank::TankConfig config;
  config.initial_energy_j = options.initial_energy_j;
  config.threshold_j = options.threshold_j;
  config.rule = tank::parse_update_rule(options.rule);
  tank::EnergyTank energy_tank(config);

  fmt::print("energy tank demo: rule={}, e0={} J, eps={} J, dt={} s\n", options.rule, config.initial_energy_j,
             config.threshold_j, options.dt_s);
  fmt::print("{:>4} {:>7} {:>10} {:>10} {:>11} {:>11} {:>11} {:>6}\n", "k", "t[s]", "w[N·m]", "w̄[N·m]", "Δq[rad]",
             "Δe[J]", "level[J]", "spent[J]");
  for (int k = 0; k < options.steps; ++k) {
    const double t = k * options.dt_s;
    const double w[1] = {torque_nm(t)};
    double w_bar[1];
    const tank::TickStatus gated = energy_tank.gate(w, w_bar);
    const double q_before[1] = {joint_angle_rad(t)};
    const double q_after[1] = {joint_angle_rad(t + options.dt_s)};
    const tank::TankUpdate booked = energy_tank.update(w_bar, q_before, q_after);
    for (const tank::TickStatus status : {gated, booked.status}) {
      if (tank::is_fault(status)) {
        throw UserError(fmt::format("etank tank demo: step {}: {}", k, tank::describe(status)));
      }
    }
    const double delta_e = booked.energy_j;
    fmt::print("{:>4} {:>7.2f} {:>10.4f} {:>10.4f} {:>11.5f} {:>11.5f} {:>11.5f} {:>8.5f}{}\n", k, t, w[0], w_bar[0],
               q_after[0] - q_before[0], delta_e, energy_tank.level(), energy_tank.spent(),
               energy_tank.depleted() ? "  depleted" : "");
  }
  fmt::print("final: level {:.6f} J, spent {:.6f} J, refilled {:.6f} J, depleted: {}\n", energy_tank.level(),
             energy_tank.spent(), energy_tank.refilled(), energy_tank.depleted() ? "yes" : "no");
}

}  // namespace

void add_tank_command(CLI::App& app) {
  auto* tank_cmd = app.add_subcommand("tank", "Energy-tank tools that need no simulator");
  tank_cmd->require_subcommand(1);
  auto* demo = tank_cmd->add_subcommand("demo", "Drive a tank with a synthetic 1-DoF trajectory");
  auto options = std::make_shared<DemoOptions>();
  demo->add_option("--steps", options->steps, "Number of sampling intervals")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  demo->add_option("--dt", options->dt_s, "Sampling interval T [s]")->capture_default_str()->check(CLI::PositiveNumber);
  demo->add_option("--tank-init", options->initial_energy_j, "Initial energy e0 [J]")->capture_default_str();
  demo->add_option("--tank-threshold", options->threshold_j, "Depletion threshold ε [J]")->capture_default_str();
  demo->add_option("--tank-rule", options->rule, "Update rule")
      ->capture_default_str()
      ->check(CLI::IsMember({"no_refill", "exact"}));
  demo->callback([options] { run_demo(*options); });
}

}  // namespace etank::cli
