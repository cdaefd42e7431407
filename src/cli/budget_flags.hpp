#pragma once
// `etank train`'s flags that set a run's energy limit relative to a measured policy — how the energy-budget
// study (experiments/budget_study.hpp) hands φ∞'s mean outflow power P∞ [W] (read from an
// `etank evaluate --out DIR` summary) to runs it plans before φ∞ has trained:
//   --power-penalty-from DIR --power-penalty-scale S    env.power_penalty_per_w λ = S/P∞ (at S = 1, φ∞'s
//                                                       mean power costs one unit of reward per step)
//   --tank-recharge-from DIR --tank-recharge-scale S    the recharging tank refilled at P_in = S·P∞, holding
//       [--tank-capacity-s T]                           e_max = T·P_in, every episode starting full (e0 = e_max)
// The values are resolved once, when the run starts, and recorded in its config.yaml.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "config/train_config.hpp"

namespace etank::cli {

struct BudgetFlags {
  std::string power_penalty_from;
  double power_penalty_scale = 1.0;
  std::string tank_recharge_from;
  double tank_recharge_scale = 1.0;
  double tank_capacity_s = 2.0;
};

void add_budget_flags(CLI::App& train, BudgetFlags& flags);

// The flags' names: a resumed run refuses them (they would change the recorded run).
const std::vector<std::string>& budget_flag_names();

// Sets the penalty / recharging tank of c from the flags given. Throws UserError for a scale without its
// --…-from, a measurement that cannot be read, or a flag that conflicts with an explicit setting.
void apply_budget_flags(const BudgetFlags& flags, const CLI::App& train, config::TrainConfig& c);

}  // namespace etank::cli
