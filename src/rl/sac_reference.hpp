#pragma once
// The same SAC step as SacLearner written the plain libtorch way: one torch::nn::Sequential per critic,
// autograd through everything (critic weight gradients included in the actor loss), torch::optim::Adam —
// what a straightforward port of Stable-Baselines3 looks like. It is the baseline of the update benchmark
// (bench/rl_bench.cpp) and the reference the learner's shortcuts are tested against. Not used in training.
#include <torch/torch.h>

#include "rl/sac.hpp"

namespace etank::rl {

class ReferenceSac {
 public:
  // Starts from a copy of the learner's current parameters (so one step of each can be compared).
  explicit ReferenceSac(const SacLearner& learner);

  UpdateStats update_with_noise(const SacBatch& batch, const torch::Tensor& unit_noise, double actor_lr,
                                double critic_lr);

  Actor& actor() { return actor_; }
  // Critic k (0 or 1) layer l weight as [in, out] and bias as [out], for comparison with TwinCritic.
  torch::Tensor critic_weight(int k, std::size_t layer, bool target) const;
  torch::Tensor critic_bias(int k, std::size_t layer, bool target) const;
  double log_alpha() const { return log_alpha_.item<double>(); }

 private:
  static torch::Tensor q(torch::nn::Sequential critic, const torch::Tensor& obs, const torch::Tensor& act);
  const torch::nn::Linear& linear(int k, std::size_t layer, bool target) const;

  SacSettings settings_;
  Actor actor_;
  torch::nn::Sequential q_[2], q_target_[2];
  std::vector<torch::nn::Linear> linears_[2], target_linears_[2];
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_, alpha_optimizer_;
  std::int64_t updates_ = 0;
};

}  // namespace etank::rl
