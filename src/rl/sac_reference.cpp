#include "rl/sac_reference.hpp"

#include <cmath>

#include "rl/distributions.hpp"

namespace etank::rl {
namespace {

// Builds Linear+ReLU layers from an Mlp's [in, out] weights (nn.Linear stores [out, in]).
torch::nn::Sequential sequential_from(const Mlp& mlp, bool relu_output) {
  torch::nn::Sequential net;
  for (std::size_t l = 0; l < mlp.layers(); ++l) {
    torch::nn::Linear linear(mlp.weight(l).size(0), mlp.weight(l).size(1));
    torch::NoGradGuard no_grad;
    linear->weight.copy_(mlp.weight(l).t());
    linear->bias.copy_(mlp.bias(l));
    net->push_back(linear);
    if (l + 1 < mlp.layers() || relu_output) net->push_back(torch::nn::ReLU());
  }
  return net;
}

// Flattens Linear layers back into the Mlp layout (W as [in, out], then b).
void append_flat(torch::nn::Sequential& net, std::vector<torch::Tensor>& parts) {
  for (auto& module : net->children())
    if (auto* linear = module->as<torch::nn::Linear>()) {
      parts.push_back(linear->weight.detach().t().contiguous().view(-1));
      parts.push_back(linear->bias.detach().view(-1));
    }
}

std::vector<torch::Tensor> parameters_of(std::initializer_list<torch::nn::Sequential*> nets) {
  std::vector<torch::Tensor> all;
  for (auto* net : nets)
    for (auto& p : (*net)->parameters()) all.push_back(p);
  return all;
}

}  // namespace

ReferenceSac::ReferenceSac(const SacLearner& learner) : settings_(learner.settings()) {
  // Rebuild the learner's exact networks from its flat tensors.
  const SquashedActor& actor = learner.actor();
  trunk_ = sequential_from(actor.trunk(), true);
  const Mlp& mean = actor.mean_head();
  mean_ = torch::nn::Linear(mean.weight(0).size(0), mean.weight(0).size(1));
  {
    torch::NoGradGuard no_grad;
    mean_->weight.copy_(mean.weight(0).t());
    mean_->bias.copy_(mean.bias(0));
  }
  std::vector<torch::Tensor> actor_parameters = trunk_->parameters();
  actor_parameters.push_back(mean_->weight);
  actor_parameters.push_back(mean_->bias);
  if (settings_.actor.gsde) {
    log_std_ = actor.log_std().detach().clone().set_requires_grad(true);
    actor_parameters.push_back(log_std_);
  } else {
    const std::int64_t offset = SquashedActor::parameter_count(settings_.actor) -
                                Mlp::parameter_count({actor.feature_size(), settings_.actor.action_size});
    const std::int64_t features = actor.feature_size(), actions = settings_.actor.action_size;
    log_std_head_ = torch::nn::Linear(features, actions);
    torch::NoGradGuard no_grad;
    const torch::Tensor flat = learner.actor_parameters();
    log_std_head_->weight.copy_(flat.narrow(0, offset, features * actions).view({features, actions}).t());
    log_std_head_->bias.copy_(flat.narrow(0, offset + features * actions, actions));
    actor_parameters.push_back(log_std_head_->weight);
    actor_parameters.push_back(log_std_head_->bias);
  }
  // Critics: rebuild from the flat layout via temporary Mlp views.
  const auto sizes = critic_sizes(settings_);
  const std::int64_t count = Mlp::parameter_count(sizes);
  torch::Tensor critic = learner.critic_parameters().clone(), target = learner.target_parameters().clone();
  torch::Tensor unused = torch::zeros_like(critic);
  q1_ = sequential_from(Mlp(sizes, false, critic, unused, 0, 1), false);
  q2_ = sequential_from(Mlp(sizes, false, critic, unused, count, 1), false);
  q1_target_ = sequential_from(Mlp(sizes, false, target, unused, 0, 1), false);
  q2_target_ = sequential_from(Mlp(sizes, false, target, unused, count, 1), false);
  log_alpha_ = learner.log_alpha().detach().clone().set_requires_grad(true);

  actor_optimizer_ = std::make_unique<torch::optim::Adam>(actor_parameters, torch::optim::AdamOptions(1e-3));
  critic_optimizer_ =
      std::make_unique<torch::optim::Adam>(parameters_of({&q1_, &q2_}), torch::optim::AdamOptions(1e-3));
  alpha_optimizer_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{log_alpha_},
                                                          torch::optim::AdamOptions(1e-3));
}

torch::Tensor ReferenceSac::q(torch::nn::Sequential& critic, const torch::Tensor& obs, const torch::Tensor& act) {
  return critic->forward(torch::cat({obs, act}, 1));
}

