#pragma once
// What one training epoch adds up to — returns, energy, depletions and the learner's statistics, booked as
// the epoch runs — and the columns of its progress.csv row (rl/run_files.hpp) that these sums give.
#include <cstddef>
#include <limits>
#include <vector>

#include "rl/run_files.hpp"

namespace etank::rl {

struct EpochStats {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  double epoch_return = 0.0, energy_spent_j = 0.0;  // over every step of the epoch
  double episode_return_sum = 0.0, episode_energy_sum_j = 0.0, episode_energy_max_j = kNaN;
  int episodes = 0, depletions = 0, updates = 0;  // episodes that ended in the epoch; depleted ones; updates
  double alpha_sum = 0.0, actor_loss_sum = 0.0, critic_loss_sum = 0.0;
  std::vector<double> port_energy_spent_j;  // per named port of the tank, in its order

  /// An epoch with nothing booked, for a tank of `ports` named ports (0: the paper's single tank).
  explicit EpochStats(std::size_t ports = 0) : port_energy_spent_j(ports, 0.0) {}

  /// An episode that ended in this epoch, with its return and its ê at the end [J].
  void end_episode(double episode_return, double episode_energy_j);
  /// The row's return, energy, depletion, learner and port columns: means over the epoch's episodes or
  /// updates, NaN where it had none. The other columns (counters, time, evaluation) are the caller's.
  void fill(EpochRow& row) const;
};

}  // namespace etank::rl
