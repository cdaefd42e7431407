#pragma once
// The same SAC step as SacLearner written the plain libtorch way: torch::nn::Linear modules, autograd
// through everything, torch::optim::Adam — what a straightforward port of Stable-Baselines3 looks like.
// It exists to check SacLearner's hand-written gradients (tests/rl) and as the baseline of the update
// benchmark (bench/rl_bench.cpp). Not used in training.
#include <torch/torch.h>

#include "rl/sac.hpp"

namespace etank::rl {

class ReferenceSac {
 public:
  // Starts from a copy of the learner's current parameters (so one step of each can be compared).
  explicit ReferenceSac(const SacLearner& learner);

  UpdateStats update_with_noise(const SacBatch& batch, const torch::Tensor& unit_noise, double actor_lr,
                                double critic_lr);

  // Parameters in SacLearner's flat layout.
  torch::Tensor actor_parameters() const;
  torch::Tensor critic_parameters() const;
  torch::Tensor target_parameters() const;
  double log_alpha() const { return log_alpha_.item<double>(); }

 private:
  struct Sample {
    torch::Tensor action, log_prob;
  };
  Sample sample(const torch::Tensor& observations, const torch::Tensor& unit_noise, const torch::Tensor& matrix);
  static torch::Tensor q(torch::nn::Sequential& critic, const torch::Tensor& obs, const torch::Tensor& act);

  SacSettings settings_;
  torch::nn::Sequential trunk_;
  torch::nn::Linear mean_{nullptr}, log_std_head_{nullptr};
  torch::Tensor log_std_;
  torch::nn::Sequential q1_, q2_, q1_target_, q2_target_;
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_optimizer_, critic_optimizer_, alpha_optimizer_;
  std::int64_t updates_ = 0;
};

}  // namespace etank::rl
