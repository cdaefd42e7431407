// The fused learner against the autograd one (the reference): from the same seed both start from the same
// parameters and draw the same noise; fed the same batches they must take the same steps, for many steps; they
// must read each other's checkpoints; and they must act alike at batch 1.
//
// Tolerance. Both compute the same float32 expressions, but not with the same roundings: the fused learner
// sums the products in other orders (one GEMM for layer 0 of both critics, one 2B-row pass of the actor,
// bias gradients as row loops) and evaluates tanh/log/exp with libm instead of ATen's vector kernels. One
// step therefore differs by a few float32 ulps of the values involved (~1e-7 relative); a wrong term of the
// maths (a missing gradient path, a factor of 2, the wrong critic, the wrong order) changes a step by a
// sizeable fraction of the step itself, Adam's ~lr = 1e-3 per parameter. Over many steps rounding
// differences grow (Adam normalises each gradient, so a parameter whose gradient is near zero can take a
// step of a different sign): the test measures that growth instead of guessing it. It runs the autograd
// learner a second time with its initial parameters moved by one float32 ulp, and requires the fused learner
// to stay within kSensitivityFactor× that distance (plus an absolute floor of a few ulps of the values, for
// the steps where the ulp-moved run happens to agree closely). A correct fused learner is just another
// rounding of the same trajectory, as close to the reference as one ulp of perturbation puts it; a wrong one
// leaves it by orders of magnitude more within the first steps.
#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <tuple>
#include <string>

#include "io/error.hpp"
#include "rl/agent.hpp"
#include "rl/checkpoint.hpp"
#include "rl/flat_parameters.hpp"
#include "rl/fused_sac.hpp"
#include "rl/sac.hpp"

