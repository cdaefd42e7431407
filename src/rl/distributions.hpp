#pragma once
// The action distributions of SAC, as Stable-Baselines3 defines them (the reference behaviour):
//
// Squashed diagonal Gaussian: u = μ + σ ⊙ ξ, a = tanh(u), ξ ~ N(0, I), log σ = clamp(head(z), −20, 2);
//   log π(a|s) = Σⱼ log N(uⱼ; μⱼ, σⱼ) − Σⱼ log(1 − aⱼ² + 1e-6)          (tanh change of variables)
//
// gSDE (generalized State-Dependent Exploration): z = the actor's last hidden features (size F),
//   μ = clamp(Linear(z), −2, 2), a learned log σ of shape F × A (full_std) or F × 1, initialised to −3,
//   σ = exp(log σ) or, with expln, exp(x) for x <= 0 and log1p(x) + 1 for x > 0,
//   W ~ N(0, σ²) elementwise (drawn at episode start when collecting, at every gradient step in training),
//   ε = z · W, u = μ + ε, a = tanh(u), and
//   log π(a|s) = Σⱼ log N(uⱼ; μⱼ, sqrt(Σᵢ zᵢ² σᵢⱼ² + 1e-6)) − Σⱼ log(1 − aⱼ² + 1e-6).
#include <torch/types.h>

namespace etank::rl {

inline constexpr double kSquashEpsilon = 1e-6;     // inside log(1 − a² + ε)
inline constexpr double kGsdeVarianceEpsilon = 1e-6;
inline constexpr double kGsdeMeanClip = 2.0;       // hard tanh on the gSDE mean
inline constexpr double kLogStdMin = -20.0;        // plain Gaussian log σ clamp
inline constexpr double kLogStdMax = 2.0;
inline constexpr double kHalfLog2Pi = 0.91893853320467274178;  // ½ log 2π

// σ from gSDE's parameter x: exp(x), or with expln exp(x) for x <= 0 and log1p(x) + 1 above.
torch::Tensor gsde_std_from(const torch::Tensor& log_std, bool use_expln);

// −Σⱼ log(1 − aⱼ² + ε) per row: what the tanh squash adds to the Gaussian log-density.
torch::Tensor squash_correction(const torch::Tensor& squashed_action);

// Σⱼ log N(εⱼ; 0, sqrt(varⱼ)) per row with var = (z²)·(σ²) + 1e-6 (ε = u − μ).
torch::Tensor gsde_log_prob(const torch::Tensor& noise, const torch::Tensor& features, const torch::Tensor& std);

// Σⱼ log N(σⱼ ξⱼ; 0, σⱼ) per row = Σⱼ (−ξⱼ²/2 − log σⱼ − ½ log 2π).
torch::Tensor diagonal_gaussian_log_prob(const torch::Tensor& unit_noise, const torch::Tensor& log_std);

}  // namespace etank::rl
