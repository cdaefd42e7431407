// SAC really learns the paper's Pendulum, with the tank off and with Extended Termination — in CI.
//
// Robust to the floating-point path. The rounding of the GEMM kernel (OpenBLAS picks Haswell or an AVX-512
// kernel by machine and environment), the thread count and the compiler change the learning trajectory, so
// the outcome of one seed is not a property of the code: seed 0 with Extended Termination returned 365.5
// with the Haswell kernel and 435.6 with the AVX-512 one on the same machine. Each test therefore trains
// kSeeds.size() seeds and requires kRequiredSeeds of them to clear the bar: a learner that works clears it
// on most seeds whatever the kernel, one that does not swing up clears it on none.
//
// Budget per seed: kEpochs × 2500 env steps with one gradient step per env step, [64, 64] networks, batch
// 128. Table I's schedule needs ~30× more; these overrides keep SAC + gSDE and change only its speed:
// τ = 0.01 every step, learning rates 1e-3, gSDE log σ initialised to −1 (more exploration early), raw
// rewards (they already lie in (0, 1]).
//
// Bar: deterministic evaluation return ≥ kThreshold of 500 per 500-step episode, mean of 5 episodes. Hanging
// down scores ≈ 167 (r = 1/3 per step), spinning with constant torque ≈ 270; above 400 the rod must be
// swung up within ~2 s and held near the top (r ≈ 0.95) for the rest of the episode.
//
// Under sanitizers (ETANK_SANITIZED, ~7× slower) the budget is a third and the bar is 250: the policy must
// pump energy into the swing, well above hanging (167). The tank-off case is the release suite's alone there
// (its code paths are a subset of the Extended Termination case's).
//
// Per-seed returns on both kernels (the figures these constants were chosen from) are in the note of the
// commit that set them and in docs/results/learning-test.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "config/train_config.hpp"
#include "stack/registry.hpp"
#include "rl/sac_policy.hpp"
#include "runtime/blas.hpp"
#include "rl/trainer.hpp"
#include "support/test_paths.hpp"

namespace etank::rl {
namespace {
namespace fs = std::filesystem;

bool sanitized() { return std::getenv("ETANK_SANITIZED") != nullptr; }
const int kEpochs = sanitized() ? 3 : 10;
const double kThreshold = sanitized() ? 250.0 : 400.0;
constexpr std::array<std::uint64_t, 3> kSeeds = {0, 1, 2};
constexpr int kRequiredSeeds = 2;

config::TrainConfig learning_config(std::uint64_t seed, const std::vector<std::string>& extra) {
  std::vector<std::string> overrides{
      "sac.hidden_layers=[64,64]",      "sac.batch_size=128",
      "sac.lr_schedule=constant",       "sac.actor_lr=0.001",
      "sac.critic_lr=0.001",            "sac.tau=0.01",
      "sac.target_update_period=1",
      // kEpochs × 2500 env steps as 500-step episodes, one update per env step spread over each rollout,
      // a new gSDE matrix per episode, the last checkpoint as the policy (no periodic evaluation).
      "schedule.training_episodes=" + std::to_string(5 * kEpochs), "schedule.training_episode_steps=500",
      "schedule.learning_starts=1000",  "schedule.train_freq=500",
      "schedule.gradient_steps=500",    "schedule.update_order=interleaved",
      "exploration.sde_resample=episode", "evaluation.every_episodes=0",
      "evaluation.policy=last",         "normalization.rewards=false",
      "normalization.observation_clip=10", "exploration.action_noise_std=0",
      "exploration.log_std_init=-1",    "run.seed=" + std::to_string(seed),
      "run.checkpoint_every_epochs=" + std::to_string(5 * kEpochs)};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return config::load_train_config(std::string(etank::test::source_dir()) + "/configs/pendulum.yaml", overrides);
}

struct SeedOutcome {
  std::uint64_t seed = 0;
  double mean_return = 0.0;
  int depleted_steps = 0;
};

SeedOutcome train_and_evaluate(const config::TrainConfig& config, const std::string& name) {
  runtime::set_blas_threads(1);
  const fs::path dir = fs::temp_directory_path() /
                       ("etank_learning_" + name + "_" + std::to_string(config.run.seed) + "_" +
                        std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "checkpoints");
  TrainOptions options;
  options.run_dir = dir;
  options.make_env = [&config](int max_episode_steps) {
    return stack::make_env(stack::env_config_of(config, max_episode_steps));
  };
  train(config, options);

  auto eval_env = stack::make_env(stack::env_config_of(config, 500));
  auto policy = load_run_policy(dir, eval_env->spec(), 0);
  std::vector<double> observation, action(eval_env->spec().action_size);
  SeedOutcome outcome{config.run.seed, 0.0, 0};
  double total = 0.0;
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
      if (result.info.tank_depleted) ++outcome.depleted_steps;
      if (result.terminated || result.truncated) break;
    }
  }
  fs::remove_all(dir);
  outcome.mean_return = total / episodes;
  std::printf("%s seed %llu: mean deterministic return %.1f over %d episodes (%d depleted steps)\n", name.c_str(),
              static_cast<unsigned long long>(outcome.seed), outcome.mean_return, episodes, outcome.depleted_steps);
  std::fflush(stdout);
  return outcome;
}

