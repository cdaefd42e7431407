#include "rl/epoch_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace etank::rl {
namespace {

TEST(EpochStats, AnEpochWithoutEpisodesOrUpdatesHasNoMeans) {
  const EpochStats stats(2);
  EpochRow row;
  stats.fill(row);
  EXPECT_EQ(row.episodes, 0);
  EXPECT_TRUE(std::isnan(row.mean_episode_return));
  EXPECT_TRUE(std::isnan(row.mean_episode_energy_j));
  EXPECT_TRUE(std::isnan(row.max_episode_energy_j)) << "not 0 J: no episode ended";
  EXPECT_TRUE(std::isnan(row.alpha));
  EXPECT_TRUE(std::isnan(row.critic_loss));
  EXPECT_EQ(row.port_energy_spent_j, (std::vector<double>{0.0, 0.0}));
}

TEST(EpochStats, EpisodesAndUpdatesAreAveragedAndTheLargestEnergyKept) {
  EpochStats stats;
  stats.epoch_return = 31.0;
  stats.energy_spent_j = 9.5;
  stats.end_episode(10.0, 2.0);
  stats.end_episode(20.0, 5.0);
  stats.end_episode(0.0, 0.5);
  stats.depletions = 1;
  stats.updates = 4;
  stats.alpha_sum = 2.0;
  stats.actor_loss_sum = -8.0;
  stats.critic_loss_sum = 1.0;
  EpochRow row;
  stats.fill(row);
  EXPECT_EQ(row.epoch_return, 31.0);
  EXPECT_EQ(row.epoch_energy_spent_j, 9.5);
  EXPECT_EQ(row.episodes, 3);
  EXPECT_DOUBLE_EQ(row.mean_episode_return, 10.0);
  EXPECT_DOUBLE_EQ(row.mean_episode_energy_j, 2.5);
  EXPECT_EQ(row.max_episode_energy_j, 5.0);
  EXPECT_EQ(row.depletions, 1);
  EXPECT_EQ(row.alpha, 0.5);
  EXPECT_EQ(row.actor_loss, -2.0);
  EXPECT_EQ(row.critic_loss, 0.25);
  EXPECT_TRUE(row.port_energy_spent_j.empty());
}

}  // namespace
}  // namespace etank::rl
