#pragma once
// A ReLU multilayer perceptron with hand-written backward passes, over parameters that live in one flat
// tensor (so Adam, soft updates and checkpoints each touch one contiguous buffer).
//
// Why not autograd: SAC needs different gradients from the same network in different places — the critic
// loss needs weight gradients, the actor loss needs only the gradient with respect to the critic's action
// input, the target needs none. Writing backward explicitly computes exactly those GEMMs and nothing else,
// into buffers allocated once (tests/rl/sac_reference_test.cpp checks the result against autograd).
//
// forward_row writes layer outputs alternately into the two halves of scratch.
// Layout: weight of layer l is [in_l, out_l] (so forward is x·W + b); all weights and biases of the stack
// follow each other in the flat tensor in layer order (W0, b0, W1, b1, ...).
#include <torch/types.h>

#include <cstdint>
#include <vector>

namespace etank::rl {

class Mlp {
 public:
  // sizes = {input, hidden..., output}. relu_output: apply ReLU to the last layer too (actor trunk).
  static std::int64_t parameter_count(const std::vector<std::int64_t>& sizes);

  // params/grads: flat float tensors; this stack occupies [offset, offset + parameter_count(sizes)).
  // max_rows: largest batch forward() will see (workspaces are sized for it once).
  Mlp(std::vector<std::int64_t> sizes, bool relu_output, const torch::Tensor& params, const torch::Tensor& grads,
      std::int64_t offset, std::int64_t max_rows);

  // Forward on input [rows, in]; keeps the activations for backward. Returns a view of the output.
  torch::Tensor forward(const torch::Tensor& input);

  // Backward of the last forward() on its first grad_output.size(0) rows (so a forward on [obs; next_obs]
  // can be back-propagated for obs only). Accumulates weight gradients when accumulate_weight_grads (else
  // leaves them untouched); returns the gradient w.r.t. the input when want_input_grad (else undefined).
  torch::Tensor backward(const torch::Tensor& grad_output, bool accumulate_weight_grads, bool want_input_grad);

  // Plain C++ forward for one row, no torch calls, no allocation: the collection hot path.
  // scratch must hold 2 * max_width() floats.
  void forward_row(const float* input, float* output, float* scratch) const;

  std::int64_t input_size() const { return sizes_.front(); }
  std::int64_t output_size() const { return sizes_.back(); }
  std::int64_t max_width() const;
  const std::vector<std::int64_t>& sizes() const { return sizes_; }
  const torch::Tensor& weight(std::size_t layer) const { return weights_[layer]; }
  const torch::Tensor& bias(std::size_t layer) const { return biases_[layer]; }
  std::size_t layers() const { return weights_.size(); }

  // Default nn.Linear initialisation: weights and biases ~ U(−1/√fan_in, 1/√fan_in).
  void initialise(at::Generator& generator);

 private:
  bool relu_after(std::size_t layer) const { return layer + 1 < weights_.size() || relu_output_; }

  std::vector<std::int64_t> sizes_;
  bool relu_output_;
  std::vector<torch::Tensor> weights_, biases_, grad_weights_, grad_biases_;
  std::vector<torch::Tensor> activations_;  // activations_[0] = input, [l+1] = output of layer l
  std::vector<torch::Tensor> grad_buffers_;  // per layer: gradient w.r.t. that layer's input
  std::vector<torch::Tensor> masked_;        // per layer: gradient w.r.t. its pre-activation
  torch::Tensor input_;                      // the last forward's input (a view the caller keeps alive)
  std::int64_t rows_ = 0;
};

}  // namespace etank::rl
