#pragma once
// The training loop of `etank train`: collect → store → update → log → checkpoint, epoch by epoch.
//
// Schedule (Table I): epochs × steps_per_epoch env steps; episodes end at terminated, at the environment's
// own time limit or after steps_per_trajectory steps (truncated). The first steps_before_training env steps
// only collect (with gSDE on the untrained actor, as the authors did, or uniform random actions). After
// that, the epoch's gradient_steps updates are interleaved evenly with collection: after env step k of an
// epoch, floor((k+1)·G/S) − floor(k·G/S) updates run (Table I's Pendulum: one update every 5 env steps), so
// the policy that collects improves during the epoch instead of once at its end.
//
// Run directory: config.yaml (resolved config), progress.csv (one row per epoch, rewritten atomically),
// checkpoints/latest and checkpoints/best, policy.pt (deterministic actor, TorchScript, normalisation
// folded in). --resume continues from checkpoints/latest (progress rows after it are dropped).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>

#include "config/train_config.hpp"
#include "envs/env.hpp"

namespace etank::rl {

struct TrainOptions {
  std::filesystem::path run_dir;
  bool resume = false;                      // continue from run_dir/checkpoints/latest
  std::function<std::unique_ptr<envs::Env>()> make_env;  // one for training, one for evaluation episodes
  std::ostream* log = nullptr;              // progress lines (nullptr: silent)
  bool progress_bar = false;                // redraw one line (terminal) instead of one line per epoch
};

struct TrainSummary {
  int epochs_done = 0;                      // total, including epochs before a resume
  std::int64_t env_steps = 0;
  std::int64_t grad_steps = 0;
  std::int64_t episodes_started = 0;        // in this invocation
  std::int64_t exploration_resets = 0;      // in this invocation (gSDE W draws)
  double last_mean_episode_return = 0.0;
};

// Throws UserError for unusable inputs (environment sizes that do not match a resumed run, unreadable or
// corrupt checkpoints, unwritable files).
TrainSummary train(const config::TrainConfig& config, const TrainOptions& options);

}  // namespace etank::rl
