// SAC really learns the paper's Pendulum, with the tank off and with Extended Termination — in CI.
//
// Budget: 15 000 env steps (6 epochs of 2500) with one gradient step per env step, [64, 64] networks,
// batch 128 — about 1.5 min per run on 2 cores. Table I's schedule (200 epochs, one update per 5 steps,
// τ = 0.003 every 5 steps) needs ~100× more; these overrides keep SAC + gSDE and change only its speed:
// τ = 0.01 every step, learning rates 1e-3, gSDE log σ initialised to −1 (more exploration early), raw
// rewards (they already lie in (0, 1]).
//
// Threshold: deterministic evaluation return ≥ 400 of 500 per 500-step episode, mean of 5 episodes. Hanging
// down scores ≈ 167 (r = 1/3 per step), spinning with constant torque ≈ 270; above 400 the rod must be
// swung up within ~2 s and held near the top (r ≈ 0.95) for the rest of the episode.
//
// Under sanitizers (ETANK_SANITIZED, ~7× slower) the budget is halved to 3 epochs and the bar is 250: the
// policy must pump energy into the swing, well above hanging (167). Measured with seed 0 in Release at 3
// epochs: 289 (tank off), 322 (Extended Termination).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "config/train_config.hpp"
#include "envs/registry.hpp"
#include "rl/sac_policy.hpp"
#include "rl/threads.hpp"
#include "rl/trainer.hpp"

namespace etank::rl {
namespace {
namespace fs = std::filesystem;

bool sanitized() { return std::getenv("ETANK_SANITIZED") != nullptr; }
const int kEpochs = sanitized() ? 3 : 6;
const double kThreshold = sanitized() ? 250.0 : 400.0;

config::TrainConfig learning_config(const std::vector<std::string>& extra) {
  std::vector<std::string> overrides{
      "sac.hidden_layers=[64,64]",      "sac.batch_size=128",
      "sac.lr_schedule=constant",       "sac.actor_lr=0.001",
      "sac.critic_lr=0.001",            "sac.tau=0.01",
      "sac.target_update_period=1",     "schedule.epochs=" + std::to_string(kEpochs),
      "schedule.steps_before_training=1000", "schedule.gradient_steps=2500",
      "normalization.rewards=false",    "exploration.action_noise_std=0",
      "exploration.log_std_init=-1",    "run.seed=0",
      "run.checkpoint_every_epochs=" + std::to_string(kEpochs)};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return config::load_train_config(std::string(ETANK_SOURCE_DIR) + "/configs/pendulum.yaml", overrides);
}

envs::EnvConfig env_config(const config::TrainConfig& c) {
  envs::EnvConfig e;
  e.name = c.env.name;
  e.tank_mode = envs::parse_tank_mode(c.tank.mode);
  e.tank.initial_energy_j = c.tank.initial_energy_j;
  e.tank.threshold_j = c.tank.threshold_j;
  return e;
}

double train_and_evaluate(const config::TrainConfig& config, const std::string& name, int* depletions) {
  set_math_threads(1);
  const fs::path dir = fs::temp_directory_path() / ("etank_learning_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "checkpoints");
  const envs::EnvConfig env = env_config(config);
  TrainOptions options;
  options.run_dir = dir;
  options.make_env = [env] { return envs::make_env(env); };
  train(config, options);

  auto eval_env = envs::make_env(env);
  auto policy = load_run_policy(dir, eval_env->spec(), 0);
  std::vector<double> observation, action(eval_env->spec().action_size);
  double total = 0.0;
  *depletions = 0;
  const int episodes = 5;
  for (int episode = 0; episode < episodes; ++episode) {
    const auto reset = eval_env->reset(1000 + episode);
    observation.assign(reset.observation.begin(), reset.observation.end());
    policy->reset(episode);
    for (int step = 0; step < 500; ++step) {
      policy->act(observation, action);
      const auto result = eval_env->step(action);
      total += result.reward;
      observation.assign(result.observation.begin(), result.observation.end());
      if (result.info.tank_depleted) ++*depletions;
      if (result.terminated || result.truncated) break;
    }
  }
  fs::remove_all(dir);
  std::printf("%s: mean deterministic return %.1f over %d episodes\n", name.c_str(), total / episodes, episodes);
  return total / episodes;
}

TEST(LearningTest, SwingsUpAndHoldsWithTheTankOff) {
  int depletions = 0;
  const double mean_return = train_and_evaluate(learning_config({}), "off", &depletions);
  EXPECT_GE(mean_return, kThreshold);
}

TEST(LearningTest, SwingsUpAndHoldsWithExtendedTermination) {
  // e0 = 100 J: generous against the ≈ 10–20 J a swing-up-and-hold spends, yet random early episodes can
  // deplete (and then terminate); the evaluation runs in the same Extended Termination environment.
  int depletions = 0;
  const double mean_return = train_and_evaluate(
      learning_config({"tank.mode=extended_termination", "tank.initial_energy_j=100"}), "et", &depletions);
  EXPECT_GE(mean_return, kThreshold);
  EXPECT_EQ(depletions, 0) << "the learned policy should fit well inside e0";
}

}  // namespace
}  // namespace etank::rl
