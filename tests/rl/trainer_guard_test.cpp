// Numerical guards of the training loop: a NaN/Inf (or a value float32 cannot hold) in an observation, a
// reward, a loss or the learner's state stops training with the step and the quantity named, and the last
// good checkpoint stays loadable and untouched.
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "config/train_config.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"
#include "rl/agent.hpp"
#include "rl/checkpoint.hpp"
#include "runtime/blas.hpp"
#include "rl/trainer.hpp"
#include "toy_env.hpp"

namespace etank::rl {
namespace {
namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ToyEnv with one value replaced at its n-th step (counted over all episodes, 1-based); every_step poisons
// all steps from n on.
class PoisonedToyEnv final : public core::Env {
 public:
  enum class Where { observation, reward };
  PoisonedToyEnv(int max_episode_steps, std::int64_t poisoned_step, Where where, double poison, bool every_step = false)
      : inner_(max_episode_steps), poisoned_step_(poisoned_step), where_(where), poison_(poison), every_step_(every_step) {}
  const core::EnvSpec& spec() const override { return inner_.spec(); }
  core::ResetResult reset(std::optional<std::uint64_t> seed) override { return inner_.reset(seed); }
  core::StepResult step(std::span<const double> action) override {
    core::StepResult result = inner_.step(action);
    steps_ += 1;
    observation_ = result.observation[0];
    if (steps_ == poisoned_step_ || (every_step_ && steps_ >= poisoned_step_))
      (where_ == Where::observation ? observation_ : result.reward) = poison_;
    result.observation = std::span<const double>(&observation_, 1);
    return result;
  }

 private:
  testing_support::ToyEnv inner_;
  std::int64_t poisoned_step_;
  Where where_;
  double poison_;
  bool every_step_;
  std::int64_t steps_ = 0;
  double observation_ = 0.0;
};

// Without evaluation episodes: the poisoned environment is made for training only.
config::TrainConfig guard_config(int epochs) {
  config::TrainConfig c = testing_support::toy_train_config(epochs);
  c.evaluation.every_episodes = 0;
  c.evaluation.policy = config::RunPolicy::last;
  return c;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

class TrainerGuardTest : public ::testing::Test {
 protected:
  void SetUp() override {
    runtime::set_blas_threads(1);
    root_ = fs::temp_directory_path() / ("etank_trainer_guard_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "checkpoints");
  }
  void TearDown() override { fs::remove_all(root_); }

  // The UserError message of a run that must stop ("" if it finished).
  std::string stopped(const config::TrainConfig& config, std::function<std::unique_ptr<core::Env>(int)> make_env,
                      bool resume = false) {
    TrainOptions options;
    options.run_dir = root_;
    options.resume = resume;
    options.make_env = std::move(make_env);
    try {
      train(config, options);
    } catch (const UserError& error) {
      return error.what();
    }
    return "";
  }
  fs::path latest() const { return root_ / "checkpoints" / "latest"; }

  fs::path root_;
};

TEST_F(TrainerGuardTest, NanRewardStopsAtItsStepAndTheLastCheckpointSurvives) {
  const auto config = guard_config(3);
  const std::string message = stopped(config, [](int steps) {
    return std::make_unique<PoisonedToyEnv>(steps, 450, PoisonedToyEnv::Where::reward, kNaN);
  });
  EXPECT_NE(message.find("training stopped at epoch 3, env step 450: the environment's reward is nan"),
            std::string::npos) << message;
  EXPECT_NE(message.find("epoch 2) is unchanged"), std::string::npos) << message;
  // The checkpoint of epoch 2 loads and holds finite values; progress.csv has the two finished epochs.
  SacAgent agent(config, 1, 1, 0);
  const auto trainer_state = load_checkpoint(latest(), agent, nullptr);
  EXPECT_EQ(trainer_state.at("epoch").get<int>(), 2);
  for (const auto& [name, tensor] : agent.learner().state()) {
    if (tensor.is_floating_point()) {
      EXPECT_TRUE(torch::isfinite(tensor).all().item<bool>()) << name;
    }
  }
  EXPECT_EQ(io::read_csv((root_ / "progress.csv").string()).rows.size(), 2u);
  // Resuming with a healthy environment completes the run from there.
  const std::string manifest_before = read_bytes(latest() / "manifest.json");
  EXPECT_EQ(stopped(config, testing_support::make_toy_env, /*resume=*/true), "");
  EXPECT_EQ(io::read_csv((root_ / "progress.csv").string()).rows.size(), 3u);
  EXPECT_NE(read_bytes(latest() / "manifest.json"), manifest_before);
}

TEST_F(TrainerGuardTest, AnObservationFloat32CannotHoldIsRefused) {
  // 1e39 is a finite double but infinite once stored in the float32 replay buffer.
  const std::string message = stopped(guard_config(1), [](int steps) {
    return std::make_unique<PoisonedToyEnv>(steps, 37, PoisonedToyEnv::Where::observation, 1e39);
  });
  EXPECT_NE(message.find("epoch 1, env step 37: the observation component 0 is 1e+39"), std::string::npos) << message;
  EXPECT_NE(message.find("no checkpoint had been written yet"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(latest()));
}

TEST_F(TrainerGuardTest, AnOverflowingCriticLossStopsAtTheFirstGradientStep) {
  // Rewards of 1e30 fit float32, their squared TD error does not: the critic loss is infinite.
  auto config = guard_config(2);
  config.normalization.rewards = false;
  const std::string message = stopped(config, [](int steps) {
    return std::make_unique<PoisonedToyEnv>(steps, 1, PoisonedToyEnv::Where::reward, 1e30, /*every_step=*/true);
  });
  EXPECT_NE(message.find("training stopped at epoch 1, gradient step 1: the critic loss is inf"), std::string::npos)
      << message;
  EXPECT_FALSE(fs::exists(latest()));
}

TEST_F(TrainerGuardTest, AHealthyRunPassesEveryGuard) {
  EXPECT_EQ(stopped(guard_config(2), testing_support::make_toy_env), "");
  EXPECT_TRUE(fs::exists(latest() / "manifest.json"));
}

TEST_F(TrainerGuardTest, ACheckpointWhoseTrainerSectionLacksKeysIsAUserError) {
  const auto config = guard_config(1);
  SacAgent agent(config, 1, 1, 0);
  save_checkpoint(latest(), agent, {{"epoch", 1}}, nullptr);  // no counters, no random states
  const std::string message = stopped(config, testing_support::make_toy_env, true);
  EXPECT_NE(message.find("the trainer section of agent.json is unusable"), std::string::npos) << message;
  EXPECT_NE(message.find("env_steps"), std::string::npos) << message;
}

TEST(LearnerStateTest, NonFiniteCheckpointEntriesAreRefusedByName) {
  const config::TrainConfig config = guard_config(1);
  SacAgent source(config, 1, 1, 0), target(config, 1, 1, 1);
  std::map<std::string, torch::Tensor> state = source.learner().state();
  ASSERT_TRUE(state.count("log_alpha"));
  state["log_alpha"] = torch::full_like(state["log_alpha"], kNaN);
  try {
    target.learner().load_state(state);
    ADD_FAILURE() << "a NaN log_alpha was accepted";
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find("entry 'log_alpha' holds non-finite values"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace etank::rl
