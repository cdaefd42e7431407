// The training loop on a tiny analytic environment: determinism, resume, exploration schedule, outputs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "config/train_config.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"
#include "runtime/blas.hpp"
#include "rl/trainer.hpp"
#include "toy_env.hpp"

namespace etank::rl {
namespace {
namespace fs = std::filesystem;

class TrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    runtime::set_blas_threads(1);
    root_ = fs::temp_directory_path() / ("etank_trainer_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  TrainSummary run(const config::TrainConfig& config, const std::string& name, bool resume = false) {
    TrainOptions options;
    options.run_dir = root_ / name;
    fs::create_directories(options.run_dir / "checkpoints");
    options.resume = resume;
    options.make_env = [] { return std::make_unique<testing_support::ToyEnv>(); };
    return train(config, options);
  }
  io::CsvTable progress(const std::string& name) { return io::read_csv((root_ / name / "progress.csv").string()); }

  fs::path root_;
};

TEST_F(TrainerTest, SameSeedSameProgressWallClockAside) {
  run(testing_support::toy_train_config(3), "a");
  run(testing_support::toy_train_config(3), "b");
  const io::CsvTable a = progress("a"), b = progress("b");
  ASSERT_EQ(a.rows.size(), 3u);
  ASSERT_EQ(a.header, b.header);
  for (const char* column : {"epoch", "env_steps", "grad_steps", "epoch_return", "mean_episode_return", "episodes",
                             "epoch_energy_spent", "alpha", "actor_loss", "critic_loss", "eval_mean_return"}) {
    const std::size_t c = a.column(column);
    for (std::size_t r = 0; r < a.rows.size(); ++r) EXPECT_EQ(a.rows[r][c], b.rows[r][c]) << column << " row " << r;
  }
  config::TrainConfig other = testing_support::toy_train_config(3);
  other.run.seed = 4;
  run(other, "c");
  EXPECT_NE(progress("c").rows[2][a.column("critic_loss")], a.rows[2][a.column("critic_loss")]);
}

TEST_F(TrainerTest, ScheduleAndOutputs) {
  const TrainSummary summary = run(testing_support::toy_train_config(2), "s");
  const io::CsvTable table = progress("s");
  for (const char* column : {"epoch", "env_steps", "grad_steps", "wall_s", "epoch_return", "mean_episode_return",
                             "episodes", "epoch_energy_spent", "mean_episode_energy", "depletions", "alpha",
                             "actor_loss", "critic_loss", "steps_per_s"})
    EXPECT_NO_THROW(table.column(column)) << column;
  EXPECT_EQ(table.rows[0][table.column("env_steps")], "200");
  // Warm-up is env steps 1..99; from the 100th on, an update after every second env step (100 per 200):
  // after steps 100, 102, ..., 200 in epoch 1 (51), then 100 more in epoch 2.
  EXPECT_EQ(table.rows[0][table.column("grad_steps")], "51");
  EXPECT_EQ(table.rows[1][table.column("grad_steps")], "151");
  EXPECT_EQ(summary.grad_steps, 151);
  EXPECT_GT(std::stod(table.rows[1][table.column("epoch_energy_spent")]), 0.0);
  // gSDE draws one exploration matrix per episode, no more, no less.
  EXPECT_EQ(summary.exploration_resets, summary.episodes_started);
  EXPECT_GE(summary.episodes_started, 20);  // 400 steps of episodes of at most 20 steps
  for (const char* file : {"checkpoints/latest/manifest.json", "checkpoints/best/manifest.json", "policy.pt"})
    EXPECT_TRUE(fs::exists(root_ / "s" / file)) << file;
}

TEST_F(TrainerTest, ResumeContinuesTheEpochCount) {
  run(testing_support::toy_train_config(2), "r");
  const TrainSummary resumed = run(testing_support::toy_train_config(4), "r", /*resume=*/true);
  EXPECT_EQ(resumed.epochs_done, 4);
  EXPECT_EQ(resumed.env_steps, 800);
  EXPECT_EQ(resumed.grad_steps, 351);
  EXPECT_EQ(resumed.episodes_started, resumed.exploration_resets);
  const io::CsvTable table = progress("r");
  ASSERT_EQ(table.rows.size(), 4u);
  for (std::size_t r = 0; r < 4; ++r) EXPECT_EQ(table.rows[r][table.column("epoch")], std::to_string(r + 1));
  EXPECT_EQ(table.rows[3][table.column("env_steps")], "800");
}

TEST_F(TrainerTest, ResumeBeforeTheFirstCheckpointStartsOver) {
  const TrainSummary summary = run(testing_support::toy_train_config(2), "empty", /*resume=*/true);
  EXPECT_EQ(summary.epochs_done, 2);
  EXPECT_EQ(progress("empty").rows.size(), 2u);
}

TEST_F(TrainerTest, ResumeFromACorruptCheckpointIsAUserError) {
  run(testing_support::toy_train_config(1), "bad");
  fs::resize_file(root_ / "bad" / "checkpoints" / "latest" / "agent.json", 3);
  EXPECT_THROW(run(testing_support::toy_train_config(2), "bad", /*resume=*/true), UserError);
}

}  // namespace
}  // namespace etank::rl
