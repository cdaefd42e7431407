// The Slurm launcher against a real single-node cluster (scripts/slurm-start; scripts/test starts one and
// sets ETANK_SLURM_REQUIRED=1 so that a missing cluster fails instead of skipping): a failed task cancels its
// dependents, `etank status` names it and its log, submitting again resumes without redoing work, and the
// study then holds the files the local launcher writes; a 2 × 2 sweep runs through it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "../cli/cli_runner.hpp"
#include "support/test_paths.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing_support::run_command;
using testing_support::run_etank;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json read_json(const fs::path& p) { return json::parse(read(p)); }

// progress.csv without its wall-clock columns (wall time and rates differ between any two runs).
std::string without_times(const std::string& csv) {
  std::istringstream lines(csv);
  std::string line, header, kept;
  std::getline(lines, header);
  std::vector<bool> drop;
  std::string name;
  std::istringstream names(header);
  while (std::getline(names, name, ',')) drop.push_back(name.find("wall") != std::string::npos || name.find("per_s") != std::string::npos);
  kept = header + "\n";
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string field;
    for (std::size_t i = 0; std::getline(fields, field, ','); ++i) kept += (i < drop.size() && drop[i]) ? "," : field + ",";
    kept += "\n";
  }
  return kept;
}

// tank.initial_energy_j as a training run recorded it in its config.yaml [J].
double initial_energy_in(const fs::path& config) {
  const std::string text = read(config);
  const auto at = text.find("initial_energy_j:");
  if (at == std::string::npos) return -1.0;
  return std::stod(text.substr(at + std::string("initial_energy_j:").size()));
}

