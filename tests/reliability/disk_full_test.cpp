// A full disk while a command writes: on a small tmpfs (3 MB) filled up to a chosen margin, every writer stops
// with one line that names the file and the cause ("No space left on device"), leaves no half-written output
// and, for training, keeps its last complete checkpoint: `--resume` after space is freed continues and the run
// ends as an uninterrupted one does (progress.csv without its wall-clock columns). Needs root (mount); skipped
// with the reason otherwise.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>

#include "../cli/cli_runner.hpp"
#include "io/atomic_file.hpp"
#include "process_support.hpp"
#include "reliability_support.hpp"
#include "rl/run_files.hpp"

namespace etank::testing_support {
namespace {

using namespace std::chrono_literals;

constexpr const char* kNoSpace = "No space left on device";

std::string tiny_run_yaml() {
  return "env: {name: pendulum}\n"
         "sac: {hidden_layers: [16], batch_size: 16, buffer_capacity: 8000}\n"
         "schedule: {training_episodes: 8, training_episode_steps: 1000, train_freq: 250, learning_starts: 250, "
         "gradient_steps: 10}\n"
         "evaluation: {every_episodes: 2, episodes: 1, episode_steps: 100}\n"
         "run: {checkpoint_every_epochs: 1}\n";
}

// progress.csv without the columns that differ between any two runs (wall time, speed).
std::string without_times(const std::string& csv) {
  std::istringstream lines(csv);
  std::string line, header, kept;
  std::getline(lines, header);
  std::vector<bool> drop;
  std::istringstream names(header);
  for (std::string name; std::getline(names, name, ',');) drop.push_back(name == "wall_s" || name == "steps_per_s");
  kept = header + "\n";
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string field;
    for (std::size_t i = 0; std::getline(fields, field, ','); ++i) kept += (i < drop.size() && drop[i]) ? "," : field + ",";
    kept += "\n";
  }
  return kept;
}

std::vector<std::string> error_lines(const std::string& output) {
  std::vector<std::string> lines;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (line.starts_with("etank: error")) lines.push_back(line);
  return lines;
}

class DiskFull : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mount_point_ = fs::temp_directory_path() / ("etank-disk-full-" + std::to_string(::getpid()));
    if (::geteuid() != 0) {
      skip_reason_ = "needs root to mount a small tmpfs";
      return;
    }
    fs::create_directories(mount_point_);
    if (::mount("tmpfs", mount_point_.c_str(), "tmpfs", 0, "size=3m") != 0)
      skip_reason_ = std::string("mount -t tmpfs -o size=3m failed: ") + std::strerror(errno);
  }
  static void TearDownTestSuite() {
    if (skip_reason_.empty()) ::umount2(mount_point_.c_str(), MNT_DETACH);
    std::error_code ignored;
    fs::remove_all(mount_point_, ignored);
  }
  void SetUp() override {
    if (!skip_reason_.empty()) GTEST_SKIP() << skip_reason_;
    for (const auto& entry : fs::directory_iterator(mount_point_)) fs::remove_all(entry.path());
  }
  // Fills the file system up to `free_bytes` with one file, removed by free_space().
  void fill_leaving(std::uintmax_t free_bytes) {
    const fs::path filler = mount_point_ / "filler";
    {
      std::ofstream out(filler, std::ios::binary);
      const std::string chunk(64 * 1024, 'x');
      while (out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()))) {
      }
    }
    const std::uintmax_t size = fs::file_size(filler);
    fs::resize_file(filler, size > free_bytes ? size - free_bytes : 0);
  }
  void free_space() { fs::remove(mount_point_ / "filler"); }
  static fs::path mount_point_;
  static std::string skip_reason_;
};
fs::path DiskFull::mount_point_;
std::string DiskFull::skip_reason_;

