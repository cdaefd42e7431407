// `etank train --config configs/cheetah.yaml` at a tiny budget: the preset names keys that exist and values in
// range, and SAC runs two epochs on the Cheetah, warm-up with random actions and updates after it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "../cli/cli_runner.hpp"
#include "io/csv.hpp"
#include "support/test_paths.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::run_etank;

const std::string kConfig = std::string(etank::test::source_dir()) + "/configs/cheetah.yaml";
// Two 200-step episodes, updates from step 100 on (one per step), one evaluation episode after each epoch.
const std::string kTiny =
    " --set schedule.training_episodes=2 --set schedule.training_episode_steps=200"
    " --set schedule.learning_starts=100 --set evaluation.every_episodes=1 --set evaluation.episodes=1"
    " --set evaluation.episode_steps=200 --set sac.batch_size=32 --set sac.buffer_capacity=5000"
    " --set sac.hidden_layers=[16,16] --threads 1";

TEST(CheetahTrainCli, TheCheetahPresetTrainsTwoEpochs) {
  const fs::path root = fs::temp_directory_path() / ("etank_cheetah_train_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const auto result = run_etank("train --config " + kConfig + " --out " + (root / "run").string() + kTiny);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const io::CsvTable progress = io::read_csv((root / "run" / "progress.csv").string());
  ASSERT_EQ(progress.rows.size(), 2u);
  EXPECT_EQ(progress.rows[1][progress.column("env_steps")], "400");
  EXPECT_EQ(progress.rows[1][progress.column("grad_steps")], "300");  // SB3: one update per step after 100
  EXPECT_NE(progress.rows[1][progress.column("eval_return")], "nan");
  EXPECT_TRUE(fs::exists(root / "run" / "policy.pt"));
  fs::remove_all(root);
}

TEST(CheetahTrainCli, ExtendedTerminationIsRefusedBeforeTraining) {
  const fs::path root = fs::temp_directory_path() / ("etank_cheetah_et_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const auto result = run_etank("train --config " + kConfig + " --out " + (root / "run").string() + kTiny +
                                " --tank extended_termination --tank-init 1000");
  EXPECT_NE(result.exit_code, 0) << result.output;
  EXPECT_EQ(testing_support::line_count(result.output), 1u) << result.output;
  EXPECT_NE(result.output.find("extended_state"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(root / "run"));
}

}  // namespace
}  // namespace etank
