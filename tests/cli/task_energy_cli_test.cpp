// `etank task-energy` end to end: e* is the largest ê_N of the episodes it wrote, and e0 sits above it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "io/csv.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::run_etank;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
}

TEST(TaskEnergyCli, TaskEnergyIsTheLargestEpisodeEnergyAndE0IsAboveIt) {
  const fs::path out = scratch("etank_task_energy");
  fs::remove_all(out);
  const auto r = run_etank("task-energy --env pendulum --policy random --episodes 6 --seed 3 --margin 0.1 --out " +
                           out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(std::ifstream(out / "task_energy.json"));
  const auto table = io::read_csv((out / "episodes.csv").string());
  ASSERT_EQ(table.rows.size(), 6u);
  std::vector<double> spent;
  for (const auto& row : table.rows) spent.push_back(std::stod(row[table.column("energy_spent")]));
  const double e_star = *std::max_element(spent.begin(), spent.end());
  EXPECT_GT(e_star, 0.0);
  EXPECT_DOUBLE_EQ(report["task_energy_j"].get<double>(), e_star);
  EXPECT_NEAR(report["recommended_initial_energy_j"].get<double>(), 1.1 * e_star, 1e-12 * e_star);
  EXPECT_LE(report["mean_j"].get<double>(), e_star);
  EXPECT_LE(report["p95_j"].get<double>(), e_star);
  for (const auto& row : table.rows) EXPECT_EQ(row[table.column("depleted")], "0") << "no gate, no depletion";
  fs::remove_all(out);
}

TEST(TaskEnergyCli, WithPortsEachPortHasItsOwnTaskEnergy) {
  const fs::path out = scratch("etank_task_energy_ports");
  fs::remove_all(out);
  const auto r = run_etank("task-energy --env door --policy random --episodes 3 --seed 5 --tank-ports arm:7,gripper:2 "
                           "--out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(std::ifstream(out / "task_energy.json"));
  const auto table = io::read_csv((out / "episodes.csv").string());
  ASSERT_EQ(table.rows.size(), 3u);
  double most_arm = 0.0, most_gripper = 0.0;
  for (const auto& row : table.rows) {
    const double arm = std::stod(row[table.column("energy_spent_arm")]);
    const double gripper = std::stod(row[table.column("energy_spent_gripper")]);
    EXPECT_NEAR(arm + gripper, std::stod(row[table.column("energy_spent")]), 1e-9) << "the ports' books add up";
    most_arm = std::max(most_arm, arm);
    most_gripper = std::max(most_gripper, gripper);
  }
  const auto& ports = report["port_task_energy_j"];
  ASSERT_EQ(ports.size(), 2u);
  EXPECT_DOUBLE_EQ(ports["arm"].get<double>(), most_arm);
  EXPECT_DOUBLE_EQ(ports["gripper"].get<double>(), most_gripper);
  EXPECT_GT(most_arm, 0.0);
  EXPECT_GE(most_arm + most_gripper, report["task_energy_j"].get<double>() * (1.0 - 1e-12));
  fs::remove_all(out);
}

TEST(TaskEnergyCli, RefusesTheTankGateAndBadArgumentsWithoutWritingOutput) {
  const fs::path out = scratch("etank_task_energy_bad");
  fs::remove_all(out);
  for (const std::string args : {"--policy zero --tank inference", "--policy zero --episodes 0",
                                 "--policy zero --margin -1", "--policy nosuch", "--policy zero --env cartpole",
                                 "--policy zero --env door --tank-ports arm:3", "--policy zero --tank-ports hinge:"}) {
    const auto r = run_etank("task-energy " + args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_EQ(testing_support::line_count(r.output), 1u) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace
}  // namespace etank
