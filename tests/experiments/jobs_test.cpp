#include "experiments/jobs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/error.hpp"

namespace etank::experiments {
namespace {

namespace fs = std::filesystem;

class JobsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("etank_jobs_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Job shell(const std::string& name, const std::string& script) {
    return Job{name, {"/bin/sh", "-c", script}, dir_ / (name + ".log"), {}};
  }
  std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(JobsTest, ResultsComeBackInJobOrderWithExitCodesAndLogs) {
  const auto results = run_jobs({shell("ok", "echo hello; echo oops >&2"), shell("fails", "exit 3"),
                                 shell("killed", "kill -9 $$")},
                                2);
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].name, "ok");
  EXPECT_EQ(results[0].exit_code, 0);
  EXPECT_EQ(results[1].exit_code, 3);
  EXPECT_EQ(results[2].exit_code, 128 + 9);
  EXPECT_EQ(read(dir_ / "ok.log"), "hello\noops\n");
  EXPECT_EQ(log_tail(dir_ / "ok.log", 1), "oops");
}

TEST_F(JobsTest, NeverRunsMoreThanTheParallelLimit) {
  // Each job records entry and exit in a shared file; with one slot the records must alternate.
  const std::string trace = (dir_ / "trace").string();
  std::vector<Job> jobs;
  for (int i = 0; i < 4; ++i) {
    jobs.push_back(shell("j" + std::to_string(i), "echo in >> " + trace + "; sleep 0.05; echo out >> " + trace));
  }
  int finished = 0;
  run_jobs(jobs, 1, [&](const JobResult&) { ++finished; });
  EXPECT_EQ(finished, 4);
  EXPECT_EQ(read(trace), "in\nout\nin\nout\nin\nout\nin\nout\n");
}

TEST_F(JobsTest, ExtraEnvironmentReachesTheChild) {
  Job job = shell("env", "echo $ETANK_JOB_TEST_VALUE");
  job.extra_environment = {"ETANK_JOB_TEST_VALUE=42"};
  run_jobs({job}, 1);
  EXPECT_EQ(read(dir_ / "env.log"), "42\n");
}

TEST_F(JobsTest, MissingProgramIsReported) {
  EXPECT_THROW(run_jobs({Job{"ghost", {"/no/such/program"}, dir_ / "ghost.log", {}}}, 1), UserError);
}

TEST(CurrentExecutable, PointsAtThisTestBinary) {
  EXPECT_NE(current_executable().filename().string().find("jobs_test"), std::string::npos);
}

}  // namespace
}  // namespace etank::experiments
