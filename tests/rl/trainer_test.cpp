// The training loop on a tiny analytic environment: determinism, resume, exploration schedule, outputs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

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
    options.make_env = testing_support::make_toy_env;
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
                             "epoch_energy_spent", "alpha", "actor_loss", "critic_loss", "eval_return"}) {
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
  for (const char* column : {"epoch", "env_steps", "grad_steps", "wall_s", "steps_per_s", "epoch_return",
                             "episodes", "mean_episode_return", "epoch_energy_spent", "mean_episode_energy",
                             "max_episode_energy", "depletions", "alpha", "actor_loss", "critic_loss", "eval_return"})
    EXPECT_NO_THROW(table.column(column)) << column;
  EXPECT_EQ(table.rows[0][table.column("env_steps")], "200");
  // SB3's schedule: rollouts of 20 steps, 10 updates after each once more than 100 steps are collected: after
  // the rollouts ending at 120, 140, ..., 200 in epoch 1 (5 × 10), then after all 10 rollouts of epoch 2.
  EXPECT_EQ(table.rows[0][table.column("grad_steps")], "50");
  EXPECT_EQ(table.rows[1][table.column("grad_steps")], "150");
  EXPECT_EQ(summary.grad_steps, 150);
  EXPECT_GT(std::stod(table.rows[1][table.column("epoch_energy_spent")]), 0.0);
  // gSDE draws one exploration matrix per rollout (SB3 resets its noise at every rollout start).
  EXPECT_EQ(summary.exploration_resets, 400 / 20);
  // Every epoch ends with an evaluation; the best one is kept beside the latest checkpoint.
  for (const auto& row : table.rows) EXPECT_FALSE(std::isnan(std::stod(row[table.column("eval_return")])));
  for (const char* file : {"checkpoints/latest/manifest.json", "checkpoints/best/manifest.json", "policy.pt",
                           "metadata.json", "config.yaml"})
    EXPECT_TRUE(fs::exists(root_ / "s" / file)) << file;
}

// run.energy_window_s: the toy spends 0.01·|a| J a step, so 5-step windows (0.1 s at 0.02 s) hold at most 0.05 J;
// a window longer than any episode holds a whole episode, at least the largest ê of those that ended.
TEST_F(TrainerTest, TheLargestWindowEnergyIsLoggedPerEpochWhenAWindowIsSet) {
  config::TrainConfig config = testing_support::toy_train_config(2);
  run(config, "off");
  const io::CsvTable off = progress("off");
  for (const auto& row : off.rows) {
    EXPECT_TRUE(std::isnan(std::stod(row[off.column("max_window_energy")])));
  }
  config.run.energy_window_s = 0.1;
  run(config, "short");
  const io::CsvTable short_windows = progress("short");
  for (const auto& row : short_windows.rows) {
    const double window_j = std::stod(row[short_windows.column("max_window_energy")]);
    EXPECT_GT(window_j, 0.0);
    EXPECT_LE(window_j, 0.05 + 1e-12);
  }
  config.run.energy_window_s = 1000.0;
  run(config, "long");
  const io::CsvTable long_windows = progress("long");
  bool longer_somewhere = false;  // the same seed, the same steps: only the window differs
  for (std::size_t r = 0; r < long_windows.rows.size(); ++r) {
    const double window_j = std::stod(long_windows.rows[r][long_windows.column("max_window_energy")]);
    const double episode_j = std::stod(long_windows.rows[r][long_windows.column("max_episode_energy")]);
    const double short_j = std::stod(short_windows.rows[r][short_windows.column("max_window_energy")]);
    if (!std::isnan(episode_j)) {
      EXPECT_GE(window_j, episode_j - 1e-12);
    }
    EXPECT_GE(window_j, short_j);
    longer_somewhere = longer_somewhere || window_j > short_j;
  }
  EXPECT_TRUE(longer_somewhere);
}

TEST_F(TrainerTest, ATankWithPortsLogsEachPortsEnergyPerEpoch) {
  TrainOptions options;
  options.run_dir = root_ / "ported";
  fs::create_directories(options.run_dir / "checkpoints");
  options.make_env = [](int steps) { return std::make_unique<testing_support::ToyEnv>(steps, /*ported=*/true); };
  train(testing_support::toy_train_config(2), options);
  const io::CsvTable table = progress("ported");
  ASSERT_EQ(table.header.size(), 20u);
  EXPECT_EQ(table.header[18], "epoch_energy_spent_push");
  EXPECT_EQ(table.header[19], "epoch_energy_spent_pull");
  ASSERT_EQ(table.rows.size(), 2u);
  for (const auto& row : table.rows) {
    const double push = std::stod(row[18]), pull = std::stod(row[19]);
    // Exploration moves both ways, so both ports spend; together they are the epoch's energy.
    EXPECT_GT(push, 0.0);
    EXPECT_GT(pull, 0.0);
    EXPECT_NEAR(push + pull, std::stod(row[table.column("epoch_energy_spent")]), 1e-12);
  }
  // The paper's single tank has no port columns.
  run(testing_support::toy_train_config(1), "plain");
  EXPECT_EQ(progress("plain").header.size(), 18u);
}

