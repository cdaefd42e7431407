#include "rl/epoch_stats.hpp"

#include <algorithm>
#include <cmath>

namespace etank::rl {
namespace {
double mean_or_nan(double sum, int count) { return count > 0 ? sum / count : EpochStats::kNaN; }
}  // namespace

void EpochStats::end_episode(double episode_return, double episode_energy_j) {
  episodes += 1;
  episode_return_sum += episode_return;
  episode_energy_sum_j += episode_energy_j;
  episode_energy_max_j =
      std::isnan(episode_energy_max_j) ? episode_energy_j : std::max(episode_energy_max_j, episode_energy_j);
}

void EpochStats::fill(EpochRow& row) const {
  row.epoch_return = epoch_return;
  row.episodes = episodes;
  row.mean_episode_return = mean_or_nan(episode_return_sum, episodes);
  row.epoch_energy_spent_j = energy_spent_j;
  row.mean_episode_energy_j = mean_or_nan(episode_energy_sum_j, episodes);
  row.max_episode_energy_j = episode_energy_max_j;
  row.depletions = depletions;
  row.alpha = mean_or_nan(alpha_sum, updates);
  row.actor_loss = mean_or_nan(actor_loss_sum, updates);
  row.critic_loss = mean_or_nan(critic_loss_sum, updates);
  row.port_energy_spent_j = port_energy_spent_j;
}

}  // namespace etank::rl
