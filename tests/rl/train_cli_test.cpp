// `etank train` end to end on the Pendulum (tiny budget), its outputs, and every bad input as one line.
#include <gtest/gtest.h>
#include <torch/script.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../cli/cli_runner.hpp"
#include "io/csv.hpp"
#include "support/test_paths.hpp"

namespace etank {
namespace {
namespace fs = std::filesystem;
using testing_support::run_etank;

const std::string kConfig = std::string(etank::test::source_dir()) + "/configs/pendulum.yaml";
const std::string kSchedule =
    " --set schedule.training_episode_steps=500 --set schedule.learning_starts=250 --set schedule.train_freq=100"
    " --set schedule.gradient_steps=10 --set evaluation.every_episodes=1 --set sac.batch_size=32"
    " --set sac.buffer_capacity=5000 --set sac.hidden_layers=[16,16] --threads 1";
const std::string kTiny = " --set schedule.training_episodes=2" + kSchedule;

class TrainCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("etank_train_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    const auto result = run_etank("train --config " + kConfig + " --out " + run_dir().string() + kTiny);
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path run_dir() { return root_ / "run"; }

  // Exit non-zero with exactly one line, the CLI's error line.
  static std::string expect_one_line_error(const std::string& arguments) {
    const auto result = run_etank(arguments);
    EXPECT_NE(result.exit_code, 0) << arguments;
    EXPECT_EQ(testing_support::line_count(result.output), 1u) << result.output;
    EXPECT_EQ(result.output.rfind("etank: error:", 0), 0u) << result.output;
    return result.output;
  }

  static fs::path root_;
};
fs::path TrainCliTest::root_;

TEST_F(TrainCliTest, RunDirectoryHoldsEverything) {
  for (const char* file : {"config.yaml", "progress.csv", "policy.pt", "checkpoints/latest/manifest.json",
                           "checkpoints/latest/buffer.bin", "checkpoints/best/manifest.json"})
    EXPECT_TRUE(fs::exists(run_dir() / file)) << file;
  const io::CsvTable progress = io::read_csv((run_dir() / "progress.csv").string());
  EXPECT_EQ(progress.rows.size(), 2u);
  EXPECT_EQ(progress.rows[1][progress.column("env_steps")], "1000");
}

TEST_F(TrainCliTest, TrainedRunAndItsTorchScriptExportBothEvaluate) {
  for (const std::string& policy : {run_dir().string(), "torchscript:" + (run_dir() / "policy.pt").string()}) {
    const fs::path out = root_ / ("eval_" + std::to_string(std::hash<std::string>{}(policy)));
    const auto result = run_etank("evaluate --env pendulum --episodes 1 --policy " + policy + " --out " + out.string());
    EXPECT_EQ(result.exit_code, 0) << result.output;
    EXPECT_TRUE(fs::exists(out / "episodes.csv")) << policy;
  }
}

TEST_F(TrainCliTest, ResumeContinuesFromTheLatestCheckpoint) {
  const fs::path copy = root_ / "resumed";
  fs::copy(run_dir(), copy, fs::copy_options::recursive);
  const auto result = run_etank("train --resume " + copy.string() + " --set schedule.training_episodes=3 --threads 1");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const io::CsvTable progress = io::read_csv((copy / "progress.csv").string());
  ASSERT_EQ(progress.rows.size(), 3u);
  EXPECT_EQ(progress.rows[2][progress.column("epoch")], "3");
  EXPECT_EQ(progress.rows[2][progress.column("env_steps")], "1500");
}

// A run trained by the autograd learner continues with the fused one: its checkpoint holds the same entries.
TEST_F(TrainCliTest, ARunResumesWithTheOtherLearner) {
  const fs::path copy = root_ / "resumed_fused";
  fs::copy(run_dir(), copy, fs::copy_options::recursive);
  const auto result = run_etank("train --resume " + copy.string() +
                                " --set schedule.training_episodes=3 --set sac.learner=fused --threads 1");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const io::CsvTable progress = io::read_csv((copy / "progress.csv").string());
  ASSERT_EQ(progress.rows.size(), 3u);
  EXPECT_EQ(progress.rows[2][progress.column("env_steps")], "1500");
  const auto evaluated = run_etank("evaluate --env pendulum --episodes 1 --policy " + copy.string() + " --out " +
                                   (root_ / "eval_resumed_fused").string());
  EXPECT_EQ(evaluated.exit_code, 0) << evaluated.output;
}

// The saved config is the whole run: a resumed run trains in the same force field, so stopping and resuming
// gives the same epochs as training straight through (episodes align with epochs here: the tank is off).
TEST_F(TrainCliTest, AResumedRunKeepsItsForceFieldAndMatchesAnUninterruptedOne) {
  // A constant learning rate: the linear schedule decays over the run's total, which extending a run changes.
  const std::string force = " --force rod:0,3,0@50 --seed 5 --set sac.lr_schedule=constant";
  const fs::path straight = root_ / "force_straight", resumed = root_ / "force_resumed";
  ASSERT_EQ(run_etank("train --config " + kConfig + " --out " + straight.string() +
                      " --set schedule.training_episodes=3" + kSchedule + force).exit_code, 0);
  ASSERT_EQ(run_etank("train --config " + kConfig + " --out " + resumed.string() +
                      " --set schedule.training_episodes=2" + kSchedule + force).exit_code, 0);
  const auto result = run_etank("train --resume " + resumed.string() + " --set schedule.training_episodes=3");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::ifstream config(resumed / "config.yaml");
  const std::string config_text((std::istreambuf_iterator<char>(config)), std::istreambuf_iterator<char>());
  EXPECT_NE(config_text.find("rod:0,3,0@50"), std::string::npos) << config_text;
  const io::CsvTable a = io::read_csv((straight / "progress.csv").string());
  const io::CsvTable b = io::read_csv((resumed / "progress.csv").string());
  ASSERT_EQ(a.rows.size(), 3u);
  ASSERT_EQ(b.rows.size(), 3u);
  for (const char* column : {"epoch_return", "epoch_energy_spent", "critic_loss", "eval_return"})
    EXPECT_EQ(a.rows[2][a.column(column)], b.rows[2][b.column(column)]) << column;
}

TEST_F(TrainCliTest, AResumeThatWouldChangeTheRunIsRefused) {
  for (const std::string& change : std::vector<std::string>{" --tank inference", " --force rod:0,1,0", " --seed 3",
                                    " --config " + kConfig, " --set sac.tau=0.1"}) {
    EXPECT_NE(expect_one_line_error("train --resume " + run_dir().string() + change).find("would change"),
              std::string::npos) << change;
  }
}

TEST_F(TrainCliTest, ResumingACompleteRunSaysSoAndChangesNothing) {
  const auto before = fs::last_write_time(run_dir() / "progress.csv");
  const auto result = run_etank("train --resume " + run_dir().string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("already complete (2 of 2 training episodes)"), std::string::npos) << result.output;
  EXPECT_EQ(fs::last_write_time(run_dir() / "progress.csv"), before);
}

// Tank flags on train are checked with the config they are merged into: a refill stop needs the exact rule,
// which the config file may give.
TEST_F(TrainCliTest, TankFlagsAreCheckedWithTheConfigTheyJoin) {
  const std::string base = "train --config " + kConfig + " --set schedule.training_episodes=1" + kSchedule +
                           " --tank-refill-stop 4 --out ";
  const fs::path exact = root_ / "refill_stop_exact";
  const auto result = run_etank(base + exact.string() + " --set tank.rule=exact");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::ifstream config(exact / "config.yaml");
  const std::string text((std::istreambuf_iterator<char>(config)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("refill_stop_j: 4"), std::string::npos) << text;
  const fs::path no_refill = root_ / "refill_stop_no_refill";
  EXPECT_NE(expect_one_line_error(base + no_refill.string()).find("tank.refill_stop_j"), std::string::npos);
  EXPECT_FALSE(fs::exists(no_refill));
}

TEST_F(TrainCliTest, OverwriteReplacesATrainingRunAndNothingElse) {
  const fs::path copy = root_ / "overwritten";
  fs::copy(run_dir(), copy, fs::copy_options::recursive);
  std::ofstream(copy / "stale_marker.txt") << "from the old run";
  const std::string retrain = "train --config " + kConfig + " --out " + copy.string() +
                              " --set schedule.training_episodes=1" + kSchedule;
  EXPECT_NE(expect_one_line_error(retrain).find("--overwrite"), std::string::npos) << "refused without --overwrite";
  EXPECT_TRUE(fs::exists(copy / "stale_marker.txt"));
  const auto result = run_etank(retrain + " --overwrite");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_FALSE(fs::exists(copy / "stale_marker.txt")) << "the old run is gone";
  const io::CsvTable progress = io::read_csv((copy / "progress.csv").string());
  EXPECT_EQ(progress.rows.size(), 1u) << "the new run's one episode, not the old run's two";
}

TEST_F(TrainCliTest, ConfigMistakesAreOneLineAndWriteNothing) {
  const fs::path out = root_ / "never";
  EXPECT_NE(expect_one_line_error("train --config " + kConfig + " --out " + out.string() + " --set sac.momentum=0.9")
                .find("valid keys of section sac"),
            std::string::npos);
  EXPECT_NE(expect_one_line_error("train --config " + kConfig + " --out " + out.string() + " --set sac.batch_size=lots")
                .find("sac.batch_size"),
            std::string::npos);
  EXPECT_NE(expect_one_line_error("train --config " + kConfig + " --out " + out.string() + " --set sac.actor_lr=0")
                .find("sac.actor_lr"),
            std::string::npos);
  EXPECT_NE(expect_one_line_error("train --config " + kConfig + " --out " + out.string() +
                                  " --set sac.batch_size=300 --set sac.buffer_capacity=200")
                .find("sac.buffer_capacity"),
            std::string::npos);
  EXPECT_NE(expect_one_line_error("train --config " + kConfig + " --out " + out.string() + " --tank-init -1 --tank inference")
                .find("tank"),
            std::string::npos);
  EXPECT_NE(expect_one_line_error("train --config /nonexistent.yaml --out " + out.string()).find("cannot open"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(expect_one_line_error("train --config " + kConfig + " --out " + run_dir().string()).find("already holds"),
            std::string::npos);
}

TEST_F(TrainCliTest, BadResumesAreOneLine) {
  EXPECT_NE(expect_one_line_error("train --resume " + run_dir().string() + " --set sac.hidden_layers=[8]")
                .find("sac.hidden_layers=[8] would change the recorded run"),
            std::string::npos);
  const fs::path broken = root_ / "broken";
  fs::copy(run_dir(), broken, fs::copy_options::recursive);
  // Without an earlier generation to fall back on (reliability's DamagedCheckpoint tests cover the fallback),
  // a damaged newest checkpoint is refused with its cause.
  fs::remove_all(broken / "checkpoints/previous");
  {
    std::fstream file(broken / "checkpoints/latest/learner.pt", std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(1000);
    file.put('\x42');
    file.put('\x42');
  }
  EXPECT_NE(expect_one_line_error("train --resume " + broken.string()).find("corrupt"), std::string::npos);
  fs::resize_file(broken / "checkpoints/latest/learner.pt", 10);
  EXPECT_NE(expect_one_line_error("train --resume " + broken.string()).find("truncated"), std::string::npos);
  EXPECT_NE(expect_one_line_error("train --resume " + (root_ / "nothing").string()).find("not a training run"),
            std::string::npos);
}

TEST_F(TrainCliTest, TorchScriptWithTheWrongOutputSizeIsRefused) {
  torch::jit::Module module("TwoOutputs");
  module.define("def forward(self, x: Tensor) -> Tensor:\n    return torch.zeros([x.size(0), 2])\n");
  const fs::path file = root_ / "two_outputs.pt";
  module.save(file.string());
  const std::string message = expect_one_line_error("evaluate --env pendulum --episodes 1 --policy torchscript:" +
                                                    file.string() + " --out " + (root_ / "ts").string());
  EXPECT_NE(message.find("outputs 2 values per observation"), std::string::npos) << message;
  std::ofstream(root_ / "garbage.pt") << "not a zip";
  expect_one_line_error("evaluate --env pendulum --episodes 1 --policy torchscript:" + (root_ / "garbage.pt").string() +
                        " --out " + (root_ / "ts2").string());
}

}  // namespace
}  // namespace etank