TEST_F(TrainerTest, InterleavedUpdatesSpreadOverTheRollout) {
  config::TrainConfig config = testing_support::toy_train_config(1);
  config.schedule.update_order = config::UpdateOrder::interleaved;
  config.schedule.train_freq = 20;
  config.schedule.gradient_steps = 10;  // one update after every second env step, from env step 100 on
  const TrainSummary summary = run(config, "i");
  // After env steps 100, 102, ..., 200: floor((k+1)·10/20) − floor(k·10/20) is 1 for odd k in each rollout.
  EXPECT_EQ(summary.grad_steps, 51);
}

TEST_F(TrainerTest, EpisodeResamplingDrawsOneExplorationMatrixPerEpisode) {
  config::TrainConfig config = testing_support::toy_train_config(1);
  config.exploration.sde_resample = config::SdeResample::episode;
  const TrainSummary summary = run(config, "e");
  EXPECT_EQ(summary.exploration_resets, summary.episodes_started);
  EXPECT_GE(summary.episodes_started, 1);
}

TEST_F(TrainerTest, TheBestCheckpointIsTheBestEvaluation) {
  config::TrainConfig config = testing_support::toy_train_config(4);
  run(config, "b");
  const io::CsvTable table = progress("b");
  double best = -1e300;
  int best_epoch = 0;
  for (const auto& row : table.rows) {
    const double score = std::stod(row[table.column("eval_return")]);
    if (score > best) {
      best = score;
      best_epoch = std::stoi(row[table.column("epoch")]);
    }
  }
  const auto agent = nlohmann::json::parse(std::ifstream(root_ / "b" / "checkpoints" / "best" / "agent.json"));
  EXPECT_EQ(agent["trainer"]["epoch"].get<int>(), best_epoch);
  EXPECT_DOUBLE_EQ(agent["trainer"]["best_score"].get<double>(), best);
}

TEST_F(TrainerTest, AnEnvironmentIgnoringTheEpisodeLengthIsAUserError) {
  TrainOptions options;
  options.run_dir = root_ / "ignored";
  fs::create_directories(options.run_dir / "checkpoints");
  options.make_env = [](int) { return std::make_unique<testing_support::ToyEnv>(20); };  // always 20 steps
  try {
    train(testing_support::toy_train_config(1), options);
    FAIL() << "an environment cutting episodes at 20 steps trained on a 200-step schedule";
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find("schedule.training_episode_steps = 200"), std::string::npos)
        << error.what();
  }
}

// Counts what a trainer does with its environments: the env step at which each training episode started, and
// how many evaluation episodes ran (evaluation environments are told apart by their episode length).
struct EnvLog {
  std::vector<long> training_episode_starts;
  int evaluation_episodes = 0;
};
class LoggingToyEnv final : public core::Env {
 public:
  LoggingToyEnv(int max_episode_steps, EnvLog& log, bool evaluation)
      : inner_(max_episode_steps), log_(log), evaluation_(evaluation) {}
  const core::EnvSpec& spec() const override { return inner_.spec(); }
  core::ResetResult reset(std::optional<std::uint64_t> seed) override {
    if (evaluation_) log_.evaluation_episodes += 1;
    else log_.training_episode_starts.push_back(steps_);
    return inner_.reset(seed);
  }
  core::StepResult step(std::span<const double> action) override {
    steps_ += 1;
    return inner_.step(action);
  }

 private:
  testing_support::ToyEnv inner_;
  EnvLog& log_;
  bool evaluation_;
  long steps_ = 0;
};

// rlkit's batch loop (robosuite-benchmark's Door run): learning_starts steps before epoch 1, then per epoch
// epoch_steps collected from a fresh episode, gradient_steps updates after each rollout, 5 evaluation episodes.
config::TrainConfig rlkit_config(int epochs) {
  config::TrainConfig config = testing_support::toy_train_config(epochs);
  config.schedule.loop = config::TrainingLoop::rlkit;
  config.schedule.training_episode_steps = 20;  // max_path_length
  config.schedule.epoch_steps = 100;            // num_expl_steps_per_train_loop
  config.schedule.learning_starts = 130;        // min_num_steps_before_training
  config.schedule.train_freq = 100;             // one train loop per epoch ...
  config.schedule.gradient_steps = 40;          // ... of num_trains_per_train_loop updates
  config.evaluation.episodes = 5;
  config.evaluation.episode_steps = 7;
  return config;
}

