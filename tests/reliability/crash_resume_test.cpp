// kill -9 of `etank train` at random moments, then --resume, until the run finishes. After every kill the run
// directory must be usable: config.yaml, progress.csv and checkpoints/latest parse and agree, policy.pt loads,
// and the only leftovers are temporaries a resume never reads. At the end progress.csv has every epoch once,
// in order. The kill points come from a fixed seed, so a failure replays.
#include <gtest/gtest.h>
#include <signal.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <iostream>
#include <cstdlib>
#include <random>
#include <sstream>
#include <thread>

#include "reliability_support.hpp"
#include "rl/torchscript.hpp"
#include "support/test_paths.hpp"

extern char** environ;

namespace etank::testing_support {
namespace {

using namespace std::chrono_literals;

constexpr int kEpochs = 12;
constexpr int kKills = 10;
constexpr std::uint64_t kKillSeed = 20240607;

std::string tiny_config_yaml() {
  return "env: {name: pendulum}\n"
         "sac: {hidden_layers: [16], batch_size: 16, buffer_capacity: 4000}\n"
         "schedule: {training_episodes: " + std::to_string(kEpochs) +
         ", training_episode_steps: 200, train_freq: 100, learning_starts: 100, gradient_steps: 20}\n"
         "evaluation: {every_episodes: 1, episodes: 1, episode_steps: 100}\n"
         "run: {checkpoint_every_epochs: 1}\n";
}

pid_t spawn_etank(const std::vector<std::string>& arguments, const fs::path& log) {
  std::vector<std::string> argv_storage = {etank::test::etank_binary()};
  argv_storage.insert(argv_storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& argument : argv_storage) argv.push_back(argument.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    rows.push_back(fields);
  }
  return rows;
}

int progress_rows(const fs::path& run) {
  if (!fs::exists(run / "progress.csv")) return 0;
  return static_cast<int>(csv_rows(run / "progress.csv").size()) - 1;
}

// Waits until the run has logged one more epoch than before (so the kill lands in real work whatever the
// machine's speed), then `extra` longer: right after a progress row the trainer writes its checkpoints.
// Returns the exit status if the child ends first, else kills it and returns -1.
int kill_after_next_epoch(pid_t pid, const fs::path& run, std::chrono::milliseconds extra) {
  const int rows_before = progress_rows(run);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  int status = 0;
  while (progress_rows(run) <= rows_before && std::chrono::steady_clock::now() < give_up) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(2ms);
  }
  const auto deadline = std::chrono::steady_clock::now() + extra;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(1ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

// Waits up to limit; returns the exit status, or kills the child and returns -1 if it is still running.
int wait_for(pid_t pid, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(10ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

// progress.csv: a header, then rows of the same width whose epoch column counts 1, 2, ... Returns the rows.
int check_progress(const fs::path& path) {
  const auto rows = csv_rows(path);
  EXPECT_FALSE(rows.empty()) << path << " has no header";
  if (rows.empty()) return 0;
  EXPECT_EQ(rows[0].at(0), "epoch");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].size(), rows[0].size()) << "incomplete row " << i << " of " << path;
    EXPECT_EQ(rows[i].at(0), std::to_string(i)) << "epochs not consecutive in " << path;
  }
  return static_cast<int>(rows.size()) - 1;
}

// Loads checkpoints/latest into an agent built from the run's own config; returns its epoch (-1 if none).
int check_latest_checkpoint(const fs::path& run, const core::EnvSpec& spec) {
  const fs::path latest = run / "checkpoints" / "latest";
  if (!fs::exists(latest)) return -1;
  const config::TrainConfig config = config::load_train_config((run / "config.yaml").string());
  rl::SacAgent agent(config, spec.observation_size, spec.action_size, 0);
  rl::ReplayBuffer buffer(static_cast<std::size_t>(config.sac.buffer_capacity), spec.observation_size,
                          spec.action_size);
  try {
    return rl::load_checkpoint(latest, agent, &buffer).at("epoch").get<int>();
  } catch (const std::exception& error) {
    ADD_FAILURE() << "checkpoints/latest does not load: " << error.what();
    return -1;
  }
}

// Hidden entries a kill may leave: atomic-write temporaries and checkpoint staging, never read on resume.
bool is_known_temporary(const std::string& name) {
  // .etank.lock: the run directory's lock file, which a kill -9 leaves (its lock dies with the process).
  return name.find(".tmp-") != std::string::npos || name.ends_with(".staging") || name.ends_with(".previous") ||
         name == ".etank.lock";
}

void check_run_directory(const fs::path& run, const core::EnvSpec& spec) {
  if (!fs::exists(run / "config.yaml")) return;  // killed before the run directory was written
  EXPECT_NO_THROW(config::load_train_config((run / "config.yaml").string()));
  const int progress_epochs = fs::exists(run / "progress.csv") ? check_progress(run / "progress.csv") : 0;
  const int checkpoint_epoch = check_latest_checkpoint(run, spec);
  EXPECT_LE(checkpoint_epoch, progress_epochs) << "the checkpoint is ahead of progress.csv";
  if (fs::exists(run / "policy.pt")) {
    EXPECT_NO_THROW(rl::load_torchscript_policy(run / "policy.pt", spec));
  }
  for (const auto& entry : fs::recursive_directory_iterator(run)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".")) {
      EXPECT_TRUE(is_known_temporary(name)) << "unexpected leftover " << entry.path();
    }
  }
}

