#include "rl/actor.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cassert>
#include <cmath>

#include "rl/distributions.hpp"

namespace etank::rl {
namespace {

std::vector<std::int64_t> trunk_sizes(const ActorShape& shape) {
  std::vector<std::int64_t> sizes{shape.observation_size};
  sizes.insert(sizes.end(), shape.hidden.begin(), shape.hidden.end());
  return sizes;
}

std::int64_t log_std_columns(const ActorShape& shape) { return shape.full_std ? shape.action_size : 1; }

std::int64_t head_count(const ActorShape& shape) {
  return Mlp::parameter_count({shape.hidden.back(), shape.action_size});
}

// −Σⱼ log(1 − aⱼ² + ε) per row.
torch::Tensor squash_correction(const torch::Tensor& action) {
  return -torch::log(1.0 - action * action + kSquashEpsilon).sum(1);
}

}  // namespace

std::int64_t SquashedActor::parameter_count(const ActorShape& shape) {
  const std::int64_t log_std = shape.gsde ? shape.hidden.back() * log_std_columns(shape) : head_count(shape);
  return Mlp::parameter_count(trunk_sizes(shape)) + head_count(shape) + log_std;
}

SquashedActor::SquashedActor(ActorShape shape, const torch::Tensor& params, const torch::Tensor& grads,
                             std::int64_t max_rows)
    : shape_(std::move(shape)),
      trunk_(trunk_sizes(shape_), /*relu_output=*/true, params, grads, 0, max_rows),
      mean_head_({feature_size(), shape_.action_size}, false, params, grads,
                 Mlp::parameter_count(trunk_sizes(shape_)), max_rows) {
  const std::int64_t offset = Mlp::parameter_count(trunk_sizes(shape_)) + head_count(shape_);
  if (shape_.gsde) {
    const std::int64_t count = feature_size() * log_std_columns(shape_);
    log_std_ = params.narrow(0, offset, count).view({feature_size(), log_std_columns(shape_)});
    grad_log_std_ = grads.narrow(0, offset, count).view({feature_size(), log_std_columns(shape_)});
  } else {
    log_std_head_.emplace(std::vector<std::int64_t>{feature_size(), shape_.action_size}, false, params, grads, offset,
                          max_rows);
  }
}

void SquashedActor::initialise(at::Generator& generator) {
  trunk_.initialise(generator);
  mean_head_.initialise(generator);
  if (shape_.gsde) log_std_.fill_(shape_.log_std_init);
  else log_std_head_->initialise(generator);
}

std::vector<std::int64_t> SquashedActor::noise_shape(std::int64_t rows) const {
  if (shape_.gsde) return {feature_size(), shape_.action_size};
  return {rows, shape_.action_size};
}

torch::Tensor SquashedActor::gsde_std(const torch::Tensor& x) const {
  if (!shape_.use_expln) return torch::exp(x);
  return torch::where(x <= 0, torch::exp(x), torch::log1p(x.clamp_min(0)) + 1.0);
}

torch::Tensor SquashedActor::gsde_std_derivative(const torch::Tensor& x) const {
  if (!shape_.use_expln) return torch::exp(x);
  return torch::where(x <= 0, torch::exp(x), 1.0 / (1.0 + x.clamp_min(0)));
}

SquashedActor::Sample SquashedActor::forward(const torch::Tensor& observations, const torch::Tensor& unit_noise) {
  z_ = trunk_.forward(observations);
  mean_raw_ = mean_head_.forward(z_);
  unit_noise_ = unit_noise;
  torch::Tensor pre_squash, gaussian_log_prob;
  if (shape_.gsde) {
    std_ = gsde_std(log_std_).expand({feature_size(), shape_.action_size});
    matrix_ = std_ * unit_noise;                                       // W ~ N(0, σ²)
    noise_ = z_.mm(matrix_);                                           // ε = z·W
    variance_ = (z_ * z_).mm(std_ * std_) + kGsdeVarianceEpsilon;      // Σᵢ zᵢ² σᵢⱼ² + 1e-6
    pre_squash = mean_raw_.clamp(-kGsdeMeanClip, kGsdeMeanClip) + noise_;
    gaussian_log_prob = (-(noise_ * noise_) / (2.0 * variance_) - 0.5 * torch::log(variance_)).sum(1);
  } else {
    log_std_raw_ = log_std_head_->forward(z_);
    const torch::Tensor log_std = log_std_raw_.clamp(kLogStdMin, kLogStdMax);
    std_ = torch::exp(log_std);
    noise_ = std_ * unit_noise;
    pre_squash = mean_raw_ + noise_;
    gaussian_log_prob = (-0.5 * unit_noise * unit_noise - log_std).sum(1);
  }
  action_ = torch::tanh(pre_squash);
  const torch::Tensor log_prob =
      gaussian_log_prob - static_cast<double>(shape_.action_size) * kHalfLog2Pi + squash_correction(action_);
  return {action_, log_prob};
}

void SquashedActor::backward(const torch::Tensor& grad_action, const torch::Tensor& grad_log_prob) {
  const std::int64_t rows = grad_action.size(0);
  const torch::Tensor a = action_.narrow(0, 0, rows);
  const torch::Tensor g_logp = grad_log_prob.view({rows, 1});
  // d/da of −log(1 − a² + ε) is 2a / (1 − a² + ε); then through tanh: du = da · (1 − a²).
  const torch::Tensor one_minus_a2 = 1.0 - a * a;
  const torch::Tensor g_u = (grad_action + g_logp * (2.0 * a / (one_minus_a2 + kSquashEpsilon))) * one_minus_a2;
  const torch::Tensor z = z_.narrow(0, 0, rows);
  const torch::Tensor mean_raw = mean_raw_.narrow(0, 0, rows);
  const torch::Tensor eps = noise_.narrow(0, 0, rows);
  torch::Tensor g_z;
  if (shape_.gsde) {
    const torch::Tensor var = variance_.narrow(0, 0, rows);
    // log N(u; μ, √var) depends on u − μ = ε and on var; u = μ + ε.
    const torch::Tensor g_eps = g_u - g_logp * eps / var;
    const torch::Tensor g_var = g_logp * ((eps * eps) / (2.0 * var * var) - 0.5 / var);
    const torch::Tensor g_mean_raw = g_u * (mean_raw.abs() < kGsdeMeanClip).to(torch::kFloat32);
    // ε = z·W with W = σ ⊙ ξ; var = (z²)·(σ²).
    const torch::Tensor g_std = z.t().mm(g_eps) * unit_noise_ + 2.0 * std_ * (z * z).t().mm(g_var);
    torch::Tensor g_log_std = g_std * gsde_std_derivative(log_std_).expand_as(g_std);
    if (!shape_.full_std) g_log_std = g_log_std.sum(1, /*keepdim=*/true);
    grad_log_std_.add_(g_log_std);
    g_z = mean_head_.backward(g_mean_raw, true, true).clone();
    if (shape_.learn_features) g_z += g_eps.mm(matrix_.t()) + 2.0 * z * g_var.mm((std_ * std_).t());
  } else {
    const torch::Tensor raw = log_std_raw_.narrow(0, 0, rows);
    const torch::Tensor in_range = ((raw > kLogStdMin) & (raw < kLogStdMax)).to(torch::kFloat32);
    // logπ contains −log σ directly and u = μ + σ ξ: d/dlogσ = −g_logp + g_u · σ ξ.
    const torch::Tensor g_log_std = (-g_logp + g_u * eps) * in_range;
    g_z = mean_head_.backward(g_u, true, true).clone();
    g_z += log_std_head_->backward(g_log_std, true, true);
  }
  trunk_.backward(g_z, true, false);
}

std::size_t SquashedActor::scratch_size() const {
  return static_cast<std::size_t>(2 * trunk_.max_width() + feature_size() + 2 * shape_.action_size);
}

std::size_t SquashedActor::exploration_matrix_size() const {
  return static_cast<std::size_t>(feature_size() * shape_.action_size);
}

void SquashedActor::exploration_matrix(const float* unit_noise, float* matrix) const {
  assert(shape_.gsde);
  const std::int64_t columns = log_std_columns(shape_);
  const float* log_std = log_std_.data_ptr<float>();
  for (std::int64_t i = 0; i < feature_size(); ++i)
    for (std::int64_t j = 0; j < shape_.action_size; ++j) {
      const std::int64_t k = i * shape_.action_size + j;
      matrix[k] = static_cast<float>(rl::gsde_std(log_std[i * columns + (columns == 1 ? 0 : j)], shape_.use_expln)) *
                  unit_noise[k];
    }
}

void SquashedActor::act_row(const float* observation, float* action, bool deterministic, const float* exploration,
                            float* scratch) const {
  const std::int64_t features = feature_size(), actions = shape_.action_size;
  float* z = scratch + 2 * trunk_.max_width();
  float* mean = z + features;
  float* log_std = mean + actions;
  trunk_.forward_row(observation, z, scratch);
  mean_head_.forward_row(z, mean, scratch);
  for (std::int64_t j = 0; j < actions; ++j) {
    float u = shape_.gsde ? std::clamp(mean[j], -float(kGsdeMeanClip), float(kGsdeMeanClip)) : mean[j];
    if (!deterministic && shape_.gsde) {
      for (std::int64_t i = 0; i < features; ++i) u += z[i] * exploration[i * actions + j];
    } else if (!deterministic) {
      if (j == 0) log_std_head_->forward_row(z, log_std, scratch);
      u += std::exp(std::clamp(log_std[j], float(kLogStdMin), float(kLogStdMax))) * exploration[j];
    }
    action[j] = std::tanh(u);
  }
}

}  // namespace etank::rl
