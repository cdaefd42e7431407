// SacLearner's shortcuts (both critics in one batched module, frozen critic parameters in the actor loss,
// no graph for the target) must not change the maths: from identical parameters, batch and noise, a few
// gradient steps of SacLearner and of ReferenceSac (a plain libtorch loop in SB3's style) must agree.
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

double max_difference(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).abs().max().item<double>());
  return worst;
}

double critic_difference(const SacLearner& learner, const ReferenceSac& reference, bool target) {
  const TwinCritic& twin = target ? learner.critic_target() : learner.critic();
  double worst = 0.0;
  for (int k = 0; k < 2; ++k)
    for (std::size_t l = 0; l < twin->layers(); ++l) {
      worst = std::max(worst, (twin->weight(l)[k] - reference.critic_weight(k, l, target)).abs().max().item<double>());
      worst = std::max(worst, (twin->bias(l)[k][0] - reference.critic_bias(k, l, target)).abs().max().item<double>());
    }
  return worst;
}

TEST_P(SacReferenceTest, ShortcutsDoNotChangeTheMaths) {
  const Variant variant = GetParam();
  SacLearner learner(small_settings(variant), 42);
  ReferenceSac reference(learner);
  ASSERT_EQ(max_difference(learner.actor()->parameters(), reference.actor()->parameters()), 0.0);
  ASSERT_EQ(critic_difference(learner, reference, false), 0.0);
  auto noise_generator = at::make_generator<at::CPUGeneratorImpl>(7);
  for (int step = 0; step < 4; ++step) {
    fill_batch(learner.batch_tensors(), 100 + step);
    const torch::Tensor noise = torch::randn(learner.noise_shape(), noise_generator);
    const UpdateStats ours = learner.update_with_noise(noise, 1e-3, 2e-3);
    const UpdateStats theirs = reference.update_with_noise(learner.batch_tensors(), noise, 1e-3, 2e-3);
    EXPECT_NEAR(ours.critic_loss, theirs.critic_loss, 1e-4 * (1 + std::abs(theirs.critic_loss))) << step;
    EXPECT_NEAR(ours.actor_loss, theirs.actor_loss, 1e-4 * (1 + std::abs(theirs.actor_loss))) << step;
    EXPECT_NEAR(ours.alpha, theirs.alpha, 1e-6) << step;
    EXPECT_NEAR(ours.entropy, theirs.entropy, 1e-4 * (1 + std::abs(theirs.entropy))) << step;
    EXPECT_NEAR(learner.log_alpha().item<double>(), reference.log_alpha(), 1e-6) << step;
    EXPECT_LT(max_difference(learner.actor()->parameters(), reference.actor()->parameters()), 2e-5) << step;
    EXPECT_LT(critic_difference(learner, reference, false), 2e-5) << step;
    EXPECT_LT(critic_difference(learner, reference, true), 2e-5) << step;
  }
  // The steps moved the parameters: the comparison is not between two untouched copies.
  SacLearner fresh(small_settings(variant), 42);
  EXPECT_GT(max_difference(learner.actor()->parameters(), fresh.actor()->parameters()), 1e-4);
  EXPECT_GT(max_difference(learner.critic_target()->parameters(), fresh.critic_target()->parameters()), 1e-5);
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
