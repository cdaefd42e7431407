#include "rl/adam.hpp"

#include <torch/torch.h>

#include <cmath>

namespace etank::rl {

AdamState AdamState::like(const torch::Tensor& params) {
  AdamState state;
  state.exp_avg = torch::zeros_like(params);
  state.exp_avg_sq = torch::zeros_like(params);
  state.denom = torch::zeros_like(params);
  return state;
}

void adam_step(torch::Tensor& params, const torch::Tensor& grads, AdamState& state, double learning_rate) {
  state.step += 1;
  const double bias_correction1 = 1.0 - std::pow(state.beta1, static_cast<double>(state.step));
  const double bias_correction2 = 1.0 - std::pow(state.beta2, static_cast<double>(state.step));
  state.exp_avg.mul_(state.beta1).add_(grads, 1.0 - state.beta1);
  state.exp_avg_sq.mul_(state.beta2).addcmul_(grads, grads, 1.0 - state.beta2);
  at::sqrt_out(state.denom, state.exp_avg_sq);
  state.denom.div_(std::sqrt(bias_correction2)).add_(state.eps);
  params.addcdiv_(state.exp_avg, state.denom, -learning_rate / bias_correction1);
}

}  // namespace etank::rl
