#include "rl/distributions.hpp"

#include <torch/torch.h>

namespace etank::rl {

torch::Tensor gsde_std_from(const torch::Tensor& log_std, bool use_expln) {
  if (!use_expln) return torch::exp(log_std);
  // Both branches are evaluated; clamp keeps the unused one finite (and its gradient zero).
  return torch::where(log_std <= 0, torch::exp(log_std.clamp_max(0)), torch::log1p(log_std.clamp_min(0)) + 1.0);
}

torch::Tensor squash_correction(const torch::Tensor& squashed_action) {
  return -torch::log(1.0 - squashed_action.square() + kSquashEpsilon).sum(1);
}

torch::Tensor gsde_log_prob(const torch::Tensor& noise, const torch::Tensor& features, const torch::Tensor& std) {
  const torch::Tensor variance = features.square().mm(std.square()) + kGsdeVarianceEpsilon;
  return (-noise.square() / (2.0 * variance) - 0.5 * torch::log(variance) - kHalfLog2Pi).sum(1);
}

torch::Tensor diagonal_gaussian_log_prob(const torch::Tensor& unit_noise, const torch::Tensor& log_std) {
  return (-0.5 * unit_noise.square() - log_std - kHalfLog2Pi).sum(1);
}

}  // namespace etank::rl
