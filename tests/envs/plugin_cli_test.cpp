// The stock etank CLI with a task it was not built with: the example plugin (examples/custom_task) loaded by
// --plugin (before or after the subcommand) or ETANK_PLUGINS runs evaluate and task-energy; a plugin that is
// missing, not a plugin, or registers a name twice is one line naming the cause, exit 2, nothing written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../cli/cli_runner.hpp"
#include "io/csv.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::line_count;
using testing_support::run_command;
using testing_support::run_etank;

const std::string kPlugin = ETANK_TEST_REACHER_PLUGIN;

class PluginCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("etank_plugin_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string out(const char* name) const { return (root_ / name).string(); }

  fs::path root_;
};

TEST_F(PluginCli, EvaluateRunsThePluginsTask) {
  const auto result =
      run_etank("--plugin " + kPlugin + " evaluate --env reacher --policy random --episodes 2 --out " + out("eval"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const io::CsvTable episodes = io::read_csv((root_ / "eval" / "episodes.csv").string());
  EXPECT_EQ(episodes.rows.size(), 2u);
  EXPECT_NO_THROW(episodes.column("mean_distance_m"));
  // The result says where its task came from.
  std::ifstream summary(root_ / "eval" / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"ETANK_PLUGINS\": \"" + kPlugin + "\""), std::string::npos) << text;
}

TEST_F(PluginCli, ThePluginFlagIsAcceptedAfterTheSubcommandAndTaskEnergyRuns) {
  const auto result = run_etank("task-energy --plugin=" + kPlugin + " --env reacher --policy random --episodes 2 --out " +
                                out("energy"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(root_ / "energy" / "task_energy.json"));
}

TEST_F(PluginCli, EtankPluginsInTheEnvironmentLoadsItToo) {
  const auto result = run_command("ETANK_PLUGINS=" + kPlugin + " " + etank::test::etank_binary() +
                                  " evaluate --env reacher --policy zero --episodes 1 --out " + out("eval"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
}

TEST_F(PluginCli, TheHelpListsThePluginsTask) {
  const auto result = run_etank("--plugin " + kPlugin + " evaluate --help");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("door_robosuite, reacher"), std::string::npos) << result.output;
}

// One line on stderr, exit status 2, and no output directory.
void expect_refused(const testing_support::CommandResult& result, const std::string& line, const fs::path& out) {
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_EQ(line_count(result.output), 1u) << result.output;
  EXPECT_NE(result.output.find(line), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(PluginCli, AMissingPluginIsOneLine) {
  expect_refused(run_etank("--plugin " + out("libmissing.so") + " evaluate --env reacher --out " + out("eval")),
                 "etank: error: plugin '" + out("libmissing.so") + "': no such file", root_ / "eval");
}

TEST_F(PluginCli, ALibraryThatIsNotAPluginIsOneLine) {
  expect_refused(run_etank("--plugin " + std::string(ETANK_TEST_NOT_A_PLUGIN) + " evaluate --env pendulum --out " +
                           out("eval")),
                 "': not an etank task plugin (", root_ / "eval");
  std::ofstream(root_ / "text.so") << "plain text\n";
  expect_refused(run_etank("--plugin " + out("text.so") + " evaluate --env pendulum --out " + out("eval")),
                 "': not a loadable shared library (", root_ / "eval");
}

TEST_F(PluginCli, ATaskNameRegisteredTwiceIsOneLineNamingBothPlugins) {
  const fs::path copy = root_ / "libreacher_copy.so";
  fs::copy_file(kPlugin, copy);
  expect_refused(run_etank("--plugin " + kPlugin + " --plugin " + copy.string() + " evaluate --env reacher --out " +
                           out("eval")),
                 "etank: error: task 'reacher' from plugin '" + copy.string() +
                     "' is already registered (by plugin '" + kPlugin + "')",
                 root_ / "eval");
}

}  // namespace
}  // namespace etank
