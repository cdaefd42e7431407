#include "tank/task_energy.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace etank::tank {
namespace {

TEST(TaskEnergy, MaxMeanAndP95OverEpisodes) {
  TaskEnergyEstimator estimator;
  for (int i = 1; i <= 21; ++i) estimator.add_episode(static_cast<double>(i));  // 1 … 21 J
  EXPECT_EQ(estimator.episodes(), 21u);
  EXPECT_DOUBLE_EQ(estimator.task_energy_j(), 21.0);
  EXPECT_DOUBLE_EQ(estimator.mean_j(), 11.0);
  EXPECT_DOUBLE_EQ(estimator.p95_j(), 20.0);  // rank 0.95·20 = 19 → the 20th value
}

TEST(TaskEnergy, P95InterpolatesBetweenOrderStatistics) {
  TaskEnergyEstimator estimator;
  estimator.add_episode(10.0);
  estimator.add_episode(0.0);
  EXPECT_DOUBLE_EQ(estimator.p95_j(), 9.5);
}

TEST(TaskEnergy, EmptyAndInvalidInputs) {
  TaskEnergyEstimator estimator;
  EXPECT_THROW(estimator.task_energy_j(), std::logic_error);
  EXPECT_THROW(estimator.add_episode(-1.0), std::invalid_argument);
  EXPECT_THROW(estimator.add_episode(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_EQ(estimator.episodes(), 0u);
}

TEST(TaskEnergy, InitialEnergySlightlyAboveTaskEnergy) {
  EXPECT_DOUBLE_EQ(initial_energy_above(4.0, 0.05), 4.2);
  EXPECT_DOUBLE_EQ(initial_energy_above(4.0, 0.0), 4.0);
  EXPECT_THROW(initial_energy_above(0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(initial_energy_above(-1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(initial_energy_above(1.0, -0.1), std::invalid_argument);
  EXPECT_THROW(initial_energy_above(std::numeric_limits<double>::infinity(), 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace etank::tank
