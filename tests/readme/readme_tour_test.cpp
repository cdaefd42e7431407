// README's tour, run as written: every `$etank …` command of its "A tour" block succeeds, and every file a
// `# writes:` line after it names exists. Commands that train get a smoke budget (the only change), so the
// tour stays true without taking the hours the paper's budget takes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../cli/cli_runner.hpp"
#include "support/test_paths.hpp"

namespace etank {
namespace {
namespace fs = std::filesystem;

struct TourStep {
  std::string command;              // as README writes it, continuation lines joined
  std::vector<std::string> writes;  // paths (relative to the working directory) it must create
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The lines of the first ```sh block after the "## A tour" heading.
std::vector<std::string> tour_block(const std::string& readme) {
  const auto heading = readme.find("\n## A tour");
  EXPECT_NE(heading, std::string::npos) << "README has no '## A tour' section";
  const auto open = readme.find("```sh\n", heading);
  const auto close = readme.find("\n```", open + 6);
  EXPECT_TRUE(open != std::string::npos && close != std::string::npos) << "no ```sh block in the tour";
  std::vector<std::string> lines;
  std::istringstream block(readme.substr(open + 6, close - open - 6));
  for (std::string line; std::getline(block, line);) lines.push_back(line);
  return lines;
}

std::vector<TourStep> tour_steps(const std::vector<std::string>& lines) {
  std::vector<TourStep> steps;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string line = lines[i];
    if (line.starts_with("# writes:")) {
      EXPECT_FALSE(steps.empty()) << "a '# writes:' line before any command";
      std::istringstream paths(line.substr(9));
      for (std::string path; paths >> path;) steps.back().writes.push_back(path);
      continue;
    }
    if (!line.starts_with("$etank ")) continue;
    std::string command = line;
    while (!command.empty() && command.back() == '\\' && i + 1 < lines.size()) {
      command.pop_back();
      command += " " + std::regex_replace(lines[++i], std::regex("^\\s+"), "");
    }
    command = std::regex_replace(command, std::regex("\\s+#.*$"), "");  // a trailing comment
    steps.push_back({command, {}});
  }
  return steps;
}

// The smoke budget: what a training command gets instead of its hours, and nothing else changes.
std::string with_smoke_budget(std::string command) {
  const bool trains = command.find(" train --config ") != std::string::npos;
  if (trains)
    command += " --set schedule.training_episodes=2 --set schedule.training_episode_steps=500"
               " --set schedule.learning_starts=250 --set schedule.train_freq=100 --set schedule.gradient_steps=10"
               " --set evaluation.every_episodes=1 --set sac.batch_size=32 --set sac.buffer_capacity=5000"
               " --set sac.hidden_layers=[16,16] --threads 1";
  command = std::regex_replace(command, std::regex("--profile (quick|paper)"), "--profile smoke --seeds 0");
  if (command.find(" reproduce door ") != std::string::npos) command += " --episodes 3";
  return std::regex_replace(command, std::regex("^\\$etank "), std::string(etank::test::etank_binary()) + " ");
}

TEST(ReadmeTour, EveryCommandRunsAsWrittenAndWritesWhatItSays) {
  if (std::getenv("ETANK_SANITIZED")) GTEST_SKIP() << "the tour is the release suite's (each step is also tested "
                                                       "under the sanitizers by its own test)";
  const std::vector<std::string> lines = tour_block(read_text(fs::path(etank::test::source_dir()) / "README.md"));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "etank=build/release/src/cli/etank") << "the tour names the binary scripts/build makes";
  const std::vector<TourStep> steps = tour_steps(lines);
  ASSERT_GE(steps.size(), 8u) << "the tour's commands were not found";

  const fs::path work = fs::temp_directory_path() / ("etank_readme_tour_" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  fs::create_directory_symlink(fs::path(etank::test::source_dir()) / "configs", work / "configs");
  for (const TourStep& step : steps) {
    const std::string command = "cd " + work.string() + " && timeout -k 5 600 " + with_smoke_budget(step.command);
    const auto result = testing_support::run_command(command);
    ASSERT_EQ(result.exit_code, 0) << step.command << "\n" << result.output;
    for (const std::string& path : step.writes)
      EXPECT_TRUE(fs::exists(work / path)) << step.command << " did not write " << path;
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(work);
}

}  // namespace
}  // namespace etank