namespace etank::rl {
namespace {

struct Variant {
  std::string name;
  bool gsde, full_std, use_expln, learn_features;
  std::int64_t actions;
};
void PrintTo(const Variant& v, std::ostream* out) { *out << v.name; }

SacSettings settings_of(const Variant& v, std::vector<std::int64_t> hidden, std::int64_t batch) {
  SacSettings s;
  s.actor.observation_size = 3;
  s.actor.action_size = v.actions;
  s.actor.hidden = hidden;
  s.actor.gsde = v.gsde;
  s.actor.full_std = v.full_std;
  s.actor.use_expln = v.use_expln;
  s.actor.learn_features = v.learn_features;
  s.actor.log_std_init = v.use_expln ? 0.3 : -1.0;  // expln: exercise the x > 0 branch
  s.critic_hidden = hidden;
  s.gamma = 0.99;
  s.tau = 0.01;
  s.target_update_period = 2;
  s.initial_alpha = 0.5;
  s.target_entropy = -static_cast<double>(v.actions);
  s.batch_size = batch;
  return s;
}

void fill_batch(SacBatch& batch, std::uint64_t seed) {
  auto generator = at::make_generator<at::CPUGeneratorImpl>(seed);
  batch.observations.normal_(0.0, 1.0, generator);
  batch.actions.uniform_(-0.95, 0.95, generator);
  batch.rewards.uniform_(-1.0, 1.0, generator);
  batch.continues.bernoulli_(0.9, generator);  // some terminated transitions
}

void copy_batch(const SacBatch& from, SacBatch& to) {
  to.observations.copy_(from.observations);
  to.actions.copy_(from.actions);
  to.rewards.copy_(from.rewards);
  to.continues.copy_(from.continues);
}

// Largest |a − b| over the learners' parameters (actor, critic, target critic) and log α.
double parameter_distance(const std::map<std::string, torch::Tensor>& a, const std::map<std::string, torch::Tensor>& b) {
  double worst = 0.0;
  for (const auto& [name, tensor] : a) {
    if (name.rfind("actor.", 0) != 0 && name.rfind("critic", 0) != 0 && name != "log_alpha") continue;
    worst = std::max(worst, (tensor - b.at(name)).abs().max().item<double>());
  }
  return worst;
}

// Moves every floating parameter by one ulp towards +∞ (the perturbation that calibrates the tolerance).
void nudge_by_one_ulp(SacLearner& learner) {
  auto state = learner.state();
  for (auto& [name, tensor] : state)
    if (name.rfind("actor.", 0) == 0 || name.rfind("critic", 0) == 0)
      tensor = torch::nextafter(tensor, torch::full_like(tensor, INFINITY));
  learner.load_state(state);
}

class FusedLearnerTest : public ::testing::TestWithParam<Variant> {};

TEST_P(FusedLearnerTest, StartsFromTheAutogradLearnersParameters) {
  SacLearner reference(settings_of(GetParam(), {16, 12}, 8), 42);
  FusedSacLearner fused(settings_of(GetParam(), {16, 12}, 8), 42);
  const auto expected = reference.state(), actual = fused.state();
  ASSERT_EQ(expected.size(), actual.size());
  for (const auto& [name, tensor] : expected) {
    ASSERT_TRUE(actual.count(name)) << name;
    EXPECT_TRUE(torch::equal(tensor, actual.at(name))) << name;
  }
}

TEST_P(FusedLearnerTest, OneStepMatchesAutogradToRounding) {
  // From the same state, one step moves every parameter by ~lr = 1e-3; the two learners agree on it to a
  // few ulps of the parameters' size (|θ| < 1: ~1e-7). 2e-6 is 0.2 % of a step. Adam's first step is
  // lr · sign(g) whatever |g|, so this checks the signs and the order of the steps; a gradient off by a
  // factor shows in the steps after (the next test).
  SacLearner reference(settings_of(GetParam(), {16, 12}, 8), 42);
  FusedSacLearner fused(settings_of(GetParam(), {16, 12}, 8), 42);
  fill_batch(reference.batch_tensors(), 5);
  copy_batch(reference.batch_tensors(), fused.batch_tensors());
  const torch::Tensor noise = torch::randn(reference.noise_shape(), at::make_generator<at::CPUGeneratorImpl>(9));
  const UpdateStats ours = fused.update_with_noise(noise, 1e-3, 1e-3);
  const UpdateStats theirs = reference.update_with_noise(noise, 1e-3, 1e-3);
  EXPECT_NEAR(ours.critic_loss, theirs.critic_loss, 1e-5 * (1 + std::abs(theirs.critic_loss)));
  EXPECT_NEAR(ours.actor_loss, theirs.actor_loss, 1e-5 * (1 + std::abs(theirs.actor_loss)));
  EXPECT_NEAR(ours.entropy, theirs.entropy, 1e-5 * (1 + std::abs(theirs.entropy)));
  EXPECT_EQ(ours.alpha, theirs.alpha);
  EXPECT_LT(parameter_distance(fused.state(), reference.state()), 2e-6);
}

TEST_P(FusedLearnerTest, TracksAutogradFor200StepsAsCloselyAsRoundingAllows) {
  // Measured (Haswell and AVX-512 kernels): over 200 steps the fused learner stays within 0.9–6.1e-7 of the
  // reference, the ulp-moved reference within 0.6–6.8e-7: the same size. Allowed: 10× the ulp-moved
  // distance + 1e-6 (8 ulps of 1; parameters and log α are below 1 here).
  // The losses and the entropy are reported statistics (no step depends on them): sums over the batch of
  // networks whose thousands of parameters each differ by ~1e-7, so they differ by ~√P · 1e-7 ≈ 1e-6 of their
  // size (measured: up to 1.9e-6 · (1 + |L|)); allowed 2e-5 · (1 + |L|). A wrong loss is off by more than 1e-3.
  constexpr int kSteps = 200;
  constexpr double kSensitivityFactor = 10.0, kFloor = 1e-6, kStatisticTolerance = 2e-5;
  const SacSettings settings = settings_of(GetParam(), {32, 32}, 32);
  SacLearner reference(settings, 7), nudged(settings, 7);
  FusedSacLearner fused(settings, 7);
  nudge_by_one_ulp(nudged);
  auto noise_generator = at::make_generator<at::CPUGeneratorImpl>(11);
  double worst_ratio = 0.0, worst_distance = 0.0, worst_statistic = 0.0;
  for (int step = 0; step < kSteps; ++step) {
    fill_batch(reference.batch_tensors(), 1000 + step);
    copy_batch(reference.batch_tensors(), fused.batch_tensors());
    copy_batch(reference.batch_tensors(), nudged.batch_tensors());
    const torch::Tensor noise = torch::randn(reference.noise_shape(), noise_generator);
    const UpdateStats theirs = reference.update_with_noise(noise, 1e-3, 1e-3);
    const UpdateStats ours = fused.update_with_noise(noise, 1e-3, 1e-3);
    nudged.update_with_noise(noise, 1e-3, 1e-3);
    const auto reference_state = reference.state();
    const double distance = parameter_distance(fused.state(), reference_state);
    const double allowed = kSensitivityFactor * parameter_distance(nudged.state(), reference_state) + kFloor;
    worst_ratio = std::max(worst_ratio, distance / allowed);
    worst_distance = std::max(worst_distance, distance);
    ASSERT_LE(distance, allowed) << "step " << step;
    for (const auto& [what, a, b] : {std::tuple{"critic loss", ours.critic_loss, theirs.critic_loss},
                                     {"actor loss", ours.actor_loss, theirs.actor_loss},
                                     {"entropy", ours.entropy, theirs.entropy}}) {
      const double relative = std::abs(a - b) / (1 + std::abs(b));
      worst_statistic = std::max(worst_statistic, relative);
      ASSERT_LE(relative, kStatisticTolerance) << what << " at step " << step << ": " << a << " vs " << b;
    }
    // α = exp(log α) of the step's start: log α is one of the parameters compared above.
    ASSERT_NEAR(ours.alpha, theirs.alpha, 1e-6 * theirs.alpha) << "step " << step;
  }
  std::printf("%s: largest parameter distance %.2g (%.2f of the allowed), largest statistic difference %.2g\n",
              GetParam().name.c_str(), worst_distance, worst_ratio, worst_statistic);
  EXPECT_EQ(fused.updates(), kSteps);
}


// Both learners' states hold the same entries with the same values.
void expect_same_state(const std::map<std::string, torch::Tensor>& a, const std::map<std::string, torch::Tensor>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, tensor] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(torch::equal(tensor, b.at(name))) << name;
  }
}

