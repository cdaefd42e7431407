#include "tank/passivity_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace etank::tank {
namespace {

TEST(PassivityMonitor, ResidualIsStorageChangeMinusPortWork) {
  PassivityMonitor monitor(1e-6);
  EXPECT_DOUBLE_EQ(monitor.record(10.0, 9.0, 0.5), -1.5);
  EXPECT_DOUBLE_EQ(monitor.record(9.0, 9.5, 0.5), 0.0);  // all growth explained by the port
  EXPECT_EQ(monitor.violations(), 0u);
  EXPECT_DOUBLE_EQ(monitor.max_residual_j(), 0.0);
  EXPECT_EQ(monitor.steps(), 2u);
}

TEST(PassivityMonitor, CountsStepsAboveTolerance) {
  PassivityMonitor monitor(0.01);
  monitor.record(0.0, 0.005, 0.0);  // within tolerance
  monitor.record(0.0, 0.5, 0.0);    // energy from nowhere
  EXPECT_EQ(monitor.violations(), 1u);
  EXPECT_DOUBLE_EQ(monitor.max_residual_j(), 0.5);
  monitor.reset();
  EXPECT_EQ(monitor.violations(), 0u);
  EXPECT_EQ(monitor.steps(), 0u);
  EXPECT_TRUE(std::isinf(monitor.max_residual_j()));
}

TEST(PassivityMonitor, NanResidualIsAViolationAndSticks) {
  PassivityMonitor monitor(0.01);
  monitor.record(0.0, std::numeric_limits<double>::quiet_NaN(), 0.0);
  monitor.record(0.0, 1.0, 0.0);
  EXPECT_EQ(monitor.violations(), 2u);
  EXPECT_TRUE(std::isnan(monitor.max_residual_j()));
}

TEST(PassivityMonitor, RejectsBadTolerance) {
  EXPECT_THROW(PassivityMonitor(-1.0), std::invalid_argument);
  EXPECT_THROW(PassivityMonitor(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
}  // namespace etank::tank
