// Plans, the task runner and the local launcher, with /bin/sh standing in for etank so that every path is
// fast and exact: skip when done, resume when a run has checkpoints, start afresh otherwise, markers for
// each outcome, a failed stage stopping the study with its log, and `etank status` reading it all back.
// Also the sweep's grids, scales and points.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/local_launcher.hpp"
#include "experiments/study_files.hpp"
#include "experiments/study_plan.hpp"
#include "experiments/study_status.hpp"
#include "experiments/sweep_study.hpp"
#include "experiments/task_runner.hpp"
#include "io/error.hpp"

namespace etank::experiments {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class StudyPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("etank_plan_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A task whose "etank" is /bin/sh: args are `-c SCRIPT`, the script writing into the task's output.
  StudyTask shell_task(const std::string& name, const std::string& script, const std::string& resume_script = "") {
    const fs::path out = dir_ / "runs" / name;
    StudyTask task{name, out, {"-c", "mkdir -p " + out.string() + " && " + script}, {}};
    if (!resume_script.empty()) task.resume_args = {"-c", resume_script};
    return task;
  }
  StudyPlan plan(std::vector<StudyStage> stages) { return {dir_, {"reproduce", "pendulum", "--out", dir_.string()}, stages}; }
  fs::path dir_;
};

TEST_F(StudyPlanTest, PlanSurvivesItsJsonFile) {
  StudyPlan p = plan({{"train phi_inf", {shell_task("a", "true", "echo resume")}, {}},
                      {"evaluate", {shell_task("b", "true")}, {"train phi_inf"}}});
  write_plan(p);
  const StudyPlan back = read_plan(dir_);
  EXPECT_EQ(back.study_dir, p.study_dir);
  EXPECT_EQ(back.command, p.command);
  ASSERT_EQ(back.stages.size(), 2u);
  EXPECT_EQ(back.stages[1].after, std::vector<std::string>{"train phi_inf"});
  EXPECT_EQ(back.stages[0].tasks[0].args, p.stages[0].tasks[0].args);
  EXPECT_EQ(back.stages[0].tasks[0].resume_args, p.stages[0].tasks[0].resume_args);
  EXPECT_EQ(find_stage(back, "train_phi_inf").name, "train phi_inf");
  EXPECT_THROW(find_stage(back, "report"), UserError);
}

TEST_F(StudyPlanTest, ReadingAMissingOrBrokenPlanIsAUserError) {
  EXPECT_THROW(read_plan(dir_), UserError);
  std::ofstream(plan_file(dir_)) << "{\"stages\": 3}";
  EXPECT_THROW(read_plan(dir_), UserError);
}

TEST_F(StudyPlanTest, PrepareSkipsDoneResumesCheckpointsAndClearsTheRest) {
  const StudyTask task = shell_task("run", "true", "echo resume");
  fs::create_directories(task.output / "checkpoints");
  EXPECT_EQ(prepare_task(task).args, task.resume_args);
  EXPECT_TRUE(fs::exists(task.output / "checkpoints"));

  fs::remove_all(task.output / "checkpoints");
  std::ofstream(task.output / "half-written.csv") << "1,2";
  const TaskStart fresh = prepare_task(task);
  EXPECT_EQ(fresh.args, task.args);
  EXPECT_FALSE(fs::exists(task.output));  // unfinished and not resumable: removed

  mark_finished(task.output, 0);
  EXPECT_TRUE(prepare_task(task).already_done);
}

TEST_F(StudyPlanTest, MarkersRecordRunningDoneAndFailed) {
  const fs::path out = dir_ / "x" / "seed_0";
  mark_running(out);
  ASSERT_TRUE(read_running_mark(out).has_value());
  EXPECT_EQ(read_running_mark(out)->pid, static_cast<long>(::getpid()));
  mark_finished(out, 7);
  EXPECT_FALSE(read_running_mark(out).has_value());
  EXPECT_EQ(read_failed_exit_code(out), 7);
  EXPECT_FALSE(fs::exists(done_marker(out)));
  mark_running(out);  // a new attempt clears the failure
  EXPECT_FALSE(read_failed_exit_code(out).has_value());
  mark_finished(out, 0);
  EXPECT_TRUE(fs::exists(done_marker(out)));
}

TEST_F(StudyPlanTest, LocalLauncherRunsStagesInOrderAndSkipsFinishedTasks) {
  const fs::path order = dir_ / "order.txt";
  StudyPlan p = plan({{"first", {shell_task("a", "echo a >> " + order.string()), shell_task("b", "echo b >> " + order.string())}, {}},
                      {"second", {shell_task("c", "echo c >> " + order.string())}, {"first"}}});
  LocalLauncher launcher("/bin/sh", 2);
  EXPECT_EQ(launcher.launch(p), LaunchOutcome::completed);
  const std::string once = read(order);
  EXPECT_EQ(once.size(), 6u);
  EXPECT_EQ(once.substr(4), "c\n");  // the second stage after both tasks of the first
  launcher.launch(p);
  EXPECT_EQ(read(order), once);  // nothing redone
  EXPECT_TRUE(fs::exists(plan_file(dir_)));
}

TEST_F(StudyPlanTest, AFailedTaskStopsTheStudyNamesItsLogAndShowsInStatus) {
  StudyPlan p = plan({{"train", {shell_task("good", "true"), shell_task("bad", "echo 'no such config key: sac.lr' >&2; exit 3")}, {}},
                      {"evaluate", {shell_task("later", "true")}, {"train"}}});
  LocalLauncher launcher("/bin/sh", 2);
  try {
    launcher.launch(p);
    FAIL() << "the failing task did not stop the study";
  } catch (const UserError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("bad exited with 3"), std::string::npos) << message;
    EXPECT_NE(message.find("no such config key"), std::string::npos) << message;
    EXPECT_NE(message.find(task_log(dir_, "bad").string()), std::string::npos) << message;
  }
  const auto status = study_status(dir_);
  ASSERT_EQ(status.size(), 3u);
  EXPECT_EQ(status[0].state, TaskState::done);
  EXPECT_EQ(status[1].state, TaskState::failed);
  EXPECT_EQ(status[1].detail, "exit 3");
  EXPECT_EQ(status[2].state, TaskState::not_started);
  const std::string screen = render_study_status(dir_);
  EXPECT_NE(screen.find("1 of 3 tasks done, 1 failed"), std::string::npos) << screen;
  EXPECT_NE(screen.find("no such config key"), std::string::npos) << screen;
  EXPECT_NE(screen.find("resume with: etank reproduce pendulum --out " + dir_.string()), std::string::npos) << screen;
}

