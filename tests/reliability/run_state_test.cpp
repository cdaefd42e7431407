// The run directory under faults of its own: a damaged newest checkpoint (resume falls back to
// checkpoints/previous, saying so, or refuses with the cause; it never trains from a damaged file), two
// writers on one directory (the second is refused with the first one's PID; a lock left by a dead process is
// taken over, saying so), and a replay buffer that cannot fit in memory (refused before training starts with
// the estimate and what is available).
#include <gtest/gtest.h>

#include "../cli/cli_runner.hpp"
#include "io/directory_lock.hpp"
#include "process_support.hpp"
#include "reliability_support.hpp"
#include "rl/memory_budget.hpp"

namespace etank::testing_support {
namespace {

using namespace std::chrono_literals;

std::string small_run_yaml(int epochs) {
  return "env: {name: pendulum}\n"
         "sac: {hidden_layers: [16], batch_size: 16, buffer_capacity: 4000}\n"
         "schedule: {training_episodes: " + std::to_string(epochs) +
         ", training_episode_steps: 200, train_freq: 100, learning_starts: 100, gradient_steps: 10}\n"
         "evaluation: {every_episodes: 1, episodes: 1, episode_steps: 100}\n"
         "run: {checkpoint_every_epochs: 1}\n";
}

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

int checkpoint_epoch(const fs::path& checkpoint) {
  const auto manifest_free = nlohmann::json::parse(read_text(checkpoint / "agent.json"));
  return manifest_free.at("trainer").at("epoch").get<int>();
}

// A run trained for `epochs` of `total`, as an interrupted run leaves it.
fs::path trained_run(const fs::path& ws, const std::string& name, int epochs, int total) {
  write_text(ws / (name + ".yaml"), small_run_yaml(total));
  const fs::path run = ws / name;
  auto r = run_etank("train --config " + (ws / (name + ".yaml")).string() + " --out " + run.string() +
                     " --set schedule.training_episodes=" + std::to_string(epochs));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // The recorded run is the longer one, as if it had stopped after `epochs`.
  write_text(run / "config.yaml", config::to_yaml(config::load_train_config((ws / (name + ".yaml")).string())));
  return run;
}

TEST(DamagedCheckpoint, ResumeFallsBackToThePreviousGenerationAndEndsAsAnUninterruptedRun) {
  const fs::path ws = fresh_directory("damaged_checkpoint");
  const fs::path reference = trained_run(ws, "reference", 4, 4);
  for (const auto& [name, damage] : std::vector<std::pair<std::string, std::function<void(const fs::path&)>>>{
           {"truncated", [](const fs::path& c) { fs::resize_file(c / "learner.pt", fs::file_size(c / "learner.pt") / 2); }},
           {"bit_flipped", [](const fs::path& c) {
              std::string bytes = read_text(c / "buffer.bin");
              bytes[bytes.size() / 3] ^= 0x04;
              write_text(c / "buffer.bin", bytes);
            }}}) {
    const fs::path run = trained_run(ws, name, 3, 4);
    ASSERT_TRUE(fs::exists(run / "checkpoints" / "previous")) << "no previous generation kept";
    EXPECT_EQ(checkpoint_epoch(run / "checkpoints" / "latest"), 3);
    EXPECT_EQ(checkpoint_epoch(run / "checkpoints" / "previous"), 2);
    damage(run / "checkpoints" / "latest");
    const auto resumed = run_etank("train --resume " + run.string());
    ASSERT_EQ(resumed.exit_code, 0) << name << ": " << resumed.output;
    EXPECT_NE(resumed.output.find((run / "checkpoints" / "latest").string() + ": " +
                                  (name == "truncated" ? "learner.pt is truncated" : "buffer.bin is corrupt")),
              std::string::npos)
        << resumed.output;
    EXPECT_NE(resumed.output.find("resuming from " + (run / "checkpoints" / "previous").string() + " (epoch 2) instead"),
              std::string::npos)
        << resumed.output;
    EXPECT_EQ(without_times(read_text(run / "progress.csv")), without_times(read_text(reference / "progress.csv")))
        << name;
    EXPECT_EQ(checkpoint_epoch(run / "checkpoints" / "latest"), 4);
    EXPECT_EQ(checkpoint_epoch(run / "checkpoints" / "previous"), 3);
  }
  if (!HasFailure()) fs::remove_all(ws);
}

TEST(DamagedCheckpoint, WithoutAPreviousGenerationResumeRefusesWithTheCause) {
  const fs::path ws = fresh_directory("damaged_checkpoint_alone");
  const fs::path run = trained_run(ws, "run", 1, 3);
  ASSERT_FALSE(fs::exists(run / "checkpoints" / "previous"));
  const std::string latest = (run / "checkpoints" / "latest").string();
  std::string bytes = read_text(run / "checkpoints" / "latest" / "learner.pt");
  bytes[bytes.size() / 2] ^= 0x01;
  write_text(run / "checkpoints" / "latest" / "learner.pt", bytes);
  const auto before = snapshot(run);
  const auto r = run_etank("train --resume " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(line_count(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("checkpoint " + latest + ": learner.pt is corrupt (checksum mismatch); there is no previous "
                          "checkpoint to fall back to"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(snapshot(run), before) << "a refused resume changed the run";
  if (!HasFailure()) fs::remove_all(ws);
}

TEST(RunLock, ASecondWriterIsRefusedWithTheFirstOnesPidAndAStaleLockIsTakenOver) {
  const fs::path ws = fresh_directory("run_lock");
  const fs::path run = trained_run(ws, "run", 1, 400);
  const fs::path log = ws / "first.log";
  const pid_t first = spawn_etank_session({"train", "--resume", run.string()}, log);
  ASSERT_GT(first, 0);
  ASSERT_TRUE(eventually([&] { return read_text(log).find("epoch 2/400") != std::string::npos; }, 2min)) << read_text(log);
  const auto second = run_etank("train --resume " + run.string());
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_EQ(line_count(second.output), 1u) << second.output;
  EXPECT_NE(second.output.find(run.string() + " is in use by PID " + std::to_string(first) + " on "), std::string::npos)
      << second.output;
  EXPECT_NE(second.output.find("etank train --resume " + run.string()), std::string::npos) << second.output;
  const auto overwrite = run_etank("train --config " + (ws / "run.yaml").string() + " --out " + run.string() + " --overwrite");
  EXPECT_EQ(overwrite.exit_code, 2) << overwrite.output;
  EXPECT_NE(overwrite.output.find("is in use by PID " + std::to_string(first)), std::string::npos) << overwrite.output;

  // kill -9 leaves the lock file; the kernel released its lock, so the next writer takes it over.
  ::kill(-first, SIGKILL);
  ASSERT_NE(wait_or_kill(first, 1min), -1);
  ASSERT_TRUE(fs::exists(run / io::kLockFile));
  write_text(ws / "short.yaml", small_run_yaml(3));  // the rest of the run kept short
  write_text(run / "config.yaml", config::to_yaml(config::load_train_config((ws / "short.yaml").string())));
  const auto after = run_etank("train --resume " + run.string());
  EXPECT_EQ(after.exit_code, 0) << after.output;
  EXPECT_NE(after.output.find("etank: taking over the lock of " + run.string() + " left by PID " +
                              std::to_string(first) + " on "),
            std::string::npos)
      << after.output;
  EXPECT_FALSE(fs::exists(run / io::kLockFile)) << "the lock is not released at exit";
  if (!HasFailure()) fs::remove_all(ws);
}

TEST(MemoryBudget, AReplayBufferLargerThanTheMachineIsRefusedBeforeTrainingStarts) {
  const fs::path ws = fresh_directory("memory_budget");
  write_text(ws / "c.yaml", small_run_yaml(2));
  // 3 × 10^9 transitions of the Pendulum: 102 GB, with its checkpoint copy 204 GB; the machine has far less.
  const auto r = run_etank("train --config " + (ws / "c.yaml").string() + " --out " + (ws / "run").string() +
                           " --set sac.buffer_capacity=3000000000");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(line_count(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("training needs about 190.0 GiB of memory (replay buffer: sac.buffer_capacity = 3000000000 "
                          "transitions of 34 bytes = 95.0 GiB + 95.0 GiB to checkpoint it"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("is available (MemAvailable in /proc/meminfo)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(ws / "run")) << "a refused run left a directory";
  if (!HasFailure()) fs::remove_all(ws);
}

TEST(MemoryBudget, TheSlurmJobsMemoryLimitIsTheOneThatCounts) {
  const fs::path ws = fresh_directory("memory_budget_slurm");
  write_text(ws / "c.yaml", small_run_yaml(2));
  // 4 × 10^6 transitions: 136 MB (272 MB with its checkpoint), which the machine has but a --mem=200M job has not.
  const std::string train = std::string(etank::test::etank_binary()) + " train --config " + (ws / "c.yaml").string() +
                            " --out " + (ws / "run").string();
  const auto r = run_command("SLURM_MEM_PER_NODE=200 " + train + " --set sac.buffer_capacity=4000000");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the Slurm job's memory, 200 MiB (SLURM_MEM_PER_NODE=200 MB)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lower sac.buffer_capacity to at most "), std::string::npos) << r.output;
  const auto fits = run_command("SLURM_MEM_PER_NODE=2000 " + train + " --set sac.buffer_capacity=4000");
  EXPECT_EQ(fits.exit_code, 0) << fits.output;
  if (!HasFailure()) fs::remove_all(ws);
}

TEST(MemoryBudget, TheSmallestSourceIsNamed) {
  runtime::MemorySources sources;
  sources.meminfo = "MemTotal: 100 kB\nMemAvailable:    8000000 kB\n";
  EXPECT_EQ(runtime::smallest_available(sources).source, "MemAvailable in /proc/meminfo");
  EXPECT_EQ(runtime::smallest_available(sources).bytes, 8000000ull * 1024);
  sources.cgroup_limit = 4ull << 30;
  sources.cgroup_usage = 1ull << 30;
  sources.cgroup_file = "/sys/fs/cgroup/x/memory.max";
  EXPECT_EQ(runtime::smallest_available(sources).bytes, 3ull << 30);
  EXPECT_NE(runtime::smallest_available(sources).source.find("/sys/fs/cgroup/x/memory.max"), std::string::npos);
  sources.slurm_limit_bytes = 2ull << 30;
  sources.resident_bytes = 1ull << 29;
  sources.slurm_variable = "SLURM_MEM_PER_NODE=2048 MB";
  EXPECT_EQ(runtime::smallest_available(sources).bytes, (2ull << 30) - (1ull << 29));
  EXPECT_FALSE(runtime::smallest_available(runtime::MemorySources{}).known);
}

}  // namespace
}  // namespace etank::testing_support
