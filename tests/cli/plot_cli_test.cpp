// `etank plot steps` (issue 18's figure): two gated Pendulum runs, the hard switch and a smooth band, drawn
// as torque and tank level over time; the printed largest step-to-step torque change is the jump at
// depletion, and the smooth band must make it smaller. Bad requests are one-line errors that write nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>

#include "cli_runner.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::run_etank;

class PlotCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("etank_plot_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  fs::path root_;
};

// The torque jump of one run as the command prints it.
double printed_jump(const std::string& output, const std::string& run) {
  const std::regex line(run + " +tau_0 +largest step-to-step change ([0-9.e+-]+) at t = ([0-9.]+) s");
  std::smatch match;
  if (!std::regex_search(output, match, line)) return -1.0;
  return std::stod(match[1]);
}

TEST_F(PlotCli, TheSmoothBandMakesTheTorqueJumpAtDepletionSmaller) {
  // Full torque from rest drains 1 J within the episode; the band fades it out over the last 0.5 J.
  const std::string run = "evaluate --env pendulum --policy constant:1 --episodes 1 --seed 4 --tank inference "
                          "--tank-init 1 --log-steps --out ";
  ASSERT_EQ(run_etank(run + (root_ / "hard").string()).exit_code, 0);
  ASSERT_EQ(run_etank(run + (root_ / "smooth").string() + " --tank-smooth-band 0.5").exit_code, 0);
  const fs::path png = root_ / "depletion.png";
  const auto plotted = run_etank("plot steps --run hard=" + (root_ / "hard").string() + " --run smooth=" +
                                 (root_ / "smooth").string() + " --column tau_0 --column tank --out " + png.string());
  ASSERT_EQ(plotted.exit_code, 0) << plotted.output;
  EXPECT_GT(fs::file_size(png), 10'000u);
  const double hard = printed_jump(plotted.output, "hard"), smooth = printed_jump(plotted.output, "smooth");
  ASSERT_GT(hard, 0.0) << plotted.output;
  ASSERT_GT(smooth, 0.0) << plotted.output;
  // The hard switch drops the whole torque (1 N·m of the constant policy, times the actuator's gear) in one
  // interval; the cosine band spreads it over the band's many intervals.
  EXPECT_LT(smooth, 0.5 * hard) << plotted.output;
}

TEST_F(PlotCli, BadRequestsAreOneLineErrors) {
  const fs::path png = root_ / "f.png";
  const std::string cases[] = {
      "plot steps --run nolabel --column tau_0 --out " + png.string(),
      "plot steps --run a=" + (root_ / "missing").string() + " --column tau_0 --out " + png.string(),
      "plot steps --run a=" + root_.string() + " --column tau_0 --out " + (root_ / "f.svg").string(),
  };
  for (const std::string& arguments : cases) {
    const auto result = run_etank(arguments);
    EXPECT_EQ(result.exit_code, 2) << arguments << "\n" << result.output;
    EXPECT_LE(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
  }
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
}  // namespace etank
