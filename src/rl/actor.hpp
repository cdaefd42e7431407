#pragma once
// The SAC actor: a ReLU trunk giving features z, a mean head, and either gSDE's learned log σ (F × A or
// F × 1) or a plain Gaussian log σ head; actions squashed by tanh (maths in distributions.hpp).
//
// forward()/backward() are the training path on batches (explicit gradients, see mlp.hpp); act_row() is
// the collection path on one observation, plain C++ with no torch call and no allocation.
#include <torch/types.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "rl/mlp.hpp"

namespace etank::rl {

struct ActorShape {
  std::int64_t observation_size = 0;
  std::int64_t action_size = 0;
  std::vector<std::int64_t> hidden = {256, 256};
  bool gsde = true;
  bool full_std = true;        // gSDE σ per (feature, action); else per feature, shared across actions
  bool use_expln = false;
  bool learn_features = true;  // gSDE: noise and variance terms back-propagate into z
  double log_std_init = -3.0;
};

class SquashedActor {
 public:
  static std::int64_t parameter_count(const ActorShape& shape);

  SquashedActor(ActorShape shape, const torch::Tensor& params, const torch::Tensor& grads, std::int64_t max_rows);
  void initialise(at::Generator& generator);

  struct Sample {
    torch::Tensor action;    // [rows, A], in (−1, 1)
    torch::Tensor log_prob;  // [rows]
  };
  // unit_noise: standard normal draws, shape noise_shape(rows) — gSDE: [F, A] (W = σ ⊙ ξ, one matrix for
  // the whole batch), Gaussian: [rows, A].
  Sample forward(const torch::Tensor& observations, const torch::Tensor& unit_noise);
  // Back-propagates dL/da and dL/dlogπ for the first grad_action.size(0) rows of the last forward,
  // accumulating parameter gradients.
  void backward(const torch::Tensor& grad_action, const torch::Tensor& grad_log_prob);
  std::vector<std::int64_t> noise_shape(std::int64_t rows) const;

  // --- collection path (one row, float arrays, no allocation) ---
  std::size_t scratch_size() const;               // floats act_row needs
  std::size_t exploration_matrix_size() const;    // F * A
  // W = σ ⊙ ξ from the current log σ (gSDE), written into matrix (F × A, row-major).
  void exploration_matrix(const float* unit_noise, float* matrix) const;
  // Deterministic: tanh(μ). Stochastic gSDE: tanh(μ + z·W) with W from exploration_matrix(); stochastic
  // Gaussian: tanh(μ + σ ⊙ ξ) with ξ = unit_noise (A values).
  void act_row(const float* observation, float* action, bool deterministic, const float* exploration,
               float* scratch) const;

  const ActorShape& shape() const { return shape_; }
  std::int64_t feature_size() const { return shape_.hidden.back(); }
  const Mlp& trunk() const { return trunk_; }
  const Mlp& mean_head() const { return mean_head_; }
  const torch::Tensor& log_std() const { return log_std_; }  // gSDE parameter (undefined for Gaussian)

 private:
  torch::Tensor gsde_std(const torch::Tensor& x) const;
  torch::Tensor gsde_std_derivative(const torch::Tensor& x) const;

  ActorShape shape_;
  Mlp trunk_;
  Mlp mean_head_;
  std::optional<Mlp> log_std_head_;  // Gaussian only
  torch::Tensor log_std_, grad_log_std_;

  // Saved by forward for backward.
  torch::Tensor z_, mean_raw_, unit_noise_, std_, matrix_, noise_, variance_, action_, log_std_raw_;
};

}  // namespace etank::rl
