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
#include <cmath>

namespace etank::rl {

inline constexpr double kSquashEpsilon = 1e-6;     // inside log(1 − a² + ε)
inline constexpr double kGsdeVarianceEpsilon = 1e-6;
inline constexpr double kGsdeMeanClip = 2.0;       // hard tanh on the gSDE mean
inline constexpr double kLogStdMin = -20.0;        // plain Gaussian log σ clamp
inline constexpr double kLogStdMax = 2.0;
inline constexpr double kHalfLog2Pi = 0.91893853320467274178;  // ½ log 2π

// gSDE σ from its parameter x (scalar form; the tensor form lives in actor.cpp).
inline double gsde_std(double x, bool use_expln) {
  if (!use_expln) return std::exp(x);
  return x <= 0.0 ? std::exp(x) : std::log1p(x) + 1.0;
}

// dσ/dx of gsde_std.
inline double gsde_std_derivative(double x, bool use_expln) {
  if (!use_expln) return std::exp(x);
  return x <= 0.0 ? std::exp(x) : 1.0 / (1.0 + x);
}

// −log(1 − tanh²(u) + ε): what the squash adds to a Gaussian log-density, for one action component.
inline double squash_log_correction(double squashed_action) {
  return -std::log(1.0 - squashed_action * squashed_action + kSquashEpsilon);
}

}  // namespace etank::rl