TEST(CrashResume, KilledTrainingResumesToACompleteConsistentRun) {
  const fs::path ws = fresh_directory("crash_resume");
  write_text(ws / "c.yaml", tiny_config_yaml());
  const fs::path run = ws / "run", log = ws / "train.log";
  const auto env = stack::make_env(stack::EnvConfig{});
  std::mt19937_64 rng(kKillSeed);
  // A third of the kills land at a random moment after start (start-up, warm-up, the first epoch), the
  // others at a random delay after an epoch's progress row (in and around the checkpoint writes).
  std::uniform_int_distribution<int> kill_after_start_ms(5, 1500), kill_after_epoch_ms(0, 60);
  std::bernoulli_distribution kill_early(1.0 / 3.0);
  int kills = 0;
  std::string epochs_after_kills;
  for (int attempt = 0; attempt < kKills; ++attempt) {
    const bool started = fs::exists(run / "config.yaml");
    const std::vector<std::string> arguments =
        started ? std::vector<std::string>{"train", "--resume", run.string()}
                : std::vector<std::string>{"train", "--config", (ws / "c.yaml").string(), "--out", run.string()};
    const pid_t pid = spawn_etank(arguments, log);
    ASSERT_GT(pid, 0);
    const int status = kill_early(rng)
                           ? wait_for(pid, std::chrono::milliseconds(kill_after_start_ms(rng)))
                           : kill_after_next_epoch(pid, run, std::chrono::milliseconds(kill_after_epoch_ms(rng)));
    if (status == -1) {
      ++kills;
    } else {
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_text(log);
      break;  // finished before the kill: the rest of the test checks the finished run
    }
    check_run_directory(run, env->spec());
    epochs_after_kills += " " + std::to_string(fs::exists(run / "progress.csv") ? check_progress(run / "progress.csv") : -1);
    if (HasFailure()) FAIL() << "after kill " << kills << ":\n" << read_text(log);
  }
  const pid_t pid = spawn_etank({"train", "--resume", run.string()}, log);
  ASSERT_GT(pid, 0);
  const int status = wait_for(pid, std::chrono::minutes(20));
  ASSERT_TRUE(status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_text(log);
  check_run_directory(run, env->spec());
  EXPECT_EQ(check_progress(run / "progress.csv"), kEpochs);
  EXPECT_EQ(check_latest_checkpoint(run, env->spec()), kEpochs);
  EXPECT_GT(kills, 0) << "no kill landed: the kill points are too late for this machine";
  std::cout << "kills: " << kills << ", progress rows seen after each kill:" << epochs_after_kills << "\n";
  if (!HasFailure()) fs::remove_all(ws);
}

// Ctrl-C is a request, not a kill: training stops at the next step with its last checkpoint kept and says how to
// resume; the resumed run then completes.
TEST(Interrupt, CtrlCDuringTrainingKeepsTheLastCheckpointAndSaysHowToResume) {
  const fs::path ws = fresh_directory("interrupt_train");
  write_text(ws / "c.yaml", tiny_config_yaml());
  const fs::path run = ws / "run", log = ws / "train.log";
  const pid_t pid = spawn_etank({"train", "--config", (ws / "c.yaml").string(), "--out", run.string()}, log);
  ASSERT_GT(pid, 0);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (progress_rows(run) < 1 && std::chrono::steady_clock::now() < give_up) std::this_thread::sleep_for(5ms);
  ASSERT_GE(progress_rows(run), 1) << read_text(log);
  ::kill(pid, SIGINT);
  const int status = wait_for(pid, std::chrono::minutes(2));
  ASSERT_NE(status, -1) << "training did not stop after SIGINT: " << read_text(log);
  ASSERT_TRUE(WIFEXITED(status)) << read_text(log);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  const std::string output = read_text(log);
  EXPECT_NE(output.find("etank: interrupted in epoch"), std::string::npos) << output;
  EXPECT_NE(output.find("resume with: etank train --resume " + run.string()), std::string::npos) << output;
  const auto env = stack::make_env(stack::EnvConfig{});
  check_run_directory(run, env->spec());
  const pid_t resumed = spawn_etank({"train", "--resume", run.string()}, log);
  ASSERT_GT(resumed, 0);
  const int resumed_status = wait_for(resumed, std::chrono::minutes(10));
  ASSERT_TRUE(resumed_status != -1 && WIFEXITED(resumed_status) && WEXITSTATUS(resumed_status) == 0) << read_text(log);
  EXPECT_EQ(check_progress(run / "progress.csv"), kEpochs);
  if (!HasFailure()) fs::remove_all(ws);
}

TEST(Interrupt, CtrlCDuringEvaluateLeavesNoPartialDirectory) {
  const fs::path ws = fresh_directory("interrupt_evaluate");
  const fs::path out = ws / "eval", log = ws / "evaluate.log";
  const pid_t pid = spawn_etank({"evaluate", "--env", "pendulum", "--policy", "random", "--episodes", "100000",
                                 "--out", out.string()},
                                log);
  ASSERT_GT(pid, 0);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (read_text(log).find("episode 2/") == std::string::npos && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(5ms);
  ::kill(pid, SIGINT);
  const int status = wait_for(pid, std::chrono::minutes(1));
  ASSERT_NE(status, -1) << "evaluate did not stop after SIGINT";
  ASSERT_TRUE(WIFEXITED(status)) << read_text(log);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  EXPECT_NE(read_text(log).find("etank: interrupted at episode"), std::string::npos) << read_text(log);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& entry : fs::directory_iterator(ws)) {
    EXPECT_EQ(entry.path().filename().string().find(".eval.partial"), std::string::npos) << entry.path();
  }
  if (!HasFailure()) fs::remove_all(ws);
}

}  // namespace
}  // namespace etank::testing_support