TEST_F(TrainerTest, RlkitLoopCollectsBeforeTheEpochsThenTrainsAfterEachEpochsCollection) {
  EnvLog log;
  TrainOptions options;
  options.run_dir = root_ / "rlkit";
  fs::create_directories(options.run_dir / "checkpoints");
  options.make_env = [&log](int steps) { return std::make_unique<LoggingToyEnv>(steps, log, steps == 7); };
  const TrainSummary summary = train(rlkit_config(3), options);
  const io::CsvTable table = progress("rlkit");
  ASSERT_EQ(table.rows.size(), 3u);
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_EQ(table.rows[r][table.column("env_steps")], std::to_string(130 + 100 * (r + 1))) << "row " << r;
    EXPECT_EQ(table.rows[r][table.column("grad_steps")], std::to_string(40 * (r + 1))) << "row " << r;
  }
  EXPECT_EQ(summary.grad_steps, 120);
  EXPECT_EQ(log.evaluation_episodes, 3 * 5);
  // A fresh episode where the warm-up ends and at every epoch's start, whatever the episode in progress did.
  for (long start : {0L, 130L, 230L, 330L})
    EXPECT_NE(std::find(log.training_episode_starts.begin(), log.training_episode_starts.end(), start),
              log.training_episode_starts.end())
        << "no episode started at env step " << start;
  for (std::size_t i = 1; i < log.training_episode_starts.size(); ++i)
    EXPECT_LE(log.training_episode_starts[i] - log.training_episode_starts[i - 1], 20) << "an episode over 20 steps";
  // Resuming continues the same loop: no second warm-up.
  const TrainSummary resumed = run(rlkit_config(4), "rlkit", /*resume=*/true);
  EXPECT_EQ(resumed.env_steps, 130 + 400);
  EXPECT_EQ(resumed.grad_steps, 160);
}

TEST_F(TrainerTest, EvaluatedCheckpointsAreKeptOnlyWhenAsked) {
  config::TrainConfig config = testing_support::toy_train_config(3);
  config.evaluation.every_episodes = 2;
  run(config, "plain");
  EXPECT_FALSE(fs::exists(root_ / "plain" / "checkpoints" / "evaluated"));
  config.run.keep_evaluated_checkpoints = true;
  config.schedule.training_episodes = 4;
  run(config, "kept");
  EXPECT_TRUE(fs::exists(root_ / "kept" / "checkpoints" / "evaluated" / "epoch_00002" / "manifest.json"));
  EXPECT_TRUE(fs::exists(root_ / "kept" / "checkpoints" / "evaluated" / "epoch_00004" / "manifest.json"));
  EXPECT_FALSE(fs::exists(root_ / "kept" / "checkpoints" / "evaluated" / "epoch_00003"));
  EXPECT_FALSE(fs::exists(root_ / "kept" / "checkpoints" / "evaluated" / "epoch_00002" / "buffer.bin"));
}

TEST_F(TrainerTest, ResumeContinuesTheEpochCount) {
  run(testing_support::toy_train_config(2), "r");
  const TrainSummary resumed = run(testing_support::toy_train_config(4), "r", /*resume=*/true);
  EXPECT_EQ(resumed.epochs_done, 4);
  EXPECT_EQ(resumed.env_steps, 800);
  EXPECT_EQ(resumed.grad_steps, 350);
  const io::CsvTable table = progress("r");
  ASSERT_EQ(table.rows.size(), 4u);
  for (std::size_t r = 0; r < 4; ++r) EXPECT_EQ(table.rows[r][table.column("epoch")], std::to_string(r + 1));
  EXPECT_EQ(table.rows[3][table.column("env_steps")], "800");
  const auto metadata = nlohmann::json::parse(std::ifstream(root_ / "r" / "metadata.json"));
  ASSERT_EQ(metadata["sessions"].size(), 2u);
  EXPECT_EQ(metadata["sessions"][1]["starting_epoch"], 2);
  EXPECT_FALSE(metadata["sessions"][1]["platform"]["blas"]["library"].get<std::string>().empty());
}

TEST_F(TrainerTest, ResumingACompleteRunChangesNothing) {
  run(testing_support::toy_train_config(2), "done");
  const auto before = fs::last_write_time(root_ / "done" / "progress.csv");
  const TrainSummary again = run(testing_support::toy_train_config(2), "done", /*resume=*/true);
  EXPECT_TRUE(again.already_complete);
  EXPECT_EQ(again.epochs_done, 2);
  EXPECT_EQ(fs::last_write_time(root_ / "done" / "progress.csv"), before);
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
