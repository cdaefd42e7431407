#pragma once
// The budgets the energy-budget study (budget_study.hpp) runs at: `full` (configs/cheetah.yaml as
// rl-baselines3-zoo trains HalfCheetah: 1M steps per run, hours each — for `--launcher slurm`), `quick` (about
// a core-hour of CPU here) and `smoke` (the integration test, seconds). A profile is the training
// `--set` overrides on the config file, the grid of budgets and penalties, and the inference budget; its
// differences from `full` are its whole text.
#include <string>
#include <vector>

namespace etank::experiments {

struct BudgetProfile {
  std::string name;                    // full | quick | smoke
  std::vector<std::string> overrides;  // `--set` overrides of every training run, after the config file
  // φ_P: P_in = scale × P∞, φ∞'s measured mean outflow power [W] (the tank's booked Δe per second).
  std::vector<double> power_scales;
  // φ_λ: λ = scale / P∞ [reward per W]: at scale 1, spending φ∞'s mean power costs one unit of reward a step
  // (on the Cheetah, whose reward is its speed in m/s, as much as 1 m/s earns).
  std::vector<double> penalty_scales;
  double capacity_s = 2.0;             // e_max = capacity_s × P_in [J]; every episode starts full (e0 = e_max)
  double window_s = 5.0;               // W of the bound e_max + P_in·W that the report checks [s]
  int inference_episodes = 10;         // evaluation episodes per trained policy (and for measuring P∞, v∞)
  std::string default_seeds;           // used when --seeds is not given
};

// Throws UserError for an unknown name, listing the known profiles.
BudgetProfile budget_profile(const std::string& name);

}  // namespace etank::experiments
