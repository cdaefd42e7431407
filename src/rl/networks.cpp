#include "rl/networks.hpp"

#include <fmt/format.h>

#include <cmath>

#include "rl/distributions.hpp"

namespace etank::rl {
namespace {

void init_uniform(torch::Tensor& tensor, std::int64_t fan_in, at::Generator& generator) {
  const double bound = 1.0 / std::sqrt(static_cast<double>(fan_in));
  tensor.uniform_(-bound, bound, generator);
}

void init_linear(torch::nn::Linear& linear, at::Generator& generator) {
  const std::int64_t fan_in = linear->weight.size(1);
  init_uniform(linear->weight, fan_in, generator);
  init_uniform(linear->bias, fan_in, generator);
}

}  // namespace

ActorImpl::ActorImpl(ActorShape shape) : shape_(std::move(shape)) {
  std::int64_t in = shape_.observation_size;
  for (std::size_t l = 0; l < shape_.hidden.size(); ++l) {
    trunk_.push_back(register_module("trunk" + std::to_string(l), torch::nn::Linear(in, shape_.hidden[l])));
    in = shape_.hidden[l];
  }
  mean_ = register_module("mean", torch::nn::Linear(in, shape_.action_size));
  if (shape_.gsde) {
    log_std_ = register_parameter("log_std", torch::full({in, shape_.full_std ? shape_.action_size : 1},
                                                          shape_.log_std_init));
  } else {
    log_std_head_ = register_module("log_std_head", torch::nn::Linear(in, shape_.action_size));
  }
}

void ActorImpl::initialise(at::Generator& generator) {
  torch::NoGradGuard no_grad;
  for (auto& linear : trunk_) init_linear(linear, generator);
  init_linear(mean_, generator);
  if (shape_.gsde) log_std_.fill_(shape_.log_std_init);
  else init_linear(log_std_head_, generator);
}

std::vector<std::int64_t> ActorImpl::noise_shape(std::int64_t rows) const {
  if (shape_.gsde) return {feature_size(), shape_.action_size};
  return {rows, shape_.action_size};
}

torch::Tensor ActorImpl::features(const torch::Tensor& observations) {
  torch::Tensor x = observations;
  for (auto& linear : trunk_) x = torch::relu(linear(x));
  return x;
}

torch::Tensor ActorImpl::mean(const torch::Tensor& features) {
  const torch::Tensor mu = mean_(features);
  return shape_.gsde ? torch::hardtanh(mu, -kGsdeMeanClip, kGsdeMeanClip) : mu;
}

torch::Tensor ActorImpl::log_std_of(const torch::Tensor& features) {
  return log_std_head_(features).clamp(kLogStdMin, kLogStdMax);
}

torch::Tensor ActorImpl::gsde_std() {
  return gsde_std_from(log_std_, shape_.use_expln).expand({feature_size(), shape_.action_size});
}

ActorImpl::Sample ActorImpl::sample(const torch::Tensor& observations, const torch::Tensor& unit_noise) {
  const torch::Tensor z = features(observations);
  const torch::Tensor mu = mean(z);
  if (shape_.gsde) {
    const torch::Tensor std = gsde_std();
    const torch::Tensor noise_features = shape_.learn_features ? z : z.detach();
    const torch::Tensor noise = noise_features.mm(std * unit_noise);  // ε = z·W, W = σ ⊙ ξ
    const torch::Tensor pre_squash = mu + noise;
    const torch::Tensor action = torch::tanh(pre_squash);
    return {action, gsde_log_prob(noise, noise_features, std) + squash_correction(action)};
  }
  const torch::Tensor log_std = log_std_of(z);
  const torch::Tensor pre_squash = mu + torch::exp(log_std) * unit_noise;
  const torch::Tensor action = torch::tanh(pre_squash);
  return {action, diagonal_gaussian_log_prob(unit_noise, log_std) + squash_correction(action)};
}

torch::Tensor ActorImpl::act(const torch::Tensor& observations, const torch::Tensor& exploration, bool deterministic) {
  const torch::Tensor z = features(observations);
  const torch::Tensor mu = mean(z);
  if (deterministic) return torch::tanh(mu);
  if (shape_.gsde) return torch::tanh(mu + z.mm(exploration));
  return torch::tanh(mu + torch::exp(log_std_of(z)) * exploration);
}

TwinCriticImpl::TwinCriticImpl(std::vector<std::int64_t> sizes) {
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    weights_.push_back(register_parameter(fmt::format("w{}", l), torch::zeros({2, sizes[l], sizes[l + 1]})));
    biases_.push_back(register_parameter(fmt::format("b{}", l), torch::zeros({2, 1, sizes[l + 1]})));
  }
}

void TwinCriticImpl::initialise(at::Generator& generator) {
  torch::NoGradGuard no_grad;
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    init_uniform(weights_[l], weights_[l].size(1), generator);
    init_uniform(biases_[l], weights_[l].size(1), generator);
  }
}

torch::Tensor TwinCriticImpl::forward(const torch::Tensor& observations, const torch::Tensor& actions) {
  const torch::Tensor input = torch::cat({observations, actions}, 1);
  // A real copy, not a stride-0 view: CPU bmm takes its BLAS path only for dense batches.
  torch::Tensor x = input.unsqueeze(0).expand({2, input.size(0), input.size(1)}).contiguous();
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    x = torch::baddbmm(biases_[l], x, weights_[l]);
    if (l + 1 < weights_.size()) x = torch::relu(x);
  }
  return x;
}

}  // namespace etank::rl
