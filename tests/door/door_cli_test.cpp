// `etank reproduce door` end to end on a tiny study, and its one-line errors without partial output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>

#include "../cli/cli_runner.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::line_count;
using testing_support::run_etank;

class ReproduceDoorCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("etank_door_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string out(const char* name) const { return (root_ / name).string(); }

  fs::path root_;
};

TEST_F(ReproduceDoorCli, WritesTheFigureSummaryAndEpisodesOfAllFourConditions) {
  const auto result = run_etank("reproduce door --episodes 2 --out " + out("study"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const fs::path dir = root_ / "study";
  EXPECT_GT(fs::file_size(dir / "fig5_energy.png"), 1000u);
  std::ifstream json_file(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  const double task_energy_j = summary.at("task_energy_j");
  EXPECT_GT(task_energy_j, 1.0);
  ASSERT_EQ(summary.at("conditions").size(), 4u);
  for (const auto& condition : summary.at("conditions")) {
    const std::string name = condition.at("name");
    EXPECT_EQ(condition.at("episodes"), 2) << name;
    const io::CsvTable episodes = io::read_csv(dir / name / "episodes.csv");
    EXPECT_EQ(episodes.rows.size(), 2u) << name;
    episodes.column("mean_hinge_angle_rad");
    episodes.column("mean_success");
  }
  const auto& tank_field = summary.at("conditions").at(3);
  EXPECT_EQ(tank_field.at("name"), "phi_estar_field");
  EXPECT_EQ(tank_field.at("depletions"), 2);
  EXPECT_LE(double(tank_field.at("max_energy_spent_j")), task_energy_j + 0.5);
  EXPECT_GT(double(summary.at("conditions").at(2).at("mean_energy_spent_j")), 2.0 * task_energy_j);
  const io::CsvTable curves = io::read_csv(dir / "energy_curves.csv");
  EXPECT_EQ(curves.rows.size(), 500u);
  EXPECT_TRUE(fs::exists(dir / "summary.md"));
}

TEST_F(ReproduceDoorCli, RunsOnTheRobosuiteDoorWithItsEightActions) {
  // --env door_robosuite: 20 Hz, 500 steps, the gripper's 8th action (closing here), the field on its hand.
  const auto result = run_etank("reproduce door --env door_robosuite --policy constant:0,0,0,0,0,0,0,1 --episodes 1 "
                                "--out " + out("robosuite"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const fs::path dir = root_ / "robosuite";
  std::ifstream json_file(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  ASSERT_EQ(summary.at("conditions").size(), 4u);
  EXPECT_GT(double(summary.at("task_energy_j")), 0.0);
  EXPECT_EQ(summary.at("conditions").at(3).at("depletions"), 1);
  EXPECT_EQ(io::read_csv(dir / "energy_curves.csv").rows.size(), 500u);
}

TEST_F(ReproduceDoorCli, BadArgumentsAreOneLineErrorsWithoutOutput) {
  for (const std::string args : {"--episodes 0", "--force-magnitude -3", "--force-magnitude nan", "--margin -1",
                                 "--policy nonsense", "--policy constant:2", "--force-body elbow",
                                 "--env nonsense", "--env pendulum --policy zero"}) {
    const auto result = run_etank("reproduce door " + args + " --out " + out("bad"));
    EXPECT_EQ(result.exit_code, 2) << args << ": " << result.output;
    EXPECT_EQ(line_count(result.output), 1u) << args << ": " << result.output;
    EXPECT_NE(result.output.find("error"), std::string::npos) << args;
    EXPECT_FALSE(fs::exists(root_ / "bad")) << args;
  }
}

TEST_F(ReproduceDoorCli, RefusesAnExistingResultsDirectory) {
  fs::create_directories(root_ / "used");
  std::ofstream(root_ / "used" / "keep.txt") << "precious";
  const auto result = run_etank("reproduce door --episodes 1 --out " + out("used"));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_TRUE(fs::exists(root_ / "used" / "keep.txt"));
}

// `--tank-ports` on the Door: one energy_spent_<port> column per port in both CSVs, the ports' totals in
// summary.json and the flag among its arguments; without the flag none of them appears.
TEST_F(ReproduceDoorCli, EvaluateWithTankPortsLogsEachPortsEnergy) {
  const std::string base = "evaluate --env door --policy scripted:door --episodes 1 --tank inference --log-steps ";
  const auto result = run_etank(base + "--tank-ports arm:7@40,gripper:2 --out " + out("ports"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const io::CsvTable episodes = io::read_csv((root_ / "ports" / "episodes.csv").string());
  const io::CsvTable steps = io::read_csv((root_ / "ports" / "steps.csv").string());
  ASSERT_EQ(episodes.rows.size(), 1u);
  ASSERT_EQ(steps.rows.size(), 500u);
  const std::pair<const char*, std::size_t> columns[] = {{"energy_spent_arm", 1}, {"energy_spent_gripper", 2}};
  for (const auto& [port, after_total] : columns) {
    EXPECT_EQ(episodes.column(port), episodes.column("energy_spent") + after_total) << port;
    EXPECT_EQ(steps.column(port), steps.column("energy_spent") + after_total) << port;
    // The episode's ê_N of the port is its value after the last step.
    EXPECT_EQ(episodes.rows[0][episodes.column(port)], steps.rows.back()[steps.column(port)]) << port;
  }
  const double arm_j = std::stod(episodes.rows[0][episodes.column("energy_spent_arm")]);
  EXPECT_GT(arm_j, 1.0);
  std::ifstream json_file(root_ / "ports" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  EXPECT_EQ(summary.at("arguments").at("tank_ports"), "arm:7@40,gripper:2");
  EXPECT_DOUBLE_EQ(double(summary.at("tank_ports").at("arm").at("mean_energy_spent_j")), arm_j);
  EXPECT_DOUBLE_EQ(double(summary.at("tank_ports").at("arm").at("max_energy_spent_j")), arm_j);
  EXPECT_TRUE(summary.at("tank_ports").contains("gripper"));

  const auto plain = run_etank("evaluate --env door --policy scripted:door --episodes 1 --out " + out("plain"));
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const io::CsvTable plain_episodes = io::read_csv((root_ / "plain" / "episodes.csv").string());
  EXPECT_THROW(plain_episodes.column("energy_spent_arm"), UserError);
  std::ifstream plain_json(root_ / "plain" / "summary.json");
  EXPECT_FALSE(nlohmann::json::parse(plain_json).contains("tank_ports"));
}

}  // namespace
}  // namespace etank
