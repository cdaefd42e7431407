#include "rl/fused_actor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "rl/distributions.hpp"
#include "rl/fused_mlp.hpp"

// The gradients below are the ones autograd takes of ActorImpl::sample's graph, for a loss L that depends on
// the sample through ã and log π with dL/dlog π = w for every row (the actor loss: w = α/B):
//   squash      log π ∋ −Σ log(1 − a² + ε)      ⇒ dL/da += w · 2a / (1 − a² + ε);    dL/du = dL/da · (1 − a²)
//   gSDE        u = clip(μ_raw) + ε, ε = z·W, W = σ ⊙ ξ, var = z²·σ² + 1e-6,
//               log π ∋ Σ (−ε²/(2 var) − ½ log var − ½ log 2π)
//               ⇒ dL/dε = dL/du − w ε/var,  dL/dvar = w (ε²/(2 var²) − 1/(2 var)),
//                 dL/dW = zᵀ·dL/dε, dL/dσ² = (z²)ᵀ·dL/dvar, dL/dσ = dL/dW ⊙ ξ + 2σ ⊙ dL/dσ² (summed over
//                 actions when σ is shared), dL/dlog σ = dL/dσ · dσ/dx (σ for exp; 1/(1+x) for expln's x > 0),
//                 and, when the features learn, dL/dz += dL/dε·Wᵀ + 2z ⊙ (dL/dvar·(σ²)ᵀ)
//               hard-tanh passes dL/dμ_raw = dL/du strictly inside (−2, 2), as torch's hardtanh_backward
//   Gaussian    u = μ + σ ⊙ ξ, σ = exp(clamp(head(z), −20, 2)), log π ∋ Σ (−ξ²/2 − log σ − ½ log 2π)
//               ⇒ dL/dlog σ = dL/du ⊙ ξ ⊙ σ − w, passed where −20 ≤ head ≤ 2 (clamp's backward)
//   heads and trunk: Linear and ReLU backward (dW = gᵀ x, db = Σ_rows g, dx = g W; ReLU passes where its
//   output is positive).
namespace etank::rl {
namespace {

constexpr float kSquashEps = static_cast<float>(kSquashEpsilon);
constexpr float kVarianceEps = static_cast<float>(kGsdeVarianceEpsilon);
constexpr float kHalfLog2PiF = static_cast<float>(kHalfLog2Pi);
constexpr float kMeanClip = static_cast<float>(kGsdeMeanClip);
constexpr float kLogStdMinF = static_cast<float>(kLogStdMin), kLogStdMaxF = static_cast<float>(kLogStdMax);

std::size_t sized(std::int64_t a, std::int64_t b = 1) { return static_cast<std::size_t>(a * b); }

float gsde_sigma_of(float x, bool use_expln) { return (use_expln && x > 0.0f) ? std::log1p(x) + 1.0f : std::exp(x); }

// σ [F, A] from gSDE's log σ [F, A] (full_std) or [F, 1].
void gsde_sigma(const ActorShape& shape, const float* log_std, float* sigma) {
  const std::int64_t features = shape.hidden.back(), actions = shape.action_size, columns = shape.full_std ? actions : 1;
  for (std::int64_t i = 0; i < features; ++i)
    for (std::int64_t j = 0; j < actions; ++j)
      sigma[i * actions + j] = gsde_sigma_of(log_std[i * columns + (shape.full_std ? j : 0)], shape.use_expln);
}

}  // namespace

FusedActor::FusedActor(ActorShape shape, std::int64_t rows, const FlatParameters& layout) : shape_(std::move(shape)) {
  for (std::size_t l = 0; l < shape_.hidden.size(); ++l) {
    weight_offset_.push_back(layout.offset_of(fmt::format("trunk{}.weight", l)));
    bias_offset_.push_back(layout.offset_of(fmt::format("trunk{}.bias", l)));
    hidden_gradient_.emplace_back(sized(rows, shape_.hidden[l]));
  }
  mean_weight_ = layout.offset_of("mean.weight");
  mean_bias_ = layout.offset_of("mean.bias");
  if (shape_.gsde) {
    log_std_ = layout.offset_of("log_std");
  } else {
    head_weight_ = layout.offset_of("log_std_head.weight");
    head_bias_ = layout.offset_of("log_std_head.bias");
  }
  const std::int64_t f = features(), a = action_size();
  for (auto [trunk, r] : {std::pair<Trunk*, std::int64_t>{&trunk_, rows}, {&single_, 1}}) {
    for (std::int64_t h : shape_.hidden) trunk->hidden.emplace_back(sized(r, h));
    for (auto* v : {&trunk->mean_raw, &trunk->mean, &trunk->log_std_raw, &trunk->noise}) v->resize(sized(r, a));
  }
  for (auto* v : {&sigma_, &sigma_squared_, &exploration_, &exploration_gradient_, &sigma_squared_gradient_})
    v->resize(sized(f, a));
  for (auto* v : {&variance_, &action_, &pre_squash_gradient_, &mean_gradient_, &noise_gradient_, &variance_gradient_,
                  &log_std_gradient_})
    v->resize(sized(rows, a));
  log_prob_.resize(sized(rows));
  z_gradient_.resize(sized(rows, f));
  if (shape_.gsde) {
    z_squared_.resize(sized(rows, f));
    z_squared_gradient_.resize(sized(rows, f));
  }
}

void FusedActor::trunk_forward(const Gemm& gemm, const float* parameters, const float* observations, int rows,
                               Trunk& trunk) {
  const float* x = observations;
  int in = static_cast<int>(shape_.observation_size);
  for (std::size_t l = 0; l < shape_.hidden.size(); ++l) {
    const int out = static_cast<int>(shape_.hidden[l]);
    gemm({false, true, rows, out, in, x, in, parameters + weight_offset_[l], in, 0.0f, trunk.hidden[l].data(), out});
    mlp::add_bias(trunk.hidden[l].data(), parameters + bias_offset_[l], rows, out, true);
    x = trunk.hidden[l].data();
    in = out;
  }
  const int f = features(), a = action_size();
  gemm({false, true, rows, a, f, x, f, parameters + mean_weight_, f, 0.0f, trunk.mean_raw.data(), a});
  mlp::add_bias(trunk.mean_raw.data(), parameters + mean_bias_, rows, a, false);
  for (std::size_t i = 0; i < sized(rows, a); ++i)
    trunk.mean[i] = shape_.gsde ? std::clamp(trunk.mean_raw[i], -kMeanClip, kMeanClip) : trunk.mean_raw[i];
  if (!shape_.gsde) {
    gemm({false, true, rows, a, f, x, f, parameters + head_weight_, f, 0.0f, trunk.log_std_raw.data(), a});
    mlp::add_bias(trunk.log_std_raw.data(), parameters + head_bias_, rows, a, false);
  }
}

void FusedActor::sample(const Gemm& gemm, const float* parameters, const float* observations, const float* unit_noise,
                        std::int64_t rows) {
  const int r = static_cast<int>(rows);
  trunk_forward(gemm, parameters, observations, r, trunk_);
  if (shape_.gsde) gsde_forward(gemm, parameters, unit_noise, r);
  else gaussian_forward(unit_noise, r);
}

void FusedActor::gsde_forward(const Gemm& gemm, const float* parameters, const float* unit_noise, int rows) {
  const int f = features(), a = action_size();
  gsde_sigma(shape_, parameters + log_std_, sigma_.data());
  for (std::size_t i = 0; i < sigma_.size(); ++i) {
    sigma_squared_[i] = sigma_[i] * sigma_[i];
    exploration_[i] = sigma_[i] * unit_noise[i];
  }
  const float* z = trunk_.hidden.back().data();
  gemm({false, false, rows, a, f, z, f, exploration_.data(), a, 0.0f, trunk_.noise.data(), a});
  for (std::size_t i = 0; i < sized(rows, f); ++i) z_squared_[i] = z[i] * z[i];
  gemm({false, false, rows, a, f, z_squared_.data(), f, sigma_squared_.data(), a, 0.0f, variance_.data(), a});
  for (int row = 0; row < rows; ++row) {
    float gaussian = 0.0f, squash = 0.0f;
    for (int j = 0; j < a; ++j) {
      const std::size_t i = sized(row, a) + j;
      const float v = variance_[i] += kVarianceEps, e = trunk_.noise[i];
      const float action = action_[i] = std::tanh(trunk_.mean[i] + e);
      gaussian += -(e * e) / (2.0f * v) - 0.5f * std::log(v) - kHalfLog2PiF;
      squash += std::log(1.0f - action * action + kSquashEps);
    }
    log_prob_[row] = gaussian - squash;
  }
}

void FusedActor::gaussian_forward(const float* unit_noise, int rows) {
  const int a = action_size();
  for (int row = 0; row < rows; ++row) {
    float gaussian = 0.0f, squash = 0.0f;
    for (int j = 0; j < a; ++j) {
      const std::size_t i = sized(row, a) + j;
      const float log_std = std::clamp(trunk_.log_std_raw[i], kLogStdMinF, kLogStdMaxF), xi = unit_noise[i];
      const float e = trunk_.noise[i] = std::exp(log_std) * xi;
      const float action = action_[i] = std::tanh(trunk_.mean[i] + e);
      gaussian += -0.5f * (xi * xi) - log_std - kHalfLog2PiF;
      squash += std::log(1.0f - action * action + kSquashEps);
    }
    log_prob_[row] = gaussian - squash;
  }
}

void FusedActor::backward(const Gemm& gemm, const float* parameters, const float* observations,
                          const float* unit_noise, const float* action_gradient, float w, std::int64_t rows,
                          float* gradients) {
  const int r = static_cast<int>(rows);
  for (std::size_t i = 0; i < sized(rows, action_size()); ++i) {
    const float a = action_[i];
    const float du = (action_gradient[i] + (w / (1.0f - a * a + kSquashEps)) * (2.0f * a)) * (1.0f - a * a);
    if (shape_.gsde) {
      const float raw = trunk_.mean_raw[i], e = trunk_.noise[i], v = variance_[i];
      mean_gradient_[i] = (raw > -kMeanClip && raw < kMeanClip) ? du : 0.0f;
      noise_gradient_[i] = du - w * e / v;
      variance_gradient_[i] = w * (e * e) / (2.0f * v * v) - 0.5f * w / v;
    } else {
      const float raw = trunk_.log_std_raw[i];
      const float sigma = std::exp(std::clamp(raw, kLogStdMinF, kLogStdMaxF));
      mean_gradient_[i] = du;
      log_std_gradient_[i] = (raw >= kLogStdMinF && raw <= kLogStdMaxF) ? du * unit_noise[i] * sigma - w : 0.0f;
    }
  }
  heads_backward(gemm, parameters, r, gradients);
  if (shape_.gsde) gsde_backward(gemm, parameters, unit_noise, r, gradients);
  trunk_backward(gemm, parameters, observations, r, gradients);
}

void FusedActor::heads_backward(const Gemm& gemm, const float* parameters, int rows, float* gradients) {
  const int f = features(), a = action_size();
  const float* z = trunk_.hidden.back().data();
  gemm({true, false, a, f, rows, mean_gradient_.data(), a, z, f, 0.0f, gradients + mean_weight_, f});
  mlp::column_sums(mean_gradient_.data(), rows, a, gradients + mean_bias_);
  gemm({false, false, rows, f, a, mean_gradient_.data(), a, parameters + mean_weight_, f, 0.0f, z_gradient_.data(), f});
  if (shape_.gsde) return;
  gemm({true, false, a, f, rows, log_std_gradient_.data(), a, z, f, 0.0f, gradients + head_weight_, f});
  mlp::column_sums(log_std_gradient_.data(), rows, a, gradients + head_bias_);
  gemm({false, false, rows, f, a, log_std_gradient_.data(), a, parameters + head_weight_, f, 1.0f, z_gradient_.data(),
        f});
}

void FusedActor::gsde_backward(const Gemm& gemm, const float* parameters, const float* unit_noise, int rows,
                               float* gradients) {
  const int f = features(), a = action_size();
  const float* z = trunk_.hidden.back().data();
  gemm({true, false, f, a, rows, z, f, noise_gradient_.data(), a, 0.0f, exploration_gradient_.data(), a});
  gemm({true, false, f, a, rows, z_squared_.data(), f, variance_gradient_.data(), a, 0.0f,
        sigma_squared_gradient_.data(), a});
  if (shape_.learn_features) {
    gemm({false, true, rows, f, a, noise_gradient_.data(), a, exploration_.data(), a, 1.0f, z_gradient_.data(), f});
    gemm({false, true, rows, f, a, variance_gradient_.data(), a, sigma_squared_.data(), a, 0.0f,
          z_squared_gradient_.data(), f});
    for (std::size_t i = 0; i < sized(rows, f); ++i) z_gradient_[i] += 2.0f * z[i] * z_squared_gradient_[i];
  }
  const int columns = shape_.full_std ? a : 1;
  float* log_std_gradient = gradients + log_std_;
  std::fill(log_std_gradient, log_std_gradient + sized(f, columns), 0.0f);
  for (int i = 0; i < f; ++i)
    for (int j = 0; j < a; ++j) {
      const std::size_t k = sized(i, a) + j;
      log_std_gradient[i * columns + (shape_.full_std ? j : 0)] +=
          exploration_gradient_[k] * unit_noise[k] + sigma_squared_gradient_[k] * (2.0f * sigma_[k]);
    }
  for (std::size_t k = 0; k < sized(f, columns); ++k) {
    const float x = parameters[log_std_ + static_cast<std::int64_t>(k)];
    log_std_gradient[k] *= (shape_.use_expln && x > 0.0f) ? 1.0f / (1.0f + x) : std::exp(x);
  }
}

void FusedActor::trunk_backward(const Gemm& gemm, const float* parameters, const float* observations, int rows,
                                float* gradients) {
  const std::size_t layers = shape_.hidden.size();
  mlp::relu_backward(z_gradient_.data(), trunk_.hidden.back().data(), sized(rows, features()));
  const float* g = z_gradient_.data();
  for (std::size_t l = layers; l-- > 0;) {
    const int out = static_cast<int>(shape_.hidden[l]);
    const int in = static_cast<int>(l > 0 ? shape_.hidden[l - 1] : shape_.observation_size);
    const float* x = l > 0 ? trunk_.hidden[l - 1].data() : observations;
    gemm({true, false, out, in, rows, g, out, x, in, 0.0f, gradients + weight_offset_[l], in});
    mlp::column_sums(g, rows, out, gradients + bias_offset_[l]);
    if (l == 0) break;
    gemm({false, false, rows, in, out, g, out, parameters + weight_offset_[l], in, 0.0f, hidden_gradient_[l - 1].data(),
          in});
    mlp::relu_backward(hidden_gradient_[l - 1].data(), trunk_.hidden[l - 1].data(), sized(rows, in));
    g = hidden_gradient_[l - 1].data();
  }
}

void FusedActor::act(const Gemm& gemm, const float* parameters, const float* observation, const float* exploration,
                     bool deterministic, float* action) {
  trunk_forward(gemm, parameters, observation, 1, single_);
  const int f = features(), a = action_size();
  if (!deterministic && shape_.gsde)
    gemm({false, false, 1, a, f, single_.hidden.back().data(), f, exploration, a, 0.0f, single_.noise.data(), a});
  for (int j = 0; j < a; ++j) {
    float u = single_.mean[j];
    if (!deterministic && shape_.gsde) u += single_.noise[j];
    if (!deterministic && !shape_.gsde)
      u += std::exp(std::clamp(single_.log_std_raw[j], kLogStdMinF, kLogStdMaxF)) * exploration[j];
    action[j] = std::tanh(u);
  }
}

void FusedActor::exploration_std(const float* parameters, float* sigma) const {
  gsde_sigma(shape_, parameters + log_std_, sigma);
}

}  // namespace etank::rl