// k steps of both learners on the same batches, each drawing its noise from its own generator.
template <class A, class B>
void step_both(A& a, B& b, int steps, std::uint64_t seed) {
  for (int step = 0; step < steps; ++step) {
    fill_batch(a.batch_tensors(), seed + step);
    copy_batch(a.batch_tensors(), b.batch_tensors());
    a.update(1e-3, 1e-3);
    b.update(1e-3, 1e-3);
  }
}

TEST(FusedCheckpointTest, EachLearnerContinuesTheOthersState) {
  // A state written by one learner, read by the other, continues as if the first had gone on: same
  // parameters, Adam moments and steps, counters and generator (the noise of the next steps).
  const SacSettings settings = settings_of(Variant{"gsde", true, true, false, true, 1}, {16, 16}, 8);
  SacLearner autograd(settings, 3);
  FusedSacLearner fused(settings, 99);  // another seed: everything must come from the state
  step_both(autograd, fused, 4, 50);
  fused.load_state(autograd.state());
  expect_same_state(fused.state(), autograd.state());
  step_both(autograd, fused, 5, 60);
  EXPECT_LT(parameter_distance(fused.state(), autograd.state()), 2e-6);
  EXPECT_EQ(fused.updates(), 9);

  SacLearner resumed(settings, 123);
  resumed.load_state(fused.state());
  expect_same_state(resumed.state(), fused.state());
  step_both(fused, resumed, 5, 70);
  EXPECT_LT(parameter_distance(fused.state(), resumed.state()), 2e-6);
}

TEST(FusedCheckpointTest, AStateSavedBeforeTheFirstStepHasNoAdamEntriesInEither) {
  const SacSettings settings = settings_of(Variant{"gsde", true, true, false, true, 1}, {8}, 4);
  SacLearner autograd(settings, 3);
  FusedSacLearner fused(settings, 3);
  expect_same_state(fused.state(), autograd.state());
  fused.load_state(autograd.state());
  step_both(autograd, fused, 2, 5);
  EXPECT_LT(parameter_distance(fused.state(), autograd.state()), 2e-6);
}

TEST(FusedCheckpointTest, DisagreeingAdamStepCountsAreRefused) {
  const SacSettings settings = settings_of(Variant{"gsde", true, true, false, true, 1}, {8}, 4);
  SacLearner autograd(settings, 3);
  FusedSacLearner fused(settings, 3);
  step_both(autograd, fused, 1, 5);
  auto state = autograd.state();
  state["actor_adam.1.step"] = torch::tensor({7}, torch::kInt64);
  EXPECT_THROW(fused.load_state(state), UserError);
  state = autograd.state();
  state.erase("critic_adam.0.m");
  EXPECT_THROW(fused.load_state(state), UserError);
}

