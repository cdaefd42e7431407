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

TEST(TaskEnergyCli, RefusesTheTankGateAndBadArgumentsWithoutWritingOutput) {
  const fs::path out = scratch("etank_task_energy_bad");
  fs::remove_all(out);
  for (const std::string args : {"--policy zero --tank inference", "--policy zero --episodes 0",
                                 "--policy zero --margin -1", "--policy nosuch", "--policy zero --env cartpole"}) {
    const auto r = run_etank("task-energy " + args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_EQ(testing_support::line_count(r.output), 1u) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace
}  // namespace etank
