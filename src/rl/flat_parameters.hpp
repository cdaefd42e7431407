#pragma once
// One network's parameters in one flat float32 buffer, and the Adam step and soft target update on such
// buffers: a handful of vectorised ATen operations per network instead of a handful per parameter tensor.
//
// The buffer is laid out from a torch module (its named_parameters, in order) and every parameter of the module
// is then pointed at its part of the buffer (Tensor::set_data): the module — what a checkpoint names, what
// TorchScript exports, what the autograd learner would hold — and the fused arithmetic see the same numbers,
// with no copy to keep in step.
#include <torch/torch.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace etank::rl {

class FlatParameters {
 public:
  // `interleaved`: names of [2, r, c] parameters (both critics of a layer) stored as [r, 2, c], so that one
  // GEMM with a [r, 2c] right-hand side computes the layer of both critics. Every other parameter is stored
  // contiguous in its own shape.
  FlatParameters(torch::nn::Module& module, const std::set<std::string>& interleaved = {});

  torch::Tensor& values() { return values_; }  // [size()]
  const torch::Tensor& values() const { return values_; }
  std::int64_t size() const { return values_.numel(); }
  std::size_t count() const { return parts_.size(); }
  const std::string& name(std::size_t index) const { return parts_[index].name; }
  // Where parameter `index` starts in any buffer of this layout (values, gradients, Adam moments).
  std::int64_t offset(std::size_t index) const { return parts_[index].offset; }
  std::int64_t offset_of(const std::string& name) const;
  // Parameter `index`'s shape and layout within `buffer` (a [size()] tensor of this layout).
  torch::Tensor view_of(const torch::Tensor& buffer, std::size_t index) const;

 private:
  struct Part {
    std::string name;
    std::int64_t offset;
    std::vector<std::int64_t> sizes;
    bool interleaved;
  };
  std::vector<Part> parts_;
  torch::Tensor values_;
};

// A scalar operand of an in-place ATen operation as a preallocated 0-dim float32 tensor. Tensor::mul_(Scalar),
// div_(Scalar) and add_(Scalar) wrap their double in a new 0-dim double tensor at every call and TensorIterator
// then copies it to float32: eight heap allocations per operation (measured, tests/rl/fused_allocation_test).
// With a float32 tensor operand the kernel and its arithmetic are the same (float32 ⊙ the value rounded to
// float32), without the allocations.
class ScalarOperand {
 public:
  explicit ScalarOperand(double value = 0.0) : tensor_(torch::full({}, value)) {}
  const torch::Tensor& operator()() const { return tensor_; }
  const torch::Tensor& set(double value) {
    tensor_.fill_(value);  // fill_ takes its Scalar by value: no wrapping
    return tensor_;
  }

 private:
  torch::Tensor tensor_;
};

// torch::optim::Adam's step (betas 0.9 / 0.999, eps 1e-8, no weight decay: the defaults both learners use),
// with the same operations in the same order, on a whole flat buffer at once. One step count for the buffer:
// every parameter of a network gets its gradient at every step. A step allocates nothing: see ScalarOperand.
class FlatAdam {
 public:
  explicit FlatAdam(std::int64_t size);
  void step(torch::Tensor& parameters, const torch::Tensor& gradients, double learning_rate);

  torch::Tensor& first_moment() { return m_; }
  const torch::Tensor& first_moment() const { return m_; }
  torch::Tensor& second_moment() { return v_; }
  const torch::Tensor& second_moment() const { return v_; }
  std::int64_t steps() const { return steps_; }
  void set_steps(std::int64_t steps) { steps_ = steps; }

 private:
  static constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kEpsilon = 1e-8;
  torch::Tensor m_, v_, denominator_;
  ScalarOperand beta1_{kBeta1}, beta2_{kBeta2}, epsilon_{kEpsilon}, bias_correction2_root_;
  std::int64_t steps_ = 0;
};

// target ← (1 − τ) target + τ online, in place: the Polyak update SacLearner does per tensor. Allocates nothing.
class SoftUpdate {
 public:
  explicit SoftUpdate(double tau) : tau_(tau), keep_(1.0 - tau) {}
  void operator()(torch::Tensor& target, const torch::Tensor& online) const;

 private:
  double tau_;
  ScalarOperand keep_;  // 1 − τ
};

}  // namespace etank::rl
