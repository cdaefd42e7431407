// Distribution maths, the SAC step's pieces, and gSDE's exploration schedule.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <random>

#include "rl/agent.hpp"
#include "rl/distributions.hpp"
#include "rl/sac.hpp"

namespace etank::rl {
namespace {

SacSettings tiny(bool gsde = true) {
  SacSettings s;
  s.actor.observation_size = 3;
  s.actor.action_size = 2;
  s.actor.hidden = {8, 6};
  s.actor.gsde = gsde;
  s.actor.log_std_init = -0.5;
  s.critic_hidden = {8, 6};
  s.batch_size = 16;
  s.tau = 0.1;
  s.target_entropy = -2.0;
  return s;
}

void fill(SacBatch& batch, std::uint64_t seed) {
  auto generator = at::make_generator<at::CPUGeneratorImpl>(seed);
  batch.observations.normal_(0.0, 1.0, generator);
  batch.actions.uniform_(-0.9, 0.9, generator);
  batch.rewards.uniform_(0.0, 1.0, generator);
  batch.continues.fill_(1.0f);
}

TEST(DistributionsTest, GsdeLogProbabilityMatchesAnIndependentComputation) {
  SacLearner learner(tiny(), 3);
  Actor& actor = learner.actor();
  const torch::Tensor obs = torch::randn({5, 3}, at::make_generator<at::CPUGeneratorImpl>(1));
  const torch::Tensor xi = torch::randn({6, 2}, at::make_generator<at::CPUGeneratorImpl>(2));
  torch::NoGradGuard no_grad;
  const ActorImpl::Sample sample = actor->sample(obs, xi);
  const torch::Tensor z = actor->features(obs).to(torch::kFloat64);
  const torch::Tensor mu = actor->mean(actor->features(obs)).to(torch::kFloat64);
  const torch::Tensor log_std = actor->log_std().to(torch::kFloat64);
  for (int row = 0; row < 5; ++row) {
    double expected = 0.0;
    for (int j = 0; j < 2; ++j) {
      double noise = 0.0, variance = 1e-6;
      for (int i = 0; i < 6; ++i) {
        const double sigma = std::exp(log_std[i][j].item<double>());
        noise += z[row][i].item<double>() * sigma * xi[i][j].item<double>();
        variance += std::pow(z[row][i].item<double>() * sigma, 2);
      }
      const double u = mu[row][j].item<double>() + noise, a = std::tanh(u);
      EXPECT_NEAR(sample.action[row][j].item<double>(), a, 1e-5);
      // log N(u; μ, √var) − log(1 − tanh²u + 1e-6)
      expected += -0.5 * std::log(2 * M_PI * variance) - noise * noise / (2 * variance) - std::log(1 - a * a + 1e-6);
    }
    EXPECT_NEAR(sample.log_prob[row].item<double>(), expected, 1e-4 * (1 + std::abs(expected))) << row;
  }
}

TEST(DistributionsTest, SquashCorrectionIsTheTanhJacobian) {
  // log π(a) = log p(u) − log |da/du|, da/du = 1 − tanh²(u): compare with a finite difference of tanh.
  for (double u : {-2.5, -0.7, 0.0, 0.3, 1.9}) {
    const double h = 1e-6, derivative = (std::tanh(u + h) - std::tanh(u - h)) / (2 * h);
    const torch::Tensor a = torch::tensor({{std::tanh(u)}}, torch::kFloat64);
    EXPECT_NEAR(squash_correction(a).item<double>(), -std::log(derivative + 1e-6), 1e-6) << u;
  }
}

TEST(DistributionsTest, ExplnStdIsContinuousAndGrowsSlowly) {
  const torch::Tensor x = torch::tensor({-1.0, 0.0, 1e-7, 1.0, 10.0}, torch::kFloat64);
  const torch::Tensor s = gsde_std_from(x, true);
  EXPECT_NEAR(s[0].item<double>(), std::exp(-1.0), 1e-12);
  EXPECT_NEAR(s[1].item<double>(), 1.0, 1e-12);
  EXPECT_NEAR(s[2].item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(s[3].item<double>(), std::log1p(1.0) + 1.0, 1e-12);
  EXPECT_NEAR(s[4].item<double>(), std::log1p(10.0) + 1.0, 1e-12);
}

TEST(SacStepTest, TerminatedStopsBootstrappingTruncatedDoesNot) {
  const torch::Tensor rewards = torch::tensor({{0.5}, {0.5}});
  const torch::Tensor continues = torch::tensor({{0.0}, {1.0}});  // row 0 terminated, row 1 truncated/ongoing
  const torch::Tensor next_q = torch::tensor({{10.0}, {10.0}});
  const torch::Tensor next_log_prob = torch::tensor({{-1.0}, {-1.0}});
  const torch::Tensor y = soft_bellman_target(rewards, continues, next_q, next_log_prob, 0.2, 0.9);
  EXPECT_NEAR(y[0][0].item<double>(), 0.5, 1e-6);
  EXPECT_NEAR(y[1][0].item<double>(), 0.5 + 0.9 * (10.0 + 0.2), 1e-5);
}

TEST(SacStepTest, EntropyCoefficientMovesTowardsTheTargetEntropy) {
  // Entropy far below the target → α must grow; far above → α must shrink.
  for (const double target_entropy : {50.0, -50.0}) {
    SacSettings settings = tiny();
    settings.target_entropy = target_entropy;
    SacLearner learner(settings, 5);
    fill(learner.batch_tensors(), 9);
    const double before = learner.log_alpha().item<double>();
    learner.update(1e-2, 1e-3);
    const double after = learner.log_alpha().item<double>();
    if (target_entropy > 0) EXPECT_GT(after, before);
    else EXPECT_LT(after, before);
  }
}

TEST(SacStepTest, SoftUpdateEveryPeriodWithCoefficientTau) {
  SacSettings settings = tiny();
  settings.target_update_period = 3;
  SacLearner learner(settings, 8);
  auto flat = [](const std::vector<torch::Tensor>& ps) {
    std::vector<torch::Tensor> parts;
    for (const auto& p : ps) parts.push_back(p.detach().reshape(-1).clone());
    return torch::cat(parts);
  };
  const torch::Tensor initial_target = flat(learner.critic_target()->parameters());
  for (int step = 1; step <= 3; ++step) {
    fill(learner.batch_tensors(), 20 + step);
    learner.update(1e-3, 1e-2);
    const torch::Tensor target = flat(learner.critic_target()->parameters());
    if (step < 3) {
      EXPECT_TRUE(torch::equal(target, initial_target)) << step;
    } else {
      const torch::Tensor expected = (1 - settings.tau) * initial_target + settings.tau * flat(learner.critic()->parameters());
      EXPECT_LT((target - expected).abs().max().item<double>(), 1e-6);
      EXPECT_GT((target - initial_target).abs().max().item<double>(), 1e-6);
    }
  }
}

TEST(ExplorationTest, GsdeNoiseChangesOnlyAtEpisodeStarts) {
  config::TrainConfig config;
  config.sac.hidden_layers = {16, 16};
  config.exploration.log_std_init = 0.0;  // noise large enough to see
  config.normalization.observations = false;
  SacAgent agent(config, 3, 1, 4);
  std::mt19937_64 rng(1);
  const std::vector<double> obs{0.3, -0.2, 0.9};
  std::vector<double> first(1), again(1), deterministic(1), after_reset(1);
  agent.reset_exploration(rng);
  agent.act(obs, first, false, rng);
  for (int i = 0; i < 5; ++i) {
    agent.act(obs, again, false, rng);
    EXPECT_EQ(again[0], first[0]) << "the exploration matrix changed within an episode";
  }
  agent.act(obs, deterministic, true, rng);
  EXPECT_NE(first[0], deterministic[0]);
  agent.reset_exploration(rng);
  agent.act(obs, after_reset, false, rng);
  EXPECT_NE(after_reset[0], first[0]) << "a new episode must draw a new exploration matrix";
  EXPECT_EQ(agent.exploration_resets(), 2);
}

}  // namespace
}  // namespace etank::rl
