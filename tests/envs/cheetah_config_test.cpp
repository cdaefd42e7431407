// configs/cheetah.yaml holds what its comments cite: SB3's SAC defaults with rl-baselines3-zoo's HalfCheetah
// entry and the zoo's evaluation, on the task's 1000-step episodes; and its environment is the Cheetah's.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config/train_config.hpp"
#include "stack/registry.hpp"
#include "support/test_paths.hpp"

namespace etank {
namespace {

const std::string kCheetah = std::string(etank::test::source_dir()) + "/configs/cheetah.yaml";

TEST(CheetahPreset, HoldsSb3sSacDefaultsAndTheZoosHalfCheetahEntry) {
  using namespace config;
  const TrainConfig c = load_train_config(kCheetah);
  EXPECT_EQ(c.env.name, "cheetah");
  EXPECT_EQ(c.tank.mode, core::TankMode::off);
  EXPECT_DOUBLE_EQ(c.env.passivity_tolerance_j, 1e-4);
  EXPECT_DOUBLE_EQ(c.sac.actor_lr, 3e-4);
  EXPECT_DOUBLE_EQ(c.sac.critic_lr, 3e-4);
  EXPECT_EQ(c.sac.lr_schedule, LrSchedule::constant);
  EXPECT_DOUBLE_EQ(c.sac.gamma, 0.99);
  EXPECT_DOUBLE_EQ(c.sac.tau, 0.005);
  EXPECT_EQ(c.sac.target_update_period, 1);
  EXPECT_EQ(c.sac.batch_size, 256);
  EXPECT_EQ(c.sac.buffer_capacity, 1'000'000);
  EXPECT_EQ(c.sac.hidden_layers, (std::vector<int>{256, 256}));
  EXPECT_DOUBLE_EQ(c.sac.initial_alpha, 1.0);
  EXPECT_TRUE(c.sac.target_entropy_auto);
  EXPECT_EQ(c.schedule.loop, TrainingLoop::sb3);
  EXPECT_EQ(c.schedule.training_episode_steps, 1000);
  EXPECT_EQ(c.schedule.learning_starts, 10'000);
  EXPECT_EQ(c.schedule.train_freq, 1);
  EXPECT_EQ(c.schedule.gradient_steps, 1);
  EXPECT_EQ(c.total_env_steps(), 1'000'000);
  EXPECT_EQ(c.evaluation.every_episodes, 25);  // the zoo's --eval-freq 25000 steps
  EXPECT_EQ(c.evaluation.episodes, 5);
  EXPECT_EQ(c.evaluation.episode_steps, 1000);
  EXPECT_EQ(c.exploration.mode, ExplorationMode::gaussian);
  EXPECT_EQ(c.exploration.warmup, Warmup::random);
  EXPECT_DOUBLE_EQ(c.exploration.action_noise_std, 0.0);
  EXPECT_FALSE(c.normalization.observations);
  EXPECT_FALSE(c.normalization.rewards);
}

TEST(CheetahPreset, ItsEnvironmentIsTheCheetahWithItsEpisodes) {
  const config::TrainConfig c = config::load_train_config(kCheetah);
  const auto env = stack::make_env(stack::env_config_of(c, c.schedule.training_episode_steps));
  EXPECT_EQ(env->spec().name, "cheetah");
  EXPECT_EQ(env->spec().max_episode_steps, 1000);
  EXPECT_EQ(env->spec().observation_size, 17u);
}

}  // namespace
}  // namespace etank
