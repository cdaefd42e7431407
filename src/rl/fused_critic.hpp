#pragma once
// Both SAC critics, forward and backward written out for their fixed MLP shape on preallocated arrays.
//
// Layer 0 of both critics reads the same input, so its weights are stored side by side ([in, 2·H₀], the
// "w0" parameter interleaved, see FlatParameters) and one GEMM computes both; the deeper layers are one GEMM
// per critic (different inputs), with both critics' activations side by side in [rows, 2·H_l] arrays. The
// backward to the input (the actor loss) sums both critics in layer 0's one GEMM with inner size 2·H₀.
// Parameters are read from, and gradients written to, flat buffers in TwinCritic's layout (w_l, b_l).
#include <cstdint>
#include <vector>

#include "rl/blas_gemm.hpp"
#include "rl/flat_parameters.hpp"

namespace etank::rl {

class FusedTwinCritic {
 public:
  // sizes = {O + A, hidden..., 1}; `layout` = the TwinCritic's flat layout ("w0" interleaved).
  FusedTwinCritic(std::vector<std::int64_t> sizes, std::int64_t rows, const FlatParameters& layout);

  float* input() { return input_.data(); }  // [rows, O + A], written by the caller before forward()
  // Q₁ and Q₂ of input(), keeping the activations for one backward with the same parameters.
  void forward(const Gemm& gemm, const float* parameters);
  const float* q() const { return activations_.back().data(); }  // [rows, 2]: column k = critic k
  float* q_gradient() { return gradients_.back().data(); }       // [rows, 2]: dL/dQ, set before a backward
  // dL/dparameters of both critics from q_gradient(), overwriting `gradients` (a flat buffer of the layout).
  void backward_parameters(const Gemm& gemm, const float* parameters, float* gradients);
  // dL/dinput from q_gradient() into input_gradient(); no parameter gradients.
  void backward_input(const Gemm& gemm, const float* parameters);
  const float* input_gradient() const { return input_gradient_.data(); }  // [rows, O + A]

 private:
  // Layers l ≥ 1 from q_gradient() down to gradients_[0]; parameter gradients when `gradients` is set.
  void backward_deep_layers(const Gemm& gemm, const float* parameters, float* gradients);
  int width(std::size_t layer) const { return static_cast<int>(sizes_[layer]); }

  std::vector<std::int64_t> sizes_;
  int rows_;
  std::vector<std::int64_t> weight_offset_, bias_offset_;
  std::vector<float> input_, input_gradient_;
  std::vector<std::vector<float>> activations_, gradients_;  // layer l: [rows, 2·sizes[l+1]]
};

}  // namespace etank::rl
