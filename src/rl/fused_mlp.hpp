#pragma once
// The elementwise and row-wise pieces of a hand-written MLP pass, on raw row-major float arrays (the products
// themselves go to BLAS, rl/blas_gemm.hpp). Each is one pass over its data and allocates nothing.
#include <cstdint>

namespace etank::rl::mlp {

// x[r, j] += bias[j] for every row, then (if relu) x = max(x, 0). `columns` = the row length of x.
void add_bias(float* x, const float* bias, std::int64_t rows, std::int64_t columns, bool relu);

// bias_gradient[j] = Σ_r gradient[r, j] (the gradient of a bias broadcast over the rows).
void column_sums(const float* gradient, std::int64_t rows, std::int64_t columns, float* bias_gradient);

// gradient *= (activation > 0): ReLU's backward from its output, as torch's threshold_backward.
void relu_backward(float* gradient, const float* activation, std::int64_t count);

// destination[r, 0..columns) = source[r, 0..columns) for row strides of each.
void copy_columns(const float* source, std::int64_t source_stride, float* destination, std::int64_t destination_stride,
                  std::int64_t rows, std::int64_t columns);

}  // namespace etank::rl::mlp