ReferenceSac::Sample ReferenceSac::sample(const torch::Tensor& observations, const torch::Tensor& unit_noise,
                                          const torch::Tensor& matrix) {
  const torch::Tensor z = trunk_->forward(observations);
  torch::Tensor u, gaussian_log_prob;
  if (settings_.actor.gsde) {
    const torch::Tensor features = settings_.actor.learn_features ? z : z.detach();
    const torch::Tensor std = torch::ones({z.size(1), settings_.actor.action_size}) *
                              (settings_.actor.use_expln
                                   ? torch::where(log_std_ <= 0, torch::exp(log_std_), torch::log1p(log_std_.clamp_min(0)) + 1.0)
                                   : torch::exp(log_std_));
    const torch::Tensor mean = torch::hardtanh(mean_->forward(z), -kGsdeMeanClip, kGsdeMeanClip);
    const torch::Tensor noise = features.mm(matrix);
    const torch::Tensor variance = (features * features).mm(std * std) + kGsdeVarianceEpsilon;
    u = mean + noise;
    // Normal(μ, √var).log_prob(u), written out.
    gaussian_log_prob = (-(u - mean).square() / (2 * variance) - 0.5 * torch::log(variance) - kHalfLog2Pi).sum(1);
  } else {
    const torch::Tensor mean = mean_->forward(z);
    const torch::Tensor log_std = log_std_head_->forward(z).clamp(kLogStdMin, kLogStdMax);
    u = mean + torch::exp(log_std) * unit_noise;
    gaussian_log_prob = (-(u - mean).square() / (2 * torch::exp(2 * log_std)) - log_std - kHalfLog2Pi).sum(1);
  }
  const torch::Tensor action = torch::tanh(u);
  return {action, gaussian_log_prob - torch::log(1 - action.square() + kSquashEpsilon).sum(1)};
}

UpdateStats ReferenceSac::update_with_noise(const SacBatch& batch, const torch::Tensor& unit_noise, double actor_lr,
                                            double critic_lr) {
  const std::int64_t b = settings_.batch_size;
  const torch::Tensor obs = batch.observations.narrow(0, 0, b), next_obs = batch.observations.narrow(0, b, b);
  for (auto* optimizer : {actor_optimizer_.get(), alpha_optimizer_.get()})
    for (auto& group : optimizer->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(actor_lr);
  for (auto& group : critic_optimizer_->param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(critic_lr);

  // gSDE: one exploration matrix W = σ ⊙ ξ per gradient step (reparameterised: gradients reach log σ).
  torch::Tensor matrix, obs_noise = unit_noise, next_noise = unit_noise;
  if (settings_.actor.gsde) {
    const torch::Tensor std = torch::ones({unit_noise.size(0), unit_noise.size(1)}) *
                              (settings_.actor.use_expln
                                   ? torch::where(log_std_ <= 0, torch::exp(log_std_), torch::log1p(log_std_.clamp_min(0)) + 1.0)
                                   : torch::exp(log_std_));
    matrix = std * unit_noise;
  } else {
    obs_noise = unit_noise.narrow(0, 0, b);
    next_noise = unit_noise.narrow(0, b, b);
  }
  const Sample pi = sample(obs, obs_noise, matrix);
  UpdateStats stats;
  stats.entropy = -pi.log_prob.mean().item<double>();

  const torch::Tensor alpha_loss = -(log_alpha_ * (pi.log_prob + settings_.target_entropy).detach()).mean();
  const torch::Tensor alpha = torch::exp(log_alpha_.detach());
  stats.alpha = alpha.item<double>();
  alpha_optimizer_->zero_grad();
  alpha_loss.backward();
  alpha_optimizer_->step();

  torch::Tensor target;
  {
    torch::NoGradGuard no_grad;
    const Sample next = sample(next_obs, next_noise, settings_.actor.gsde ? matrix.detach() : matrix);
    const torch::Tensor next_q = torch::min(q(q1_target_, next_obs, next.action), q(q2_target_, next_obs, next.action));
    target = batch.rewards + settings_.gamma * batch.continues * (next_q - alpha * next.log_prob.view({b, 1}));
  }
  const torch::Tensor q1 = q(q1_, obs, batch.actions), q2 = q(q2_, obs, batch.actions);
  const torch::Tensor critic_loss = 0.5 * (torch::mse_loss(q1, target) + torch::mse_loss(q2, target));
  stats.critic_loss = critic_loss.item<double>();
  critic_optimizer_->zero_grad();
  critic_loss.backward();
  critic_optimizer_->step();

  const torch::Tensor min_q = torch::min(q(q1_, obs, pi.action), q(q2_, obs, pi.action));
  const torch::Tensor actor_loss = (alpha * pi.log_prob - min_q.view({b})).mean();
  stats.actor_loss = actor_loss.item<double>();
  actor_optimizer_->zero_grad();
  actor_loss.backward();
  actor_optimizer_->step();

  updates_ += 1;
  if (updates_ % settings_.target_update_period == 0) {
    torch::NoGradGuard no_grad;
    const auto online = parameters_of({&q1_, &q2_});
    const auto targets = parameters_of({&q1_target_, &q2_target_});
    for (std::size_t i = 0; i < online.size(); ++i)
      targets[i].mul_(1.0 - settings_.tau).add_(online[i], settings_.tau);
  }
  return stats;
}

torch::Tensor ReferenceSac::actor_parameters() const {
  std::vector<torch::Tensor> parts;
  auto trunk = trunk_;
  append_flat(trunk, parts);
  parts.push_back(mean_->weight.detach().t().contiguous().view(-1));
  parts.push_back(mean_->bias.detach().view(-1));
  if (settings_.actor.gsde) {
    parts.push_back(log_std_.detach().reshape(-1));
  } else {
    parts.push_back(log_std_head_->weight.detach().t().contiguous().view(-1));
    parts.push_back(log_std_head_->bias.detach().view(-1));
  }
  return torch::cat(parts);
}

torch::Tensor ReferenceSac::critic_parameters() const {
  std::vector<torch::Tensor> parts;
  auto q1 = q1_, q2 = q2_;
  append_flat(q1, parts);
  append_flat(q2, parts);
  return torch::cat(parts);
}

torch::Tensor ReferenceSac::target_parameters() const {
  std::vector<torch::Tensor> parts;
  auto q1 = q1_target_, q2 = q2_target_;
  append_flat(q1, parts);
  append_flat(q2, parts);
  return torch::cat(parts);
}

}  // namespace etank::rl
