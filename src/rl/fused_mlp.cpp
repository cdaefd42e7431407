#include "rl/fused_mlp.hpp"

#include <algorithm>

namespace etank::rl::mlp {

void add_bias(float* x, const float* bias, std::int64_t rows, std::int64_t columns, bool relu) {
  for (std::int64_t r = 0; r < rows; ++r) {
    float* row = x + r * columns;
    if (relu) {
      for (std::int64_t j = 0; j < columns; ++j) row[j] = std::max(row[j] + bias[j], 0.0f);
    } else {
      for (std::int64_t j = 0; j < columns; ++j) row[j] += bias[j];
    }
  }
}

void column_sums(const float* gradient, std::int64_t rows, std::int64_t columns, float* bias_gradient) {
  std::fill(bias_gradient, bias_gradient + columns, 0.0f);
  for (std::int64_t r = 0; r < rows; ++r) {
    const float* row = gradient + r * columns;
    for (std::int64_t j = 0; j < columns; ++j) bias_gradient[j] += row[j];
  }
}

void relu_backward(float* gradient, const float* activation, std::int64_t count) {
  for (std::int64_t i = 0; i < count; ++i) gradient[i] = activation[i] > 0.0f ? gradient[i] : 0.0f;
}

void copy_columns(const float* source, std::int64_t source_stride, float* destination, std::int64_t destination_stride,
                  std::int64_t rows, std::int64_t columns) {
  for (std::int64_t r = 0; r < rows; ++r)
    std::copy(source + r * source_stride, source + r * source_stride + columns, destination + r * destination_stride);
}

}  // namespace etank::rl::mlp
