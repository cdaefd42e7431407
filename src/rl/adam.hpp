#pragma once
// Adam over one flat parameter tensor, step for step the formula of torch::optim::Adam (PyTorch 1.13,
// no weight decay, no amsgrad), so a learner using it can be checked against a plain libtorch loop.
#include <torch/types.h>

#include <cstdint>

namespace etank::rl {

struct AdamState {
  torch::Tensor exp_avg, exp_avg_sq, denom;  // same shape as the parameters
  std::int64_t step = 0;
  double beta1 = 0.9, beta2 = 0.999, eps = 1e-8;

  static AdamState like(const torch::Tensor& params);
};

void adam_step(torch::Tensor& params, const torch::Tensor& grads, AdamState& state, double learning_rate);

}  // namespace etank::rl