class SlurmLauncher : public ::testing::Test {
 protected:
  void SetUp() override {
    if (run_command("sinfo --noheader --format=%t").exit_code != 0) {
      const char* required = std::getenv("ETANK_SLURM_REQUIRED");
      if (required && std::string(required) == "1") FAIL() << "no Slurm cluster reachable (scripts/slurm-start)";
      GTEST_SKIP() << "no Slurm cluster reachable; start one with scripts/slurm-start";
    }
    dir_ = fs::temp_directory_path() / ("etank_slurm_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (dir_.empty()) return;
    // A test that failed half-way leaves no job behind: cancel what its studies recorded.
    for (const auto& entry : fs::directory_iterator(dir_)) {
      if (!fs::exists(entry.path() / "slurm.json")) continue;
      const json record = read_json(entry.path() / "slurm.json");
      for (const auto& item : record.items()) run_command("scancel " + item.value().get<std::string>());
    }
    fs::remove_all(dir_);
  }
  static std::string study(const fs::path& out, const std::string& seeds) {
    return "reproduce pendulum --profile smoke --seeds " + seeds + " --out " + out.string();
  }
  // Waits until none of this study's jobs is in the queue.
  static void wait_for_queue_to_drain(const fs::path& out) {
    const json record = read_json(out / "slurm.json");
    for (int tries = 0; tries < 600; ++tries) {
      bool any = false;
      for (const auto& item : record.items()) {
        const std::string id = item.value().get<std::string>();
        any |= run_command("squeue --noheader --me --format=%F | grep -qx " + id).exit_code == 0;
      }
      if (!any) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    FAIL() << "the study's jobs did not leave the queue within 5 min";
  }
  fs::path dir_;
};

TEST_F(SlurmLauncher, ATwoByTwoSweepRunsThroughSlurm) {
  const fs::path out = dir_ / "sweep";
  const auto r = run_etank("sweep --profile smoke --seeds 0 --config " + std::string(etank::test::source_dir()) +
                           "/configs/pendulum.yaml --grid sac.actor_lr=0.001,0.003 --e0-scale 0.5,1 --out " +
                           out.string() + " --launcher slurm --wait");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json summary = read_json(out / "summary.json");
  ASSERT_EQ(summary.at("points").size(), 2u);
  for (const auto& point : summary.at("points")) {
    ASSERT_EQ(point.at("phi_e0").size(), 2u);
    // Each φ_e0 trained with e0 = scale × e* measured for its own point's φ∞ (task energy, margin 0).
    const std::string name = point.at("name").get<std::string>();
    const double e_star = read_json(out / "task_energy" / "phi_inf" / name / "seed_0" / "task_energy.json")
                              .at("task_energy_j")
                              .get<double>();
    for (const auto& at_scale : point.at("phi_e0")) {
      const double scale = at_scale.at("scale").get<double>();
      EXPECT_GT(e_star, 0.0);
      EXPECT_DOUBLE_EQ(at_scale.at("e0_j").get<double>(), scale * e_star);
      std::ostringstream scale_dir;
      scale_dir << "scale_" << scale;
      const fs::path config = out / "train" / "phi_e0" / name / scale_dir.str() / "seed_0" / "config.yaml";
      EXPECT_NEAR(initial_energy_in(config), scale * e_star, 1e-12 * e_star) << config;
    }
  }
  EXPECT_TRUE(fs::exists(out / "figures" / "sweep_return_vs_e0.png"));
  EXPECT_TRUE(fs::exists(out / "figures" / "sweep_task_energy_vs_e0.png"));
}

TEST_F(SlurmLauncher, AFailedTaskCancelsItsDependentsAndResubmittingResumes) {
  const fs::path out = dir_ / "failing";
  // Held at submission, so that the failure can be arranged before anything runs.
  const auto held = run_etank(study(out, "0,1") + " --launcher slurm --slurm-arg=--hold");
  ASSERT_EQ(held.exit_code, 0) << held.output;
  const std::string record = read(out / "slurm.json");
  const auto again = run_etank(study(out, "0,1") + " --launcher slurm --slurm-arg=--hold");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("[train phi_inf] already queued or running as job"), std::string::npos) << again.output;
  EXPECT_EQ(read(out / "slurm.json"), record) << "a queued stage was submitted twice";

  // seed 1's run directory looks resumable but is not a run: `train --resume` refuses it.
  fs::create_directories(out / "train" / "phi_inf" / "seed_1" / "checkpoints");
  const json jobs = json::parse(record);
  for (const auto& item : jobs.items()) {
    ASSERT_EQ(run_command("scontrol release " + item.value().get<std::string>()).exit_code, 0);
  }
  wait_for_queue_to_drain(out);
  EXPECT_TRUE(fs::exists(out / "train" / "phi_inf" / ".seed_0.done"));
  EXPECT_FALSE(fs::exists(out / "task_energy" / "phi_inf" / "seed_0")) << "a dependent of the failure ran";
  const auto status = run_etank("status " + out.string());
  EXPECT_NE(status.output.find("failed: train phi_inf seed 1"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("not a training run directory"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find((out / "logs" / "train_phi_inf_seed_1.log").string()), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("resume with: etank reproduce pendulum"), std::string::npos) << status.output;

  const auto done_seed_0 = fs::last_write_time(out / "logs" / "train_phi_inf_seed_0.log");
  fs::remove_all(out / "train" / "phi_inf" / "seed_1");
  const auto resumed = run_etank(study(out, "0,1") + " --launcher slurm --wait");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(fs::last_write_time(out / "logs" / "train_phi_inf_seed_0.log"), done_seed_0) << "finished work was redone";
  EXPECT_TRUE(fs::exists(out / "summary.md"));
  EXPECT_NE(run_etank("status " + out.string()).output.find("11 of 11 tasks done"), std::string::npos);

  // Through sbatch, failure and resubmission included, a seed's files are those the local launcher writes.
  const fs::path local = dir_ / "local";
  const auto r = run_etank(study(local, "0") + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"eval/phi_inf/seed_0/steps.csv", "eval/phi_e0/seed_0/steps.csv",
                           "eval/phi_e0/seed_0/episodes.csv", "train/phi_e0/seed_0/config.yaml",
                           "train/phi_e0/seed_0/progress.csv"}) {
    EXPECT_EQ(without_times(read(local / file)), without_times(read(out / file))) << file;
  }
  EXPECT_TRUE(fs::exists(out / "logs" / "train_phi_e0_seed_0.log"));  // one log per task, in the study
  EXPECT_TRUE(fs::exists(out / "logs" / "slurm" / "train_phi_e0-0.out"));  // and what Slurm's task printed
}

// Reads the value of a `scontrol show config` setting (e.g. SlurmdPidFile).
std::string slurm_setting(const std::string& name) {
  const auto r = run_command("scontrol show config | awk -F' = ' '/^" + name + " /{print $2}'");
  std::string value = r.output;
  while (!value.empty() && (value.back() == '\n' || value.back() == ' ')) value.pop_back();
  return value;
}

int rows_of(const fs::path& csv) {
  std::ifstream in(csv);
  int rows = -1;
  for (std::string line; std::getline(in, line);) ++rows;
  return rows;
}

// A process's parent and children, from /proc (field 4 of /proc/PID/stat is the parent).
long parent_of(long pid) {
  const std::string stat = read("/proc/" + std::to_string(pid) + "/stat");
  if (stat.rfind(')') == std::string::npos) return 0;  // gone meanwhile
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));
  std::string state;
  long parent = 0;
  fields >> state >> parent;
  return parent;
}