std::vector<SeedOutcome> train_every_seed(const std::string& name, const std::vector<std::string>& extra) {
  std::vector<SeedOutcome> outcomes;
  for (std::uint64_t seed : kSeeds) outcomes.push_back(train_and_evaluate(learning_config(seed, extra), name));
  return outcomes;
}

int seeds_clearing_the_bar(const std::vector<SeedOutcome>& outcomes) {
  int count = 0;
  for (const SeedOutcome& outcome : outcomes) count += outcome.mean_return >= kThreshold ? 1 : 0;
  return count;
}

TEST(LearningTest, SwingsUpAndHoldsWithTheTankOff) {
  // Under sanitizers the Extended Termination case below runs the same (default, fused) learner and trainer
  // with the tank's gate and termination on top, so this case would add minutes of the suite's time and no
  // code path.
  if (sanitized()) GTEST_SKIP() << "the release suite's; under sanitizers its code paths run in the Extended "
                                   "Termination case";
  const auto outcomes = train_every_seed("off", {});
  EXPECT_GE(seeds_clearing_the_bar(outcomes), kRequiredSeeds)
      << "fewer than " << kRequiredSeeds << " of " << kSeeds.size() << " seeds reached " << kThreshold;
}

TEST(LearningTest, SwingsUpAndHoldsWithTheAutogradLearner) {
  // The default learner is the fused one; `sac.learner: autograd` is the reference it is held to: the same
  // maths rounded otherwise, so it must clear the same bar on as many seeds (its trajectories differ from the
  // fused learner's as a different kernel's would).
  const auto outcomes = train_every_seed("autograd", {"sac.learner=autograd"});
  EXPECT_GE(seeds_clearing_the_bar(outcomes), kRequiredSeeds)
      << "fewer than " << kRequiredSeeds << " of " << kSeeds.size() << " seeds reached " << kThreshold;
}

TEST(LearningTest, SwingsUpAndHoldsWithExtendedTermination) {
  // e0 = 100 J: generous against the ≈ 10–20 J a swing-up-and-hold spends, yet random early episodes can
  // deplete (and then terminate); the evaluation runs in the same Extended Termination environment.
  const auto outcomes = train_every_seed("et", {"tank.mode=extended_termination", "tank.initial_energy_j=100"});
  EXPECT_GE(seeds_clearing_the_bar(outcomes), kRequiredSeeds)
      << "fewer than " << kRequiredSeeds << " of " << kSeeds.size() << " seeds reached " << kThreshold;
  for (const SeedOutcome& outcome : outcomes) {
    if (outcome.mean_return >= kThreshold) {
      EXPECT_EQ(outcome.depleted_steps, 0) << "seed " << outcome.seed << ": a policy that swings up and holds "
                                           << "should fit well inside e0 = 100 J";
    }
  }
}

}  // namespace
}  // namespace etank::rl
