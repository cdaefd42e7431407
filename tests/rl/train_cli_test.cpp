// `etank train` end to end on the Pendulum (tiny budget), its outputs, and every bad input as one line.
#include <gtest/gtest.h>
#include <torch/script.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../cli/cli_runner.hpp"
#include "io/csv.hpp"

namespace etank {
namespace {
namespace fs = std::filesystem;
using testing_support::run_etank;

const std::string kConfig = std::string(ETANK_SOURCE_DIR) + "/configs/pendulum.yaml";
const std::string kTiny =
    " --set schedule.epochs=2 --set schedule.steps_per_epoch=500 --set schedule.steps_before_training=250"
    " --set schedule.gradient_steps=50 --set sac.batch_size=32 --set sac.buffer_capacity=5000"
    " --set sac.hidden_layers=[16,16] --threads 1";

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
  const auto result = run_etank("train --resume " + copy.string() + " --set schedule.epochs=3 --threads 1");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const io::CsvTable progress = io::read_csv((copy / "progress.csv").string());
  ASSERT_EQ(progress.rows.size(), 3u);
  EXPECT_EQ(progress.rows[2][progress.column("epoch")], "3");
  EXPECT_EQ(progress.rows[2][progress.column("env_steps")], "1500");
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
                .find("sac.hidden_layers"),
            std::string::npos);
  const fs::path broken = root_ / "broken";
  fs::copy(run_dir(), broken, fs::copy_options::recursive);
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