std::vector<long> children_of(long pid) {
  std::vector<long> children;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    if (parent_of(std::stol(name)) == pid) children.push_back(std::stol(name));
  }
  return children;
}

json sessions_of(const fs::path& run) { return read_json(run / "metadata.json").at("sessions"); }

// The study in these tests: the smoke profile with a training long enough to be caught in the middle.
std::string long_study(const fs::path& out) {
  return "reproduce pendulum --profile smoke --seeds 0 --set schedule.training_episodes=30 --out " + out.string();
}

// Preemption: `scontrol requeue` of a training task in the middle of its run. The task stops at the SIGTERM
// (keeping its last checkpoint), Slurm runs it again (--requeue), it resumes, and the study ends with the files
// an uninterrupted local run writes.
TEST_F(SlurmLauncher, ARequeuedTrainingTaskResumesAndTheStudyEndsAsAnUninterruptedOne) {
  const fs::path out = dir_ / "requeued";
  const auto submitted = run_etank(long_study(out) + " --launcher slurm");
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  const fs::path run = out / "train" / "phi_inf" / "seed_0";
  for (int tries = 0; tries < 3000 && rows_of(run / "progress.csv") < 3; ++tries)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(rows_of(run / "progress.csv"), 3) << "training did not start";
  ASSERT_LT(rows_of(run / "progress.csv"), 30) << "training ended before the requeue";
  const std::string job = read_json(out / "slurm.json").at("train_phi_inf").get<std::string>();
  ASSERT_EQ(run_command("scontrol requeue " + job + "_0").exit_code, 0);
  wait_for_queue_to_drain(out);
  const auto status = run_etank("status " + out.string());
  EXPECT_NE(status.output.find("6 of 6 tasks done"), std::string::npos) << status.output;
  const json sessions = sessions_of(run);
  ASSERT_EQ(sessions.size(), 2u) << sessions.dump();
  EXPECT_GE(sessions[1].at("starting_epoch").get<int>(), 2) << "the requeued task started over";
  EXPECT_NE(read(out / "logs" / "slurm" / "train_phi_inf-0.out").find("interrupted train phi_inf seed 0 (signal 15)"),
            std::string::npos);

  const fs::path local = dir_ / "uninterrupted";
  const auto r = run_etank(long_study(local) + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"train/phi_inf/seed_0/progress.csv", "train/phi_inf/seed_0/config.yaml",
                           "train/phi_e0/seed_0/progress.csv", "train/phi_e0/seed_0/config.yaml",
                           "eval/phi_inf/seed_0/steps.csv", "eval/phi_e0/seed_0/steps.csv",
                           "eval/phi_e0/seed_0/episodes.csv"}) {
    EXPECT_EQ(without_times(read(local / file)), without_times(read(out / file))) << file;
  }
}

