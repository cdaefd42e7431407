#pragma once
// Numerical guards of training: a NaN or Inf (or a value float32 cannot hold: the replay buffer and the networks
// are float32) stops training where it arises, with the step and the quantity named, before anything is saved
// from it. The last checkpoint on disk was written from finite values and stays as it was.
#include <fmt/format.h>

#include <cfloat>
#include <cmath>
#include <filesystem>
#include <span>
#include <string>

#include "rl/learner.hpp"

namespace etank::rl {

class DivergenceGuard {
 public:
  DivergenceGuard(std::filesystem::path checkpoints, int last_checkpoint_epoch)
      : checkpoints_(std::move(checkpoints)), last_checkpoint_epoch_(last_checkpoint_epoch) {}
  void checkpoint_written(int epoch) { last_checkpoint_epoch_ = epoch; }

  // `where` is a callable giving the place ("epoch 3, env step 450"): formatted only when something is wrong.
  template <class Where>
  void check_values(const Where& where, const char* quantity, std::span<const double> values) const {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!fits_float32(values[i])) stop(where(), fmt::format("{} component {} is {}", quantity, i, values[i]));
  }
  template <class Where>
  void check_reward(const Where& where, double reward) const {
    if (!fits_float32(reward)) stop(where(), fmt::format("the environment's reward is {}", reward));
  }
  // `where`: e.g. "epoch 3, gradient step 1201".
  void check_update(const std::string& where, const UpdateStats& stats) const;
  // Losses can stay finite while a gradient poisons the weights: nothing non-finite goes into a checkpoint.
  void check_learner(int epoch, const Learner& learner) const;

 private:
  static bool fits_float32(double value) { return std::isfinite(value) && std::abs(value) <= FLT_MAX; }
  [[noreturn]] void stop(const std::string& where, const std::string& what) const;

  std::filesystem::path checkpoints_;
  int last_checkpoint_epoch_;
};

}  // namespace etank::rl
