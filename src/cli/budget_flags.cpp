#include "cli/budget_flags.hpp"

#include <fmt/format.h>

#include "experiments/study_files.hpp"
#include "io/error.hpp"
#include "stack/registry.hpp"

namespace etank::cli {
namespace {

bool given(const CLI::App& command, const std::string& flag) { return command.get_option(flag)->count() > 0; }

// φ∞'s gait from its evaluation, the power over the control period of the task c trains on.
experiments::MeasuredGait measured(const std::string& dir, const config::TrainConfig& c) {
  const double control_dt_s = stack::make_env(stack::env_config_of(c, 1))->spec().control_dt_s;
  return experiments::read_measured_gait(dir, control_dt_s);
}

void require_source(const CLI::App& train, const std::string& scale_flag, const std::string& from_flag) {
  if (given(train, scale_flag) && !given(train, from_flag))
    throw UserError(fmt::format("{} scales the measurement of {} DIR: give that too", scale_flag, from_flag));
}

// P_in = scale·P∞ with e_max = capacity·P_in, starting full: the budget the study compares φ∞ and φ_λ with.
void apply_recharge_from(const BudgetFlags& flags, const CLI::App& train, config::TrainConfig& c) {
  for (const char* conflicting : {"--tank-recharge", "--tank-max", "--tank-init", "--tank-init-from"}) {
    if (train.get_option_no_throw(conflicting) && given(train, conflicting))
      throw UserError(fmt::format("--tank-recharge-from sets P_in, e_max and e0: {} conflicts with it", conflicting));
  }
  const auto gait = measured(flags.tank_recharge_from, c);
  const double recharge_w = flags.tank_recharge_scale * gait.mean_outflow_power_w;
  c.tank.recharge_w = recharge_w;
  c.tank.max_energy_j = flags.tank_capacity_s * recharge_w;
  c.tank.initial_energy_j = *c.tank.max_energy_j;
}

}  // namespace

void add_budget_flags(CLI::App& train, BudgetFlags& flags) {
  train.add_option("--power-penalty-from", flags.power_penalty_from,
                   "Penalise power relative to a measured policy: λ = scale/P∞ from DIR/summary.json "
                   "(an etank evaluate --out DIR of φ∞)");
  train.add_option("--power-penalty-scale", flags.power_penalty_scale, "The scale of --power-penalty-from")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  train.add_option("--tank-recharge-from", flags.tank_recharge_from,
                   "Recharge the tank relative to a measured policy: P_in = scale·P∞ from DIR/summary.json");
  train.add_option("--tank-recharge-scale", flags.tank_recharge_scale, "The scale of --tank-recharge-from")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  train.add_option("--tank-capacity-s", flags.tank_capacity_s,
                   "With --tank-recharge-from: e_max = this many seconds of P_in, and e0 = e_max [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

const std::vector<std::string>& budget_flag_names() {
  static const std::vector<std::string> names = {"--power-penalty-from", "--power-penalty-scale",
                                                 "--tank-recharge-from", "--tank-recharge-scale",
                                                 "--tank-capacity-s"};
  return names;
}

void apply_budget_flags(const BudgetFlags& flags, const CLI::App& train, config::TrainConfig& c) {
  require_source(train, "--power-penalty-scale", "--power-penalty-from");
  require_source(train, "--tank-recharge-scale", "--tank-recharge-from");
  require_source(train, "--tank-capacity-s", "--tank-recharge-from");
  if (given(train, "--power-penalty-from")) {
    const auto gait = measured(flags.power_penalty_from, c);
    c.env.power_penalty_per_w = flags.power_penalty_scale / gait.mean_outflow_power_w;
  }
  if (given(train, "--tank-recharge-from")) apply_recharge_from(flags, train, c);
}

}  // namespace etank::cli
