#include "experiments/plot.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/error.hpp"

namespace etank::experiments {
namespace {

namespace fs = std::filesystem;

TEST(SummarizeRuns, MeanWithMinMaxBand) {
  const auto s = summarize_runs("a", {0, 1, 2}, {{1, 2, 3}, {3, 4, 5, 99}}, Band::min_max);
  ASSERT_EQ(s.x.size(), 3u);
  EXPECT_DOUBLE_EQ(s.mean[0], 2.0);
  EXPECT_DOUBLE_EQ(s.low[1], 2.0);
  EXPECT_DOUBLE_EQ(s.high[2], 5.0);
}

TEST(SummarizeRuns, StdBandAndShortestRun) {
  const auto s = summarize_runs("b", {0, 1, 2}, {{0, 0}, {2, 4, 6}}, Band::standard_deviation);
  ASSERT_EQ(s.x.size(), 2u);
  EXPECT_DOUBLE_EQ(s.mean[1], 2.0);
  EXPECT_DOUBLE_EQ(s.low[1], 0.0);
  EXPECT_DOUBLE_EQ(s.high[1], 4.0);
  EXPECT_THROW(summarize_runs("c", {0}, {}, Band::min_max), std::invalid_argument);
}

TEST(RenderBandPlot, WritesANonEmptyPng) {
  const fs::path dir = fs::temp_directory_path() / ("etank_plot_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PlotSpec spec{"energy", "step", "ê [J]", false, {}};
  spec.series.push_back(summarize_runs("φ∞", {0, 1, 2, 3}, {{0, 1, 2, 3}, {0, 2, 3, 5}}, Band::min_max));
  spec.series.push_back(summarize_runs("φ_e0 'quoted'", {0, 1, 2, 3}, {{0, 0.5, 1, 1}}, Band::min_max));
  const fs::path png = dir / "figure.png";
  render_band_plot(spec, png);
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_GT(fs::file_size(png), 1000u);
  int leftovers = 0;
  for (const auto& entry : fs::directory_iterator(dir)) leftovers += entry.path() != png;
  EXPECT_EQ(leftovers, 0) << "temporary plot files must be cleaned up";
  fs::remove_all(dir);
}

TEST(RenderBandPlot, UnwritableDestinationIsAUserError) {
  PlotSpec spec{"t", "x", "y", false, {summarize_runs("s", {0, 1}, {{0, 1}}, Band::min_max)}};
  EXPECT_THROW(render_band_plot(spec, "/proc/no/such/dir/figure.png"), UserError);
}

}  // namespace
}  // namespace etank::experiments