// A node that disappears: slurmd and the task's processes killed at once, as a machine that dies. Slurm still
// lists the task as RUNNING; `etank status` shows it lost with the resume command; once a node is back,
// submitting again resumes it and redoes nothing that finished.
TEST_F(SlurmLauncher, ATaskWhoseNodeDisappearsIsShownLostAndResubmittingResumesIt) {
  ::setenv("ETANK_TASK_HEARTBEAT_S", "1", 1);  // sbatch passes it on to the tasks
  const fs::path out = dir_ / "lost";
  const auto submitted = run_etank(long_study(out) + " --launcher slurm");
  ASSERT_EQ(submitted.exit_code, 0) << submitted.output;
  const fs::path run = out / "train" / "phi_e0" / "seed_0";
  for (int tries = 0; tries < 6000 && rows_of(run / "progress.csv") < 3; ++tries)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(rows_of(run / "progress.csv"), 3) << "the φ_e0 training did not start";
  const auto finished_log = fs::last_write_time(out / "logs" / "train_phi_inf_seed_0.log");

  // The machine dies: its slurmd, the job's step daemon, the task and its training, all at once.
  const std::string slurmd_pid = std::to_string(std::stol(read(slurm_setting("SlurmdPidFile"))));
  const std::string marker = read(out / "train" / "phi_e0" / ".seed_0.running");
  const long task_pid = std::stol(marker.substr(marker.find(' ') + 1));
  std::string kill_all = "kill -9 " + slurmd_pid + " " + std::to_string(parent_of(task_pid)) + " " +
                         std::to_string(task_pid);
  for (long child : children_of(task_pid)) kill_all += " " + std::to_string(child);
  // Whatever happens below, the cluster gets its node back for the tests after this one.
  struct NodeBack {
    ~NodeBack() {
      if (run_command("sinfo -h -o %t | grep -qx idle").exit_code != 0) run_command("slurmd -N localhost");
    }
  } node_back;
  ASSERT_EQ(run_command(kill_all).exit_code, 0) << kill_all;
  std::this_thread::sleep_for(std::chrono::seconds(5));  // more than three missed heartbeats
  const auto status = run_etank("status " + out.string());
  EXPECT_NE(status.output.find("train phi_e0 seed 0"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("lost"), std::string::npos) << status.output;
  EXPECT_EQ(status.output.find("running"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("resume with: etank reproduce pendulum"), std::string::npos) << status.output;

  // A node is back (the same one, restarted); the study is submitted again.
  ASSERT_EQ(run_command("slurmd -N localhost").exit_code, 0);
  for (int tries = 0; tries < 100 && run_command("sinfo -h -o %t | grep -qx idle").exit_code != 0; ++tries)
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto resumed = run_etank(long_study(out) + " --launcher slurm --wait");
  ::unsetenv("ETANK_TASK_HEARTBEAT_S");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(fs::last_write_time(out / "logs" / "train_phi_inf_seed_0.log"), finished_log) << "finished work was redone";
  const json sessions = sessions_of(run);
  ASSERT_GE(sessions.size(), 2u) << sessions.dump();
  EXPECT_GE(sessions.back().at("starting_epoch").get<int>(), 2) << "the lost task started over";
  EXPECT_EQ(rows_of(run / "progress.csv"), 30);
  EXPECT_NE(run_etank("status " + out.string()).output.find("6 of 6 tasks done"), std::string::npos);
}

}  // namespace
}  // namespace etank
