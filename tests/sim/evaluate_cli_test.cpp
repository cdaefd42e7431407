// `etank evaluate` end to end: the files it writes, determinism, and one-line errors without partial output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../cli/cli_runner.hpp"
#include "io/csv.hpp"
#include "support/test_paths.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::line_count;
using testing_support::run_command;
using testing_support::run_etank;

class EvaluateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ =
        fs::temp_directory_path() /
        ("etank_evaluate_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
         "_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  static std::string read(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::size_t entries_in_root() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(root_), fs::directory_iterator()));
  }

  fs::path root_;
};

TEST_F(EvaluateCli, WritesEpisodesStepsAndSummary) {
  const fs::path out = root_ / "run";
  const auto result = run_etank(
      "evaluate --env pendulum --policy random --episodes 2 --seed 3 --tank inference "
      "--tank-init 1.5 --force rod:0,1,0@20 --log-steps --out " +
      out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("episode 2/2"), std::string::npos) << result.output;  // plain lines: no TTY

  const io::CsvTable episodes = io::read_csv((out / "episodes.csv").string());
  ASSERT_EQ(episodes.rows.size(), 2u);
  for (const char* column :
       {"episode", "seed", "steps", "return", "energy_spent", "tank_final", "depleted", "depletion_step",
        "terminated", "truncated", "max_passivity_residual", "mean_position_error"}) {
    EXPECT_NO_THROW(episodes.column(column)) << column;
  }
  EXPECT_EQ(episodes.rows[0][episodes.column("steps")], "500");
  EXPECT_LE(std::stod(episodes.rows[0][episodes.column("max_passivity_residual")]), 1e-6);

  const io::CsvTable steps = io::read_csv((out / "steps.csv").string());
  EXPECT_EQ(steps.rows.size(), 1000u);
  for (const char* column : {"episode", "step", "t", "reward", "delta_e", "tank", "energy_spent",
                             "mech_energy", "port_work", "passivity_residual", "q_0", "qdot_0", "tau_0"}) {
    EXPECT_NO_THROW(steps.column(column)) << column;
  }
  EXPECT_EQ(steps.rows[19][steps.column("port_work")], "0");  // force field off before step 20
  EXPECT_NE(steps.rows[20][steps.column("port_work")], "0");

  const std::string summary = read(out / "summary.json");
  for (const char* key :
       {"\"arguments\"", "\"episodes\": 2", "\"mean_return\"", "\"max_return\"", "\"task_energy_estimate_j\"",
        "\"depletions\"", "\"max_passivity_residual_j\"", "\"policy\": \"random\""}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key << " in " << summary;
  }
  EXPECT_EQ(entries_in_root(), 1u) << "no staging directory left behind";
}

TEST_F(EvaluateCli, SameSeedGivesIdenticalFiles) {
  const std::string args =
      "evaluate --policy random --episodes 2 --seed 11 --tank extended_termination "
      "--tank-init 0.8 --log-steps --out ";
  ASSERT_EQ(run_etank(args + (root_ / "a").string()).exit_code, 0);
  ASSERT_EQ(run_etank(args + (root_ / "b").string()).exit_code, 0);
  EXPECT_EQ(read(root_ / "a" / "episodes.csv"), read(root_ / "b" / "episodes.csv"));
  EXPECT_EQ(read(root_ / "a" / "steps.csv"), read(root_ / "b" / "steps.csv"));
  EXPECT_FALSE(read(root_ / "a" / "steps.csv").empty());
}

