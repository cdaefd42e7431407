// tank::EnergyWindow against the definition, max over k of the sum of the last N outflows (rapidcheck).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tank/energy_window.hpp"

namespace etank::tank {
namespace {

// The definition, summed window by window: windows shorter than N at the start count as they are.
double brute_force_max(const std::vector<double>& outflow_j, std::size_t n) {
  double best = 0.0;
  for (std::size_t k = 0; k < outflow_j.size(); ++k) {
    double sum = 0.0;
    for (std::size_t i = (k + 1 >= n ? k + 1 - n : 0); i <= k; ++i) sum += outflow_j[i];
    best = std::max(best, sum);
  }
  return best;
}

rc::Gen<std::vector<double>> outflows() {
  return rc::gen::container<std::vector<double>>(
      rc::gen::map(rc::gen::inRange(0, 10001), [](int v) { return v / 1000.0; }));
}

RC_GTEST_PROP(EnergyWindowProperty, MaximumIsTheLargestSumOfNConsecutiveOutflows, ()) {
  const auto outflow_j = *outflows();
  const auto n = static_cast<std::size_t>(*rc::gen::inRange(1, 40));
  EnergyWindow window(n);
  for (double e : outflow_j) window.add(e);
  const double expected = brute_force_max(outflow_j, n);
  RC_ASSERT(std::abs(window.max_j() - expected) <= 1e-9 * (1.0 + expected));
}

RC_GTEST_PROP(EnergyWindowProperty, ResetStartsTheWindowsAgainAndKeepsTheMaximum, ()) {
  const auto first = *outflows(), second = *outflows();
  const auto n = static_cast<std::size_t>(*rc::gen::inRange(1, 40));
  EnergyWindow window(n);
  for (double e : first) window.add(e);
  window.reset();
  for (double e : second) window.add(e);
  // No window spans the reset: the maximum is the larger of the two episodes' own.
  const double expected = std::max(brute_force_max(first, n), brute_force_max(second, n));
  RC_ASSERT(std::abs(window.max_j() - expected) <= 1e-9 * (1.0 + expected));
}

TEST(EnergyWindow, EachAddReturnsTheWindowEndingThere) {
  EnergyWindow window(2);
  EXPECT_DOUBLE_EQ(window.add(1.0), 1.0);
  EXPECT_DOUBLE_EQ(window.add(2.0), 3.0);
  EXPECT_DOUBLE_EQ(window.add(4.0), 6.0);
  EXPECT_DOUBLE_EQ(window.add(0.5), 4.5);
  EXPECT_DOUBLE_EQ(window.max_j(), 6.0);
  window.clear_max();
  EXPECT_DOUBLE_EQ(window.max_j(), 0.0);
  EXPECT_DOUBLE_EQ(window.add(0.25), 0.75);
  EXPECT_EQ(window.window_intervals(), 2u);
}

TEST(EnergyWindow, NanSticksInTheMaximum) {
  EnergyWindow window(3);
  window.add(1.0);
  window.add(std::nan(""));
  window.add(5.0);
  EXPECT_TRUE(std::isnan(window.max_j()));
}

TEST(EnergyWindow, AWindowOfNoIntervalIsRefused) { EXPECT_THROW(EnergyWindow(0), std::invalid_argument); }

}  // namespace
}  // namespace etank::tank
