#pragma once
// The SAC actor (ReLU trunk, mean head, gSDE or Gaussian exploration, tanh squash) with its forward and
// backward written out on preallocated arrays: the maths of ActorImpl::sample and distributions.hpp, and
// the gradients autograd would take of them (see fused_actor.cpp). Parameters are read from, and gradients
// written to, flat buffers in ActorImpl's layout (FlatParameters).
#include <cstdint>
#include <vector>

#include "rl/blas_gemm.hpp"
#include "rl/flat_parameters.hpp"
#include "rl/networks.hpp"

namespace etank::rl {

class FusedActor {
 public:
  // `rows`: the most observations one sample() takes (the update samples s and s' together: 2B).
  FusedActor(ActorShape shape, std::int64_t rows, const FlatParameters& layout);

  // ã ~ π(·|s) for `rows` observations [rows, O] with unit noise ξ: gSDE [F, A] (one W for all rows),
  // Gaussian [rows, A]. Keeps what backward() needs.
  void sample(const Gemm& gemm, const float* parameters, const float* observations, const float* unit_noise,
              std::int64_t rows);
  const float* actions() const { return action_.data(); }      // [rows, A]
  const float* log_probs() const { return log_prob_.data(); }  // [rows]

  // Gradients of a loss through the first `rows` samples of the last sample(): dL/dã = action_gradient
  // [rows, A] and dL/dlog π = log_prob_weight for every row. Overwrites `gradients` (flat, this layout).
  void backward(const Gemm& gemm, const float* parameters, const float* observations, const float* unit_noise,
                const float* action_gradient, float log_prob_weight, std::int64_t rows, float* gradients);

  // Batch 1, as ActorImpl::act: tanh(μ), or with the fixed exploration matrix W [F, A] (gSDE) or unit noise
  // [A] (Gaussian).
  void act(const Gemm& gemm, const float* parameters, const float* observation, const float* exploration,
           bool deterministic, float* action);
  // gSDE's σ expanded to [F, A].
  void exploration_std(const float* parameters, float* sigma) const;

 private:
  struct Trunk {  // activations of one pass
    std::vector<std::vector<float>> hidden;  // layer l: [rows, H_l], after ReLU; the last is z
    std::vector<float> mean_raw, mean;       // [rows, A] (mean: gSDE's hard-tanh clip applied)
    std::vector<float> log_std_raw;          // Gaussian head [rows, A]
    std::vector<float> noise;                // [rows, A]: ε = z·W (gSDE) or σ ⊙ ξ (Gaussian)
  };
  void trunk_forward(const Gemm& gemm, const float* parameters, const float* observations, int rows, Trunk& trunk);
  void gsde_forward(const Gemm& gemm, const float* parameters, const float* unit_noise, int rows);
  void gaussian_forward(const float* unit_noise, int rows);
  // dL/dμ_raw (and Gaussian dL/dlog σ_raw) → head gradients and dL/dz in z_gradient_.
  void heads_backward(const Gemm& gemm, const float* parameters, int rows, float* gradients);
  void gsde_backward(const Gemm& gemm, const float* parameters, const float* unit_noise, int rows, float* gradients);
  void trunk_backward(const Gemm& gemm, const float* parameters, const float* observations, int rows,
                      float* gradients);
  int features() const { return static_cast<int>(shape_.hidden.back()); }
  int action_size() const { return static_cast<int>(shape_.action_size); }

  ActorShape shape_;
  std::vector<std::int64_t> weight_offset_, bias_offset_;  // trunk layers
  std::int64_t mean_weight_, mean_bias_, log_std_ = -1, head_weight_ = -1, head_bias_ = -1;
  Trunk trunk_, single_;                                  // update rows; batch 1
  std::vector<float> sigma_, sigma_squared_, exploration_;  // gSDE [F, A]: σ, σ², W = σ ⊙ ξ
  std::vector<float> z_squared_;                          // gSDE [rows, F]
  std::vector<float> variance_, action_, log_prob_;  // gSDE [rows, A] var; [rows, A] a; [rows] log π
  // Backward.
  std::vector<float> pre_squash_gradient_, mean_gradient_, noise_gradient_, variance_gradient_,
      log_std_gradient_;                                   // [rows, A]
  std::vector<float> z_gradient_, z_squared_gradient_;     // [rows, F]
  std::vector<float> exploration_gradient_, sigma_squared_gradient_;  // [F, A]
  std::vector<std::vector<float>> hidden_gradient_;        // [rows, H_l]
};

}  // namespace etank::rl