TEST_F(EvaluateCli, ExistingResultsAreNotSilentlyOverwritten) {
  const fs::path out = root_ / "run";
  ASSERT_EQ(run_etank("evaluate --episodes 1 --out " + out.string()).exit_code, 0);
  const std::string before = read(out / "episodes.csv");
  const auto refused = run_etank("evaluate --episodes 1 --policy constant:1 --out " + out.string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_EQ(line_count(refused.output), 1u) << refused.output;
  EXPECT_NE(refused.output.find("--overwrite"), std::string::npos) << refused.output;
  EXPECT_EQ(read(out / "episodes.csv"), before);
  const auto replaced =
      run_etank("evaluate --episodes 1 --policy constant:1 --overwrite --out " + out.string());
  ASSERT_EQ(replaced.exit_code, 0) << replaced.output;
  EXPECT_NE(read(out / "episodes.csv"), before);
}

// A policy trained with Extended State needs the tank level in its observation: --env-from-run rebuilds the
// run's own environment (its tank included), where the environment flags' default (tank off) cannot run it.
TEST_F(EvaluateCli, EnvFromRunEvaluatesInTheEnvironmentTheRunTrainedIn) {
  const fs::path run = root_ / "run";
  const std::string config = std::string(etank::test::source_dir()) + "/configs/pendulum.yaml";
  const auto trained = run_etank("train --config " + config + " --out " + run.string() +
                                 " --tank extended_state --tank-init 0.5 --set schedule.training_episodes=1"
                                 " --set schedule.training_episode_steps=200 --set schedule.learning_starts=100"
                                 " --set schedule.train_freq=100 --set evaluation.every_episodes=0 --set evaluation.policy=last");
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  const auto plain = run_etank("evaluate --env pendulum --policy " + run.string() + " --episodes 1 --out " +
                               (root_ / "plain").string());
  EXPECT_NE(plain.exit_code, 0) << "a 4-D observation for a policy trained on 5: " << plain.output;
  const fs::path out = root_ / "from_run";
  const auto from_run =
      run_etank("evaluate --env-from-run --policy " + run.string() + " --episodes 2 --out " + out.string());
  ASSERT_EQ(from_run.exit_code, 0) << from_run.output;
  EXPECT_NE(from_run.output.find("(tank extended_state)"), std::string::npos) << from_run.output;
  const auto episodes = io::read_csv((out / "episodes.csv").string());
  for (const auto& row : episodes.rows) {
    // The run's 0.5 J tank, gating: at most e0 plus one interval's energy leaves it.
    EXPECT_LE(std::stod(row[episodes.column("energy_spent")]), 0.5 + 0.2) << read(out / "episodes.csv");
  }
  EXPECT_NE(read(out / "summary.json").find("\"env_from_run\": true"), std::string::npos);

  for (const std::string& bad : {"--env-from-run --policy " + run.string() + " --tank off",
                                 "--env-from-run --policy " + run.string() + " --env cheetah",
                                 std::string("--env-from-run --policy zero")}) {
    const fs::path refused = root_ / "refused";
    const auto result = run_etank("evaluate " + bad + " --out " + refused.string());
    EXPECT_EQ(result.exit_code, 2) << bad << ": " << result.output;
    EXPECT_EQ(line_count(result.output), 1u) << bad << ": " << result.output;
    EXPECT_NE(result.output.find("--env-from-run"), std::string::npos) << result.output;
    EXPECT_FALSE(fs::exists(refused)) << bad;
  }
}

TEST_F(EvaluateCli, BadInputIsOneLineNonZeroExitAndNoOutput) {
  const fs::path empty_assets = root_ / "empty_assets";
  const fs::path broken_assets = root_ / "broken_assets";
  fs::create_directories(empty_assets);
  fs::create_directories(broken_assets);
  std::ofstream(broken_assets / "pendulum.xml") << "<mujoco><worldbody><body></worldbody>";
  const fs::path not_a_dir = root_ / "file";
  std::ofstream(not_a_dir) << "x";

  struct Case {
    std::string environment;  // prefix, e.g. ETANK_ASSETS=...
    std::string arguments;
    std::string expected;  // a word the message must contain
  };
  const std::vector<Case> cases = {
      {"", "--env cartpole", "pendulum"},
      {"", "--policy greedy", "greedy"},
      {"", "--tank sometimes", "sometimes"},
      {"", "--policy constant:0.1,0.2", "2 values"},
      {"", "--policy constant:3", "[-1, 1]"},
      {"", "--tank inference --tank-init -1", "initial_energy_j"},
      {"", "--tank-rule refill", "refill"},
      {"", "--force rod:1,2", "BODY:FX,FY,FZ"},
      {"", "--force handle:0,0,1", "handle"},
      {"", "--episodes 0", "--episodes"},
      {"ETANK_ASSETS=" + empty_assets.string() + " ", "", "pendulum.xml"},
      {"ETANK_ASSETS=" + broken_assets.string() + " ", "", "pendulum.xml"},
  };
  const fs::path out = root_ / "out";
  for (const Case& c : cases) {
    const auto result =
        run_command(c.environment + etank::test::etank_binary() + " evaluate " + c.arguments + " --out " + out.string());
    EXPECT_EQ(result.exit_code, 2) << c.arguments << ": " << result.output;
    EXPECT_EQ(line_count(result.output), 1u) << c.arguments << ": " << result.output;
    EXPECT_EQ(result.output.rfind("etank: error: ", 0), 0u) << result.output;
    EXPECT_NE(result.output.find(c.expected), std::string::npos) << c.arguments << ": " << result.output;
    EXPECT_FALSE(fs::exists(out)) << c.arguments;
  }
  EXPECT_EQ(entries_in_root(), 3u) << "only the fixtures: no staging directory left behind";

  for (const fs::path& unwritable : {fs::path("/proc/etank_no_such_dir/out"), not_a_dir / "out"}) {
    const auto result = run_etank("evaluate --episodes 1 --out " + unwritable.string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_EQ(line_count(result.output), 1u) << result.output;
  }
}

}  // namespace
}  // namespace etank
