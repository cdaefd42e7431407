// `etank train` on a plugin's task at a tiny budget: the example's reacher (its own config) trains two epochs, and its
// run resumes with the plugin given again (the run's config.yaml names the task, the plugin provides it).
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

const std::string kTiny =
    " --set schedule.training_episode_steps=100 --set schedule.learning_starts=50 --set evaluation.every_episodes=1"
    " --set evaluation.episodes=1 --set evaluation.episode_steps=100 --set sac.batch_size=32"
    " --set sac.buffer_capacity=2000 --set sac.hidden_layers=[16,16] --threads 1";

TEST(PluginTrainCli, TheReacherTrainsAndResumes) {
  const fs::path root = fs::temp_directory_path() / ("etank_plugin_train_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const std::string plugin = std::string("--plugin ") + ETANK_TEST_REACHER_PLUGIN;
  const std::string run = (root / "run").string();
  const std::string config = std::string(etank::test::source_dir()) + "/examples/custom_task/reacher.yaml";
  auto result =
      run_etank(plugin + " train --config " + config + " --out " + run + " --set schedule.training_episodes=2" + kTiny);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(io::read_csv((root / "run" / "progress.csv").string()).rows.size(), 2u);
  result = run_etank(plugin + " train --resume " + run + " --set schedule.training_episodes=3 --threads 1");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(io::read_csv((root / "run" / "progress.csv").string()).rows.size(), 3u);
  // Without the plugin the run's task is unknown: one line saying so.
  result = run_etank("train --resume " + run + " --set schedule.training_episodes=4 --threads 1");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("unknown environment 'reacher'"), std::string::npos) << result.output;
  fs::remove_all(root);
}

}  // namespace
}  // namespace etank
