#pragma once
// The SAC networks as torch::nn modules (autograd does every backward pass):
//  - Actor: ReLU trunk → features z (size F = last hidden layer); mean head; gSDE's learned log σ
//    (F × A, or F × 1 without full_std) or, for plain Gaussian exploration, a log σ head.
//  - TwinCritic: both Q networks in one module, weights stacked as [2, in, out] so each layer of both
//    critics is one batched GEMM (torch::baddbmm).
// The distribution maths (squash correction, gSDE variance) are in distributions.hpp.
#include <torch/torch.h>

#include <cstdint>
#include <vector>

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

class ActorImpl : public torch::nn::Module {
 public:
  explicit ActorImpl(ActorShape shape);
  // nn.Linear's default initialisation, U(−1/√fan_in, 1/√fan_in), drawn from the given generator.
  void initialise(at::Generator& generator);

  torch::Tensor features(const torch::Tensor& observations);        // z, [rows, F]
  torch::Tensor mean(const torch::Tensor& features);                 // μ (gSDE: hard-tanh clipped to ±2)
  torch::Tensor log_std_of(const torch::Tensor& features);           // Gaussian: clamped log σ head
  torch::Tensor gsde_std();                                          // σ expanded to [F, A]

  struct Sample {
    torch::Tensor action;    // [rows, A], in (−1, 1)
    torch::Tensor log_prob;  // [rows]
  };
  // Reparameterised sample with given standard-normal noise: gSDE ξ [F, A] (W = σ ⊙ ξ, one matrix for
  // all rows), Gaussian ξ [rows, A].
  Sample sample(const torch::Tensor& observations, const torch::Tensor& unit_noise);
  // Collection: deterministic tanh(μ), or stochastic with a fixed exploration matrix W [F, A] (gSDE) or
  // per-step noise ξ [rows, A] (Gaussian). Call under InferenceMode.
  torch::Tensor act(const torch::Tensor& observations, const torch::Tensor& exploration, bool deterministic);

  std::vector<std::int64_t> noise_shape(std::int64_t rows) const;
  const ActorShape& shape() const { return shape_; }
  std::int64_t feature_size() const { return shape_.hidden.back(); }
  const std::vector<torch::nn::Linear>& trunk() const { return trunk_; }
  const torch::nn::Linear& mean_head() const { return mean_; }
  const torch::nn::Linear& log_std_head() const { return log_std_head_; }
  const torch::Tensor& log_std() const { return log_std_; }  // gSDE parameter (undefined for Gaussian)

 private:
  ActorShape shape_;
  std::vector<torch::nn::Linear> trunk_;
  torch::nn::Linear mean_{nullptr}, log_std_head_{nullptr};
  torch::Tensor log_std_;
};
TORCH_MODULE(Actor);

class TwinCriticImpl : public torch::nn::Module {
 public:
  // sizes = {O + A, hidden..., 1}.
  explicit TwinCriticImpl(std::vector<std::int64_t> sizes);
  void initialise(at::Generator& generator);
  // Q₁ and Q₂ of (s, a): [2, rows, 1].
  torch::Tensor forward(const torch::Tensor& observations, const torch::Tensor& actions);
  std::size_t layers() const { return weights_.size(); }
  const torch::Tensor& weight(std::size_t layer) const { return weights_[layer]; }  // [2, in, out]
  const torch::Tensor& bias(std::size_t layer) const { return biases_[layer]; }     // [2, 1, out]

 private:
  std::vector<torch::Tensor> weights_, biases_;
};
TORCH_MODULE(TwinCritic);

}  // namespace etank::rl
