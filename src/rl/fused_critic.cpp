#include "rl/fused_critic.hpp"

#include <fmt/format.h>

#include "rl/fused_mlp.hpp"

namespace etank::rl {

FusedTwinCritic::FusedTwinCritic(std::vector<std::int64_t> sizes, std::int64_t rows, const FlatParameters& layout)
    : sizes_(std::move(sizes)),
      rows_(static_cast<int>(rows)),
      input_(static_cast<std::size_t>(rows * sizes_[0])),
      input_gradient_(input_.size()) {
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    weight_offset_.push_back(layout.offset_of(fmt::format("w{}", l)));
    bias_offset_.push_back(layout.offset_of(fmt::format("b{}", l)));
    activations_.emplace_back(static_cast<std::size_t>(rows * 2 * sizes_[l + 1]));
    gradients_.emplace_back(activations_.back().size());
  }
}

void FusedTwinCritic::forward(const Gemm& gemm, const float* parameters) {
  const std::size_t layers = activations_.size();
  const int in = width(0), out0 = width(1);
  gemm({false, false, rows_, 2 * out0, in, input_.data(), in, parameters + weight_offset_[0], 2 * out0, 0.0f,
        activations_[0].data(), 2 * out0});
  mlp::add_bias(activations_[0].data(), parameters + bias_offset_[0], rows_, 2 * out0, layers > 1);
  for (std::size_t l = 1; l < layers; ++l) {
    const int n_in = width(l), n_out = width(l + 1);
    for (int k = 0; k < 2; ++k)
      gemm({false, false, rows_, n_out, n_in, activations_[l - 1].data() + k * n_in, 2 * n_in,
            parameters + weight_offset_[l] + k * n_in * n_out, n_out, 0.0f, activations_[l].data() + k * n_out,
            2 * n_out});
    mlp::add_bias(activations_[l].data(), parameters + bias_offset_[l], rows_, 2 * n_out, l + 1 < layers);
  }
}

void FusedTwinCritic::backward_deep_layers(const Gemm& gemm, const float* parameters, float* gradients) {
  for (std::size_t l = activations_.size() - 1; l >= 1; --l) {
    const int n_in = width(l), n_out = width(l + 1);
    const float* g = gradients_[l].data();
    if (gradients != nullptr) {
      for (int k = 0; k < 2; ++k)  // dW_k = h_kᵀ · g_k
        gemm({true, false, n_in, n_out, rows_, activations_[l - 1].data() + k * n_in, 2 * n_in, g + k * n_out,
              2 * n_out, 0.0f, gradients + weight_offset_[l] + k * n_in * n_out, n_out});
      mlp::column_sums(g, rows_, 2 * n_out, gradients + bias_offset_[l]);
    }
    for (int k = 0; k < 2; ++k)  // dh_k = g_k · W_kᵀ
      gemm({false, true, rows_, n_in, n_out, g + k * n_out, 2 * n_out, parameters + weight_offset_[l] + k * n_in * n_out,
            n_out, 0.0f, gradients_[l - 1].data() + k * n_in, 2 * n_in});
    mlp::relu_backward(gradients_[l - 1].data(), activations_[l - 1].data(), rows_ * 2 * n_in);
  }
}

void FusedTwinCritic::backward_parameters(const Gemm& gemm, const float* parameters, float* gradients) {
  backward_deep_layers(gemm, parameters, gradients);
  const int in = width(0), out0 = width(1);
  gemm({true, false, in, 2 * out0, rows_, input_.data(), in, gradients_[0].data(), 2 * out0, 0.0f,
        gradients + weight_offset_[0], 2 * out0});
  mlp::column_sums(gradients_[0].data(), rows_, 2 * out0, gradients + bias_offset_[0]);
}

void FusedTwinCritic::backward_input(const Gemm& gemm, const float* parameters) {
  backward_deep_layers(gemm, parameters, nullptr);
  // Both critics at once: [g₁ | g₂] · [W₀₁ | W₀₂]ᵀ = g₁W₀₁ᵀ + g₂W₀₂ᵀ.
  const int in = width(0), out0 = width(1);
  gemm({false, true, rows_, in, 2 * out0, gradients_[0].data(), 2 * out0, parameters + weight_offset_[0], 2 * out0,
        0.0f, input_gradient_.data(), in});
}

}  // namespace etank::rl