// A process that died without recording an outcome leaves a lost task (a clean stop by a signal leaves an
// interrupted one).
TEST_F(StudyPlanTest, AProcessThatDiedLeavesALostTask) {
  StudyPlan p = plan({{"train", {shell_task("run", "true")}, {}}});
  write_plan(p);
  fs::create_directories(p.stages[0].tasks[0].output.parent_path());
  // A marker naming this host and a pid that cannot be alive (beyond pid_max).
  std::ofstream(running_marker(p.stages[0].tasks[0].output)) << this_host() << " 99999999\n";
  EXPECT_EQ(study_status(dir_)[0].state, TaskState::lost);
  mark_running(p.stages[0].tasks[0].output);  // this very process: alive
  EXPECT_EQ(study_status(dir_)[0].state, TaskState::running);
  mark_interrupted(p.stages[0].tasks[0].output, 15);
  EXPECT_EQ(study_status(dir_)[0].state, TaskState::interrupted);
}

TEST(SweepInput, GridsKeepBracketedValuesWholeAndRefuseMalformedOnes) {
  const SweepGrid grid = parse_grid("sac.hidden_layers=[64,64],[256,256]");
  EXPECT_EQ(grid.key, "sac.hidden_layers");
  EXPECT_EQ(grid.values, (std::vector<std::string>{"[64,64]", "[256,256]"}));
  EXPECT_THROW(parse_grid("sac.actor_lr"), UserError);
  EXPECT_THROW(parse_grid("=1,2"), UserError);
  EXPECT_THROW(parse_grid("lr=1,2"), UserError);         // not section.key
  EXPECT_THROW(parse_grid("sac.actor_lr=1,,2"), UserError);
  EXPECT_THROW(parse_grid("sac.actor_lr=1,1"), UserError);
}

TEST(SweepInput, ScalesArePositiveDistinctNumbers) {
  EXPECT_EQ(parse_e0_scales("0.25,1,2"), (std::vector<double>{0.25, 1.0, 2.0}));
  EXPECT_THROW(parse_e0_scales("0.5,0"), UserError);
  EXPECT_THROW(parse_e0_scales("-1"), UserError);
  EXPECT_THROW(parse_e0_scales("1,x"), UserError);
  EXPECT_THROW(parse_e0_scales("1,1.0"), UserError);
  EXPECT_THROW(parse_e0_scales("nan"), UserError);
}

TEST(SweepInput, PointsAreTheProductOfTheGrids) {
  const auto points = sweep_points({parse_grid("sac.actor_lr=0.1,0.2"), parse_grid("sac.tau=0.01,0.02,0.03")});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].assignments, (std::vector<std::string>{"sac.actor_lr=0.1", "sac.tau=0.01"}));
  EXPECT_EQ(points[5].assignments, (std::vector<std::string>{"sac.actor_lr=0.2", "sac.tau=0.03"}));
  EXPECT_EQ(points[0].name, "sac.actor_lr_0.1+sac.tau_0.01");
  EXPECT_EQ(sweep_points({}).front().name, "base");
}

TEST(SweepPlan, EnergyBudgetSweepTrainsPhiE0PerScaleFromItsOwnPhiInf) {
  SweepOptions o;
  o.profile.overrides = {"schedule.training_episodes=2"};
  o.seeds = {0, 7};
  o.e0_scales = {0.5, 1.0, 2.0};
  o.config_path = "c.yaml";
  o.out_dir = "/tmp/sweep";
  const StudyPlan plan = sweep_plan(o);
  ASSERT_EQ(plan.stages.size(), 5u);  // train φ∞, task energy, train φ_e0, evaluate, report
  EXPECT_EQ(plan.stages[2].tasks.size(), 6u);
  EXPECT_EQ(plan.stages[3].tasks.size(), 8u);  // 2 φ∞ + 6 φ_e0
  const auto& args = plan.stages[2].tasks[1].args;  // seed 0, scale 1
  const auto at = std::find(args.begin(), args.end(), "--tank-init-scale");
  ASSERT_NE(at, args.end());
  EXPECT_EQ(*(at + 1), "1");
  const auto from = std::find(args.begin(), args.end(), "--tank-init-from");
  ASSERT_NE(from, args.end());
  EXPECT_EQ(*(from + 1), "/tmp/sweep/task_energy/phi_inf/base/seed_0");
  EXPECT_EQ(plan.stages[2].tasks[1].output, fs::path("/tmp/sweep/train/phi_e0/base/scale_1/seed_0"));
}

}  // namespace
}  // namespace etank::experiments
