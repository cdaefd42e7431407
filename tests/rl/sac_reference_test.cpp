// SacLearner's hand-written gradients against autograd: from identical parameters, batch and noise, a few
// gradient steps of SacLearner and of ReferenceSac (nn::Linear + autograd + optim::Adam) must agree.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>

#include "rl/sac.hpp"
#include "rl/sac_reference.hpp"

namespace etank::rl {
namespace {

struct Variant {
  std::string name;
  bool gsde, full_std, use_expln, learn_features;
  std::int64_t actions;
};
void PrintTo(const Variant& v, std::ostream* out) { *out << v.name; }

class SacReferenceTest : public ::testing::TestWithParam<Variant> {};

SacSettings small_settings(const Variant& v) {
  SacSettings s;
  s.actor.observation_size = 3;
  s.actor.action_size = v.actions;
  s.actor.hidden = {16, 12};
  s.actor.gsde = v.gsde;
  s.actor.full_std = v.full_std;
  s.actor.use_expln = v.use_expln;
  s.actor.learn_features = v.learn_features;
  s.actor.log_std_init = v.use_expln ? 0.3 : -1.0;  // expln: exercise the x > 0 branch
  s.critic_hidden = {16, 12};
  s.gamma = 0.9;
  s.tau = 0.1;
  s.target_update_period = 2;
  s.initial_alpha = 0.5;
  s.target_entropy = -static_cast<double>(v.actions);
  s.batch_size = 8;
  return s;
}

void fill_batch(SacBatch& batch, std::uint64_t seed) {
  auto generator = at::make_generator<at::CPUGeneratorImpl>(seed);
  batch.observations.normal_(0.0, 1.0, generator);
  batch.actions.uniform_(-0.9, 0.9, generator);
  batch.rewards.uniform_(0.0, 1.0, generator);
  batch.continues.fill_(1.0f);
  batch.continues[3] = 0.0f;  // one terminated transition
}

TEST_P(SacReferenceTest, HandWrittenGradientsMatchAutograd) {
  const Variant variant = GetParam();
  SacLearner learner(small_settings(variant), 42);
  ReferenceSac reference(learner);
  ASSERT_TRUE(torch::equal(reference.actor_parameters(), learner.actor_parameters()));
  ASSERT_TRUE(torch::equal(reference.critic_parameters(), learner.critic_parameters()));
  auto noise_generator = at::make_generator<at::CPUGeneratorImpl>(7);
  for (int step = 0; step < 4; ++step) {
    fill_batch(learner.batch(), 100 + step);
    const torch::Tensor noise = torch::randn(learner.actor().noise_shape(16), noise_generator);
    const UpdateStats ours = learner.update_with_noise(noise, 1e-3, 2e-3);
    const UpdateStats theirs = reference.update_with_noise(learner.batch(), noise, 1e-3, 2e-3);
    EXPECT_NEAR(ours.critic_loss, theirs.critic_loss, 1e-4 * (1 + std::abs(theirs.critic_loss))) << step;
    EXPECT_NEAR(ours.actor_loss, theirs.actor_loss, 1e-4 * (1 + std::abs(theirs.actor_loss))) << step;
    EXPECT_NEAR(ours.alpha, theirs.alpha, 1e-6) << step;
    EXPECT_NEAR(ours.entropy, theirs.entropy, 1e-4 * (1 + std::abs(theirs.entropy))) << step;
    EXPECT_NEAR(learner.log_alpha().item<double>(), reference.log_alpha(), 1e-6) << step;
    EXPECT_LT((learner.actor_parameters() - reference.actor_parameters()).abs().max().item<double>(), 2e-5) << step;
    EXPECT_LT((learner.critic_parameters() - reference.critic_parameters()).abs().max().item<double>(), 2e-5) << step;
    EXPECT_LT((learner.target_parameters() - reference.target_parameters()).abs().max().item<double>(), 2e-5) << step;
  }
  // The steps moved the parameters: the comparison is not between two untouched copies.
  SacLearner fresh(small_settings(variant), 42);
  EXPECT_GT((learner.actor_parameters() - fresh.actor_parameters()).abs().max().item<double>(), 1e-4);
  EXPECT_GT((learner.target_parameters() - fresh.target_parameters()).abs().max().item<double>(), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Distributions, SacReferenceTest,
                         ::testing::Values(Variant{"gsde_full_std", true, true, false, true, 1},
                                           Variant{"gsde_two_actions", true, true, false, true, 2},
                                           Variant{"gsde_shared_std", true, false, false, true, 2},
                                           Variant{"gsde_expln", true, true, true, true, 2},
                                           Variant{"gsde_detached_features", true, true, false, false, 2},
                                           Variant{"gaussian", false, true, false, true, 2}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace etank::rl
