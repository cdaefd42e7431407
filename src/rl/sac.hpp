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
// Gradients are written out by hand (mlp.hpp, actor.hpp): no autograd graph, no critic weight gradients
// in the actor loss, nothing at all for the target. sac_reference.hpp is the same maths with autograd.
#include <torch/types.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "rl/actor.hpp"
#include "rl/adam.hpp"
#include "rl/mlp.hpp"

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

struct UpdateStats {
  double critic_loss = 0.0;
  double actor_loss = 0.0;
  double alpha = 0.0;    // the coefficient used in this step (before its own update)
  double entropy = 0.0;  // −mean log π(ã|s)
};

// One training batch, written in place by the replay buffer's sampler.
struct SacBatch {
  torch::Tensor observations;   // [2B, O]: rows 0..B−1 = s, rows B..2B−1 = s'
  torch::Tensor actions;        // [B, A]
  torch::Tensor rewards;        // [B, 1]
  torch::Tensor continues;      // [B, 1]: 1 − terminated
};

class SacLearner {
 public:
  SacLearner(SacSettings settings, std::uint64_t seed);

  SacBatch& batch() { return batch_; }
  // One gradient step on batch(); draws the exploration noise from the learner's own generator.
  UpdateStats update(double actor_lr, double critic_lr);
  // The same with given standard-normal noise of shape actor().noise_shape(2B) (for tests and references).
  UpdateStats update_with_noise(const torch::Tensor& unit_noise, double actor_lr, double critic_lr);

  const SquashedActor& actor() const { return actor_; }
  const SacSettings& settings() const { return settings_; }
  double alpha() const;
  std::int64_t updates() const { return updates_; }

  // Flat parameter tensors (for the reference comparison, export and tests).
  const torch::Tensor& actor_parameters() const { return actor_params_; }
  const torch::Tensor& critic_parameters() const { return critic_params_; }
  const torch::Tensor& target_parameters() const { return target_params_; }
  const torch::Tensor& log_alpha() const { return log_alpha_; }

  // Everything a checkpoint needs to continue training exactly: parameters, targets, optimiser moments,
  // counters and the generator state. load_state throws UserError naming a missing or mis-shaped entry.
  std::map<std::string, torch::Tensor> state() const;
  void load_state(const std::map<std::string, torch::Tensor>& state);

 private:
  void copy_into_critic_input(torch::Tensor& input, const torch::Tensor& observations, const torch::Tensor& actions);

  SacSettings settings_;
  at::Generator generator_;
  torch::Tensor actor_params_, actor_grads_, critic_params_, critic_grads_, target_params_, target_grads_;
  torch::Tensor log_alpha_, log_alpha_grad_;
  SquashedActor actor_;
  Mlp critic1_, critic2_, target1_, target2_;
  AdamState actor_adam_, critic_adam_, alpha_adam_;
  SacBatch batch_;
  torch::Tensor replay_input_, target_input_, policy_input_, noise_;
  std::int64_t updates_ = 0;
};

// The critic layer sizes {O + A, hidden..., 1}.
std::vector<std::int64_t> critic_sizes(const SacSettings& settings);

}  // namespace etank::rl
