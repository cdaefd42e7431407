#include "rl/flat_parameters.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace etank::rl {

FlatParameters::FlatParameters(torch::nn::Module& module, const std::set<std::string>& interleaved) {
  std::int64_t total = 0;
  auto named = module.named_parameters();
  for (const auto& item : named) {
    const torch::Tensor& p = item.value();
    const bool twin = interleaved.count(item.key()) > 0;
    if (twin && (p.dim() != 3 || p.size(0) != 2))
      throw std::logic_error(fmt::format("{} cannot be interleaved: not [2, r, c]", item.key()));
    parts_.push_back({item.key(), total, std::vector<std::int64_t>(p.sizes().begin(), p.sizes().end()), twin});
    total += p.numel();
  }
  values_ = torch::empty({total});
  torch::NoGradGuard no_grad;
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    torch::Tensor& parameter = named[parts_[i].name];
    torch::Tensor part = view_of(values_, i);
    part.copy_(parameter);
    parameter.set_data(part);  // the module's tensor now reads and writes the flat buffer
  }
}

std::int64_t FlatParameters::offset_of(const std::string& name) const {
  for (const Part& part : parts_)
    if (part.name == name) return part.offset;
  throw std::logic_error("no parameter named " + name);
}

torch::Tensor FlatParameters::view_of(const torch::Tensor& buffer, std::size_t index) const {
  const Part& part = parts_[index];
  std::int64_t numel = 1;
  for (std::int64_t s : part.sizes) numel *= s;
  const torch::Tensor flat = buffer.narrow(0, part.offset, numel);
  if (!part.interleaved) return flat.view(part.sizes);
  // Stored [r, 2, c]; seen as [2, r, c] with strides [c, 2c, 1].
  return flat.view({part.sizes[1], 2, part.sizes[2]}).permute({1, 0, 2});
}

FlatAdam::FlatAdam(std::int64_t size)
    : m_(torch::zeros({size})), v_(torch::zeros({size})), denominator_(torch::empty({size})) {}

void FlatAdam::step(torch::Tensor& parameters, const torch::Tensor& gradients, double learning_rate) {
  // torch/csrc/api/src/optim/adam.cpp (1.13), operation for operation.
  steps_ += 1;
  const double bias_correction1 = 1.0 - std::pow(kBeta1, static_cast<double>(steps_));
  const double bias_correction2 = 1.0 - std::pow(kBeta2, static_cast<double>(steps_));
  // The multiplier of add_, addcmul_ and addcdiv_ (their `alpha`/`value`) is passed as a Scalar to the kernel
  // itself, not wrapped in a tensor: those stay as torch's Adam writes them.
  m_.mul_(beta1_()).add_(gradients, 1.0 - kBeta1);
  v_.mul_(beta2_()).addcmul_(gradients, gradients, 1.0 - kBeta2);
  at::sqrt_out(denominator_, v_);
  denominator_.div_(bias_correction2_root_.set(std::sqrt(bias_correction2))).add_(epsilon_());
  parameters.addcdiv_(m_, denominator_, -learning_rate / bias_correction1);
}

void SoftUpdate::operator()(torch::Tensor& target, const torch::Tensor& online) const {
  target.mul_(keep_()).add_(online, tau_);
}

}  // namespace etank::rl
