#include "experiments/budget_profiles.hpp"

#include "io/error.hpp"

namespace etank::experiments {

BudgetProfile budget_profile(const std::string& name) {
  // full: configs/cheetah.yaml unchanged (the zoo's HalfCheetah SAC: [256, 256], 1M steps), four budgets and
  // four penalties, three seeds — hours per run: for `--launcher slurm`.
  if (name == "full") return {"full", {}, {0.25, 0.5, 0.75, 1.0}, {0.5, 1.0, 2.0, 4.0}, 2.0, 5.0, 10, "0,1,2"};
  if (name == "quick") {
    // Differences from full: [64, 64] networks, 300 training episodes (300k steps) instead of 1000, 5000 random
    // warm-up steps instead of 10000, evaluated every 25 episodes on 5 episodes (as the config), three budgets
    // and three penalties, two seeds, 5 inference episodes: 14 runs, about an hour of CPU (≈ 0.7 ms a training
    // step at [64, 64] here).
    return {"quick",
            {"sac.hidden_layers=[64,64]", "schedule.training_episodes=300", "schedule.learning_starts=5000",
             "sac.buffer_capacity=300000"},
            {0.25, 0.5, 1.0},
            {1.0, 2.0, 4.0},
            2.0,
            5.0,
            5,
            "0,1"};
  }
  if (name == "smoke") {
    return {"smoke",
            {"sac.hidden_layers=[16,16]", "schedule.training_episodes=2", "schedule.training_episode_steps=100",
             "schedule.learning_starts=50", "evaluation.every_episodes=1", "evaluation.episodes=1",
             "evaluation.episode_steps=100", "sac.batch_size=32", "sac.buffer_capacity=1000"},
            {0.5},
            {1.0},
            1.0,
            1.0,
            1,
            "0"};
  }
  throw UserError("unknown budget study profile '" + name + "' (known: quick, full, smoke)");
}

}  // namespace etank::experiments