TEST(FusedCheckpointTest, ACheckpointDirectoryOfOneLearnerLoadsIntoTheOther) {
  const auto dir = std::filesystem::temp_directory_path() / ("etank_fused_checkpoint_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  config::TrainConfig config;
  config.sac.hidden_layers = {16, 16};
  config.sac.batch_size = 8;
  SacAgent trained(config, 3, 1, 4);
  for (int step = 0; step < 3; ++step) {
    const BatchView batch = trained.learner().batch();
    std::fill_n(batch.observations, 2 * 8 * 3, 0.1f * step);
    std::fill_n(batch.actions, 8, 0.2f);
    std::fill_n(batch.rewards, 8, 0.5f);
    trained.learner().update(1e-3, 1e-3);
  }
  save_checkpoint(dir, trained, nlohmann::json::object(), nullptr);
  config.sac.learner = config::LearnerKind::fused;
  SacAgent restored(config, 3, 1, 5);
  ASSERT_EQ(restored.learner().kind(), config::LearnerKind::fused);
  load_checkpoint(dir, restored, nullptr);
  expect_same_state(restored.learner().state(), trained.learner().state());
  std::filesystem::remove_all(dir);
}

TEST_P(FusedLearnerTest, ActsAsTheAutogradLearnerAtBatchOne) {
  // Same parameters, same input: the actions agree to a few ulps of tanh's output (|a| < 1).
  SacLearner reference(settings_of(GetParam(), {16, 12}, 8), 42);
  FusedSacLearner fused(settings_of(GetParam(), {16, 12}, 8), 42);
  step_both(reference, fused, 3, 7);  // move log σ and the weights off their initial values
  fused.load_state(reference.state());
  std::mt19937_64 rng(2);
  std::normal_distribution<float> normal;
  const auto actions = static_cast<std::size_t>(GetParam().actions);
  const std::size_t noise_size = GetParam().gsde ? 12 * actions : actions;
  std::vector<float> observation(3), noise(noise_size), ours(actions), theirs(actions);
  for (int trial = 0; trial < 20; ++trial) {
    for (float& x : observation) x = 2.0f * normal(rng);
    for (float& x : noise) x = normal(rng);
    const bool deterministic = trial % 3 == 0;
    reference.act(observation, noise, deterministic, theirs);
    fused.act(observation, noise, deterministic, ours);
    for (std::size_t j = 0; j < actions; ++j) EXPECT_NEAR(ours[j], theirs[j], 1e-6) << trial;
  }
  if (GetParam().gsde) {
    std::vector<float> sigma_ours(noise_size), sigma_theirs(noise_size);
    reference.exploration_std(sigma_theirs);
    fused.exploration_std(sigma_ours);
    for (std::size_t i = 0; i < noise_size; ++i) EXPECT_NEAR(sigma_ours[i], sigma_theirs[i], 1e-6 * sigma_theirs[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(Distributions, FusedLearnerTest,
                         ::testing::Values(Variant{"gsde_full_std", true, true, false, true, 1},
                                           Variant{"gsde_two_actions", true, true, false, true, 2},
                                           Variant{"gsde_shared_std", true, false, false, true, 2},
                                           Variant{"gsde_expln", true, true, true, true, 2},
                                           Variant{"gsde_detached_features", true, true, false, false, 2},
                                           Variant{"gaussian", false, true, false, true, 2}),
                         [](const auto& info) { return info.param.name; });

// FlatAdam and SoftUpdate take their scalars as preallocated float tensors (no allocation per step, see
// ScalarOperand): the arithmetic must stay torch's, bit for bit, not merely close.
TEST(FlatAdam, StepsBitForBitAsTorchOptimAdam) {
  auto generator = at::make_generator<at::CPUGeneratorImpl>(11);
  torch::Tensor theirs = torch::randn({1000}, generator).set_requires_grad(true);
  torch::Tensor ours = theirs.detach().clone();
  torch::optim::Adam adam({theirs}, torch::optim::AdamOptions(3e-4));
  FlatAdam flat(ours.numel());
  for (int step = 0; step < 5; ++step) {
    const torch::Tensor gradient = torch::randn({1000}, generator) * (step + 1);
    theirs.mutable_grad() = gradient.clone();
    adam.step();
    flat.step(ours, gradient, 3e-4);
    ASSERT_TRUE(torch::equal(ours, theirs.detach())) << "step " << step << ": max difference "
                                                     << (ours - theirs.detach()).abs().max().item<double>();
  }
  EXPECT_FALSE(torch::equal(ours, theirs.detach() + 1e-3f)) << "the comparison can fail";
}

TEST(SoftUpdate, IsThePerTensorPolyakUpdateBitForBit) {
  auto generator = at::make_generator<at::CPUGeneratorImpl>(12);
  const torch::Tensor online = torch::randn({777}, generator);
  torch::Tensor ours = torch::randn({777}, generator), theirs = ours.clone();
  const SoftUpdate soft_update(0.005);
  for (int step = 0; step < 3; ++step) {
    soft_update(ours, online);
    theirs.mul_(1.0 - 0.005).add_(online, 0.005);
    ASSERT_TRUE(torch::equal(ours, theirs)) << "step " << step;
  }
}

}  // namespace
}  // namespace etank::rl