TEST_F(DiskFull, TrainingStopsNamingTheFileKeepsItsLastCheckpointAndResumesToTheSameRun) {
  const fs::path ws = fresh_directory("disk_full_train");
  write_text(ws / "c.yaml", tiny_run_yaml());
  const fs::path reference = ws / "reference";
  const auto uninterrupted = run_etank("train --config " + (ws / "c.yaml").string() + " --out " + reference.string());
  ASSERT_EQ(uninterrupted.exit_code, 0) << uninterrupted.output;

  const fs::path run = mount_point_ / "run";
  fill_leaving(400 * 1024);  // the start and a few epochs' checkpoints fit, the run's end does not
  const auto full = run_etank("train --config " + (ws / "c.yaml").string() + " --out " + run.string());
  ASSERT_EQ(full.exit_code, 2) << full.output;
  const auto errors = error_lines(full.output);
  ASSERT_EQ(errors.size(), 1u) << full.output;
  EXPECT_NE(errors[0].find("cannot write"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find(kNoSpace), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("the last complete checkpoint (" + (run / "checkpoints" / "latest").string() + ", epoch "),
            std::string::npos)
      << errors[0];
  // Nothing half-written is left to fill the disk further or to be read on resume.
  for (const auto& entry : fs::recursive_directory_iterator(run)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(!name.starts_with(".") || name == ".etank.lock") << "leftover " << entry.path();
  }
  const auto env = stack::make_env(stack::EnvConfig{});
  const auto& spec = env->spec();
  const config::TrainConfig config = config::load_train_config((run / "config.yaml").string());
  rl::SacAgent agent(config, spec.observation_size, spec.action_size, 0);
  rl::ReplayBuffer buffer(8000, spec.observation_size, spec.action_size);
  const int kept_epoch = rl::load_checkpoint(run / "checkpoints" / "latest", agent, &buffer).at("epoch").get<int>();
  EXPECT_GT(kept_epoch, 0);
  EXPECT_LT(kept_epoch, 8) << "the disk did not fill before the run's end";

  free_space();
  const auto resumed = run_etank("train --resume " + run.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(without_times(read_text(run / "progress.csv")), without_times(read_text(reference / "progress.csv")));
  if (!HasFailure()) fs::remove_all(ws);
}

TEST_F(DiskFull, AStepLogThatCannotBeWrittenStopsEvaluateNamingItAndLeavesNothing) {
  fill_leaving(64 * 1024);
  const fs::path out = mount_point_ / "eval";
  const auto r = run_etank("evaluate --policy random --episodes 40 --log-steps --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const auto errors = error_lines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find("steps.csv: " + std::string(kNoSpace)), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("cannot write"), std::string::npos) << errors[0];
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(mount_point_)) left.push_back(entry.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"filler"});
}

TEST_F(DiskFull, AProgressRowThatCannotBeWrittenNamesItsFileAndKeepsTheOldOne) {
  const fs::path run = mount_point_ / "run";
  fs::create_directories(run);
  rl::write_progress(run, {"1,2,3"}, {});
  const std::string before = read_text(run / rl::kProgressFile);
  fill_leaving(0);
  const std::vector<std::string> rows(20000, std::string(60, '7'));
  try {
    rl::write_progress(run, rows, {});
    FAIL() << "a progress.csv larger than the free space was written";
  } catch (const io::WriteError& error) {
    EXPECT_EQ(std::string(error.what()), "cannot write " + (run / rl::kProgressFile).string() + ": " + kNoSpace);
  }
  EXPECT_EQ(read_text(run / rl::kProgressFile), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(run), fs::directory_iterator()), 1);
}

TEST_F(DiskFull, AFigureThatCannotBeWrittenNamesItsFileAndTheCause) {
  const fs::path ws = fresh_directory("disk_full_plot");
  const auto logged = run_etank("evaluate --policy random --episodes 1 --log-steps --out " + (ws / "eval").string());
  ASSERT_EQ(logged.exit_code, 0) << logged.output;
  fill_leaving(24 * 1024);
  const fs::path figure = mount_point_ / "figure.png";
  const auto r = run_etank("plot steps --run a=" + (ws / "eval").string() + " --column tank --column tau_0 --out " +
                           figure.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const auto errors = error_lines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find("figure"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find(kNoSpace), std::string::npos) << errors[0];
  EXPECT_FALSE(fs::exists(figure));
  if (!HasFailure()) fs::remove_all(ws);
}

TEST_F(DiskFull, AVideoThatCannotBeWrittenNamesItsFileAndTheCause) {
  const fs::path ws = fresh_directory("disk_full_video");
  fill_leaving(0);
  const fs::path clip = mount_point_ / "clip.mp4";
  const auto r = run_etank("evaluate --policy random --episodes 1 --out " + (ws / "eval").string() + " --video " +
                           clip.string() + " --video-size 160x120");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const auto errors = error_lines(r.output);
  ASSERT_EQ(errors.size(), 1u) << r.output;
  EXPECT_NE(errors[0].find(clip.string()), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find(kNoSpace), std::string::npos) << errors[0];
  EXPECT_FALSE(fs::exists(clip));
  EXPECT_FALSE(fs::exists(ws / "eval"));
  if (!HasFailure()) fs::remove_all(ws);
}

}  // namespace
}  // namespace etank::testing_support
