#include "rl/mlp.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace etank::rl {

std::int64_t Mlp::parameter_count(const std::vector<std::int64_t>& sizes) {
  std::int64_t count = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) count += sizes[l] * sizes[l + 1] + sizes[l + 1];
  return count;
}

Mlp::Mlp(std::vector<std::int64_t> sizes, bool relu_output, const torch::Tensor& params, const torch::Tensor& grads,
         std::int64_t offset, std::int64_t max_rows)
    : sizes_(std::move(sizes)), relu_output_(relu_output) {
  assert(sizes_.size() >= 2);
  assert(params.is_contiguous() && params.numel() >= offset + parameter_count(sizes_));
  const auto options = torch::TensorOptions().dtype(torch::kFloat32);
  activations_.resize(sizes_.size());
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    const std::int64_t in = sizes_[l], out = sizes_[l + 1];
    weights_.push_back(params.narrow(0, offset, in * out).view({in, out}));
    grad_weights_.push_back(grads.narrow(0, offset, in * out).view({in, out}));
    offset += in * out;
    biases_.push_back(params.narrow(0, offset, out));
    grad_biases_.push_back(grads.narrow(0, offset, out));
    offset += out;
    activations_[l + 1] = torch::zeros({max_rows, out}, options);
    grad_buffers_.push_back(torch::zeros({max_rows, in}, options));
  }
  masked_.resize(weights_.size());
  for (std::size_t l = 0; l < weights_.size(); ++l) masked_[l] = torch::zeros({max_rows, sizes_[l + 1]}, options);
}

std::int64_t Mlp::max_width() const { return *std::max_element(sizes_.begin(), sizes_.end()); }

void Mlp::initialise(at::Generator& generator) {
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(sizes_[l]));
    weights_[l].uniform_(-bound, bound, generator);
    biases_[l].uniform_(-bound, bound, generator);
  }
}

torch::Tensor Mlp::forward(const torch::Tensor& input) {
  assert(input.dim() == 2 && input.size(1) == input_size());
  rows_ = input.size(0);
  input_ = input;
  torch::Tensor x = input;
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    torch::Tensor out = activations_[l + 1].narrow(0, 0, rows_);
    at::addmm_out(out, biases_[l], x, weights_[l]);
    if (relu_after(l)) out.clamp_min_(0.0f);
    x = out;
  }
  return x;
}

torch::Tensor Mlp::backward(const torch::Tensor& grad_output, bool accumulate_weight_grads, bool want_input_grad) {
  const std::int64_t rows = grad_output.size(0);
  assert(rows <= rows_ && grad_output.size(1) == output_size());
  torch::Tensor grad = grad_output;
  for (std::size_t l = weights_.size(); l-- > 0;) {
    if (relu_after(l)) {
      torch::Tensor masked = masked_[l].narrow(0, 0, rows);
      at::threshold_backward_out(masked, grad, activations_[l + 1].narrow(0, 0, rows), 0.0);
      grad = masked;
    }
    if (accumulate_weight_grads) {
      const torch::Tensor input = l == 0 ? input_.narrow(0, 0, rows) : activations_[l].narrow(0, 0, rows);
      grad_weights_[l].addmm_(input.t(), grad);
      grad_biases_[l].add_(grad.sum(0));
    }
    if (l == 0 && !want_input_grad) return {};
    torch::Tensor grad_input = grad_buffers_[l].narrow(0, 0, rows);
    at::mm_out(grad_input, grad, weights_[l].t());
    grad = grad_input;
  }
  return grad;
}

void Mlp::forward_row(const float* input, float* output, float* scratch) const {
  const std::int64_t width = max_width();
  const float* x = input;
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    const std::int64_t in = sizes_[l], out = sizes_[l + 1];
    const bool last = l + 1 == weights_.size();
    float* y = last ? output : scratch + (l % 2) * width;
    const float* w = weights_[l].data_ptr<float>();
    const float* b = biases_[l].data_ptr<float>();
    std::copy(b, b + out, y);
    for (std::int64_t i = 0; i < in; ++i) {
      const float xi = x[i];
      const float* row = w + i * out;
      for (std::int64_t j = 0; j < out; ++j) y[j] += xi * row[j];
    }
    if (relu_after(l))
      for (std::int64_t j = 0; j < out; ++j) y[j] = std::max(y[j], 0.0f);
    x = y;
  }
}

}  // namespace etank::rl
