// The Cheetah through the CLI: `etank evaluate --env cheetah` writes its metrics and each leg's energy, and
// refuses Extended Termination with one line and no output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "../cli/cli_runner.hpp"
#include "io/csv.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::line_count;
using testing_support::run_etank;

class CheetahCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("etank_cheetah_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string out(const char* name) const { return (root_ / name).string(); }

  fs::path root_;
};

TEST_F(CheetahCli, EvaluateARandomPolicyWritesTheTasksMetrics) {
  const auto result = run_etank("evaluate --env cheetah --policy random --episodes 2 --out " + out("random"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const io::CsvTable episodes = io::read_csv((root_ / "random" / "episodes.csv").string());
  ASSERT_EQ(episodes.rows.size(), 2u);
  for (const auto& row : episodes.rows) {
    EXPECT_EQ(row[episodes.column("steps")], "1000");
    EXPECT_EQ(row[episodes.column("truncated")], "1");
    // Random torques: a few hundred watts at least, and more joint by joint than the tank's outflow.
    const double power_w = std::stod(row[episodes.column("mean_positive_power_w")]);
    const double outflow_w = std::stod(row[episodes.column("energy_spent")]) / (1000 * 0.05);
    EXPECT_GT(outflow_w, 100.0);
    EXPECT_GE(power_w, outflow_w);
    EXPECT_TRUE(std::isfinite(std::stod(row[episodes.column("mean_forward_velocity_m_s")])));
  }
}

TEST_F(CheetahCli, EvaluateWithTheLegsAsTankPortsLogsEachLeg) {
  const auto result = run_etank("evaluate --env cheetah --policy random --episodes 1 --tank extended_state "
                                "--tank-init 500 --tank-ports back:3,front:3 --log-steps --out " + out("legs"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const io::CsvTable episodes = io::read_csv((root_ / "legs" / "episodes.csv").string());
  const io::CsvTable steps = io::read_csv((root_ / "legs" / "steps.csv").string());
  ASSERT_EQ(steps.rows.size(), 1000u);
  const double back_j = std::stod(episodes.rows[0][episodes.column("energy_spent_back")]);
  const double front_j = std::stod(episodes.rows[0][episodes.column("energy_spent_front")]);
  const double total_j = std::stod(episodes.rows[0][episodes.column("energy_spent")]);
  EXPECT_GT(back_j, 0.0);
  EXPECT_GT(front_j, 0.0);
  EXPECT_NEAR(back_j + front_j, total_j, 1e-9 * total_j);
  EXPECT_EQ(episodes.rows[0][episodes.column("depleted")], "1") << "random torques spend 500 J within 50 s";
}

TEST_F(CheetahCli, ExtendedTerminationIsOneErrorLineWithoutOutput) {
  const auto result =
      run_etank("evaluate --env cheetah --policy random --episodes 1 --tank extended_termination --out " + out("et"));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_EQ(line_count(result.output), 1u) << result.output;
  EXPECT_NE(result.output.find("extended_state"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(root_ / "et"));
}

}  // namespace
}  // namespace etank
