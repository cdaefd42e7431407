// Replaying a run's periodic evaluations from its kept checkpoints: the replay is the recorded evaluation bit
// for bit, and the authors' evaluation (its own normalisation statistics) differs only through normalisation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "io/error.hpp"
#include "rl/evaluation_replay.hpp"
#include "rl/trainer.hpp"
#include "runtime/blas.hpp"
#include "toy_env.hpp"

namespace etank::rl {
namespace {
namespace fs = std::filesystem;

class EvaluationReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    runtime::set_blas_threads(1);
    root_ = fs::temp_directory_path() / ("etank_replay_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path train_run(const std::string& name, bool normalize_observations) {
    config::TrainConfig config = testing_support::toy_train_config(4);
    config.run.keep_evaluated_checkpoints = true;
    config.normalization.observations = normalize_observations;
    TrainOptions options;
    options.run_dir = root_ / name;
    fs::create_directories(options.run_dir / "checkpoints");
    options.make_env = testing_support::make_toy_env;
    train(config, options);
    return options.run_dir;
  }

  fs::path root_;
};

TEST_F(EvaluationReplayTest, TheReplayIsTheRecordedEvaluationBitForBit) {
  const EvaluationReplay replay = replay_evaluations(train_run("normalized", true), testing_support::make_toy_env);
  ASSERT_EQ(replay.evaluations.size(), 4u);
  bool own_statistics_moved_a_score = false;
  for (std::size_t i = 0; i < replay.evaluations.size(); ++i) {
    const ReplayedEvaluation& e = replay.evaluations[i];
    EXPECT_EQ(e.epoch, static_cast<int>(i) + 1);
    EXPECT_EQ(e.replayed_return, e.recorded_return) << "epoch " << e.epoch;
    own_statistics_moved_a_score |= e.own_statistics_return != e.recorded_return;
  }
  EXPECT_TRUE(own_statistics_moved_a_score) << "statistics of the evaluations' own observations changed nothing";
  for (const ReplayedEvaluation& e : replay.evaluations) {
    EXPECT_LE(e.recorded_return, replay.evaluations[replay.best_recorded].recorded_return);
    EXPECT_LE(e.own_statistics_return, replay.evaluations[replay.best_own_statistics].own_statistics_return);
  }
}

TEST_F(EvaluationReplayTest, WithoutNormalisationOwnStatisticsChangeNothing) {
  const EvaluationReplay replay = replay_evaluations(train_run("raw", false), testing_support::make_toy_env);
  for (const ReplayedEvaluation& e : replay.evaluations) EXPECT_EQ(e.own_statistics_return, e.recorded_return);
  EXPECT_EQ(replay.best_own_statistics, replay.best_recorded);
}

TEST_F(EvaluationReplayTest, ARunWithoutKeptCheckpointsIsAUserError) {
  config::TrainConfig config = testing_support::toy_train_config(1);
  TrainOptions options;
  options.run_dir = root_ / "plain";
  fs::create_directories(options.run_dir / "checkpoints");
  options.make_env = testing_support::make_toy_env;
  train(config, options);
  try {
    replay_evaluations(options.run_dir, testing_support::make_toy_env);
    FAIL() << "replayed a run that kept no checkpoint";
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find("run.keep_evaluated_checkpoints: true"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace etank::rl
