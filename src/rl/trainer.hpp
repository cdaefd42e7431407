#pragma once
// The training loop of `etank train`, in the shape of Stable-Baselines3's OffPolicyAlgorithm.learn() (the
// authors' code): until training_episodes × training_episode_steps env steps are done,
//   collect a rollout   train_freq env steps with the current policy (gSDE on the untrained actor during the
//                       learning_starts warm-up), stored in the replay buffer
//   train               gradient_steps updates after the rollout (update_order after_rollout, SB3), or spread
//                       evenly over its steps (interleaved)
//   end of an epoch     every training_episode_steps env steps: a progress.csv row, a deterministic
//                       evaluation every evaluation.every_episodes epochs (the best one kept as
//                       checkpoints/best), checkpoints/latest every run.checkpoint_every_epochs epochs
// Training episodes end when the environment terminates (e.g. Extended Termination) or at their time limit
// (truncated: the learner still bootstraps). The run directory's files are described in rl/run_files.hpp.
// --resume continues from checkpoints/latest (progress rows after it are dropped; the episode in progress at
// the checkpoint is not restored: the resumed run starts a new one).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>

#include "config/train_config.hpp"
#include "core/env.hpp"

namespace etank::rl {

struct TrainOptions {
  std::filesystem::path run_dir;
  bool resume = false;  // continue from run_dir/checkpoints/latest
  // Builds an environment whose episodes are cut (truncated) after max_episode_steps agent steps: the trainer
  // asks for schedule.training_episode_steps to train and evaluation.episode_steps to evaluate, and stops with a
  // UserError if an environment does not keep to it.
  std::function<std::unique_ptr<core::Env>(int max_episode_steps)> make_env;
  std::ostream* log = nullptr;  // progress lines (nullptr: silent)
  // Polled at every env step; when it returns true training stops there (the epoch in progress is dropped, the
  // last checkpoint stays) and train() returns with `interrupted` set.
  std::function<bool()> stop_requested;
  bool progress_bar = false;    // redraw one line (terminal) instead of one line per epoch
};

struct TrainSummary {
  bool already_complete = false;       // the resumed run had done all its epochs: nothing was changed
  bool interrupted = false;            // stopped by TrainOptions::stop_requested
  int last_checkpoint_epoch = 0;       // the epoch of checkpoints/latest when train() returned
  int epochs_done = 0;                 // total, including epochs before a resume
  int epochs_total = 0;
  std::int64_t env_steps = 0;
  std::int64_t grad_steps = 0;
  std::int64_t episodes_started = 0;   // in this invocation
  std::int64_t exploration_resets = 0; // in this invocation (gSDE W draws)
  double last_mean_episode_return = 0.0;
  double best_eval_return = 0.0;       // NaN when no evaluation has run
};

// Throws UserError for unusable inputs (environment sizes that do not match a resumed run, an environment
// that ignores the requested episode length, unreadable or corrupt checkpoints, unwritable files) and when
// training diverges (rl/divergence_guard.hpp).
TrainSummary train(const config::TrainConfig& config, const TrainOptions& options);

}  // namespace etank::rl
