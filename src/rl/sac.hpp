#pragma once
// Soft Actor-Critic (Haarnoja et al. 2018, "SAC and applications"), one gradient step at a time, in the
// order Stable-Baselines3 uses: entropy coefficient, critic, actor, then the soft target update.
//
//   α = exp(log α)          L_α = −mean(log α · (log π(ã|s) + H̄))          H̄ = −dim A by default
//   y = r + γ (1 − terminated) (min_k Q̄_k(s', a') − α log π(a'|s')),  a' ~ π(·|s')
//   L_Q = ½ Σ_k mean (Q_k(s, a) − y)²
//   L_π = mean(α log π(ã|s) − min_k Q_k(s, ã)),  ã ~ π(·|s), Q after this step's critic update
//   every target_update_period steps: Q̄ ← (1 − τ) Q̄ + τ Q
//
// Only `terminated` stops bootstrapping: a time-limit truncation keeps the (1 − terminated) = 1 factor.
// Autograd computes the gradients; the learner only avoids work it does not need: the target is computed
// under NoGradGuard, both critics run as one batched GEMM per layer (TwinCritic), and the critic's
// parameters are frozen (requires_grad off) while the actor loss is back-propagated, so no critic weight
// gradients are computed there. sac_reference.hpp is the same step as a plain libtorch loop.
#include <torch/torch.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rl/learner.hpp"
#include "rl/networks.hpp"

namespace etank::rl {

struct SacSettings {
  ActorShape actor;
  std::vector<std::int64_t> critic_hidden = {256, 256};
  double gamma = 0.99;
  double tau = 0.005;
  int target_update_period = 1;
  double initial_alpha = 1.0;
  double target_entropy = 0.0;  // set to −dim A by the caller for the usual choice
  std::int64_t batch_size = 256;
};

// One training batch, written in place by the replay buffer's sampler.
struct SacBatch {
  torch::Tensor observations;   // [2B, O]: rows 0..B−1 = s, rows B..2B−1 = s'
  torch::Tensor actions;        // [B, A]
  torch::Tensor rewards;        // [B, 1]
  torch::Tensor continues;      // [B, 1]: 1 − terminated
};

// A batch of `batch_size` transitions, zeroed (continues = 1), sized for the observations and actions of
// `settings`: what both learners sample into.
SacBatch make_sac_batch(const SacSettings& settings);

// The reference learner: autograd computes every gradient.
class SacLearner final : public Learner {
 public:
  SacLearner(SacSettings settings, std::uint64_t seed);

  config::LearnerKind kind() const override { return config::LearnerKind::autograd; }
  BatchView batch() override;
  SacBatch& batch_tensors() { return batch_; }
  const SacBatch& batch_tensors() const { return batch_; }
  // One gradient step on batch(); draws the exploration noise from the learner's own generator.
  UpdateStats update(double actor_lr, double critic_lr) override;
  // The same with given standard-normal noise of shape noise_shape() (for tests and references): gSDE
  // [F, A] (one W for s and s'), Gaussian [2B, A] (rows for s, then s').
  UpdateStats update_with_noise(const torch::Tensor& unit_noise, double actor_lr, double critic_lr);
  std::vector<std::int64_t> noise_shape() const { return actor_->noise_shape(2 * settings_.batch_size); }

  Actor& actor() { return actor_; }
  const Actor& actor() const { return actor_; }
  const TwinCritic& critic() const { return critic_; }
  const TwinCritic& critic_target() const { return critic_target_; }
  const SacSettings& settings() const { return settings_; }
  double alpha() const override;
  const torch::Tensor& log_alpha() const { return log_alpha_; }
  std::int64_t updates() const override { return updates_; }

  void act(std::span<const float> observation, std::span<const float> noise, bool deterministic,
           std::span<float> action) override;
  void exploration_std(std::span<float> sigma) override;
  const ActorImpl& actor_module() override { return *actor_; }

  std::map<std::string, torch::Tensor> state() const override;
  void load_state(const std::map<std::string, torch::Tensor>& state) override;

 private:
  SacSettings settings_;
  at::Generator generator_;
  Actor actor_;
  TwinCritic critic_, critic_target_;
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_, alpha_optimizer_;
  SacBatch batch_;
  torch::Tensor noise_;
  std::int64_t updates_ = 0;
};

// y = r + γ · continues · (next_q − α · next_log_prob), all [B, 1]; continues = 1 − terminated.
torch::Tensor soft_bellman_target(const torch::Tensor& rewards, const torch::Tensor& continues,
                                  const torch::Tensor& next_q, const torch::Tensor& next_log_prob, double alpha,
                                  double gamma);

// The critic layer sizes {O + A, hidden..., 1}.
std::vector<std::int64_t> critic_sizes(const SacSettings& settings);

// Sets the learning rate of every parameter group.
void set_learning_rate(torch::optim::Adam& optimizer, double learning_rate);

}  // namespace etank::rl
