#include "rl/sac_reference.hpp"

namespace etank::rl {

ReferenceSac::ReferenceSac(const SacLearner& learner) : settings_(learner.settings()), actor_(settings_.actor) {
  torch::NoGradGuard no_grad;
  const auto source = learner.actor()->parameters();
  auto copy = actor_->parameters();
  for (std::size_t i = 0; i < source.size(); ++i) copy[i].copy_(source[i]);
  std::vector<torch::Tensor> critic_parameters;
  for (int k = 0; k < 2; ++k)
    for (bool target : {false, true}) {
      const TwinCritic& twin = target ? learner.critic_target() : learner.critic();
      auto& net = target ? q_target_[k] : q_[k];
      auto& linears = target ? target_linears_[k] : linears_[k];
      net = torch::nn::Sequential();
      for (std::size_t l = 0; l < twin->layers(); ++l) {
        torch::nn::Linear layer(twin->weight(l).size(1), twin->weight(l).size(2));
        layer->weight.copy_(twin->weight(l)[k].t());
        layer->bias.copy_(twin->bias(l)[k][0]);
        net->push_back(layer);
        linears.push_back(layer);
        if (l + 1 < twin->layers()) net->push_back(torch::nn::ReLU());
      }
      if (target) {
        for (auto& p : net->parameters()) p.requires_grad_(false);
      } else {
        for (auto& p : net->parameters()) critic_parameters.push_back(p);
      }
    }
  log_alpha_ = learner.log_alpha().detach().clone().set_requires_grad(true);
  actor_optimizer_ = std::make_unique<torch::optim::Adam>(actor_->parameters(), torch::optim::AdamOptions(1e-3));
  critic_optimizer_ = std::make_unique<torch::optim::Adam>(critic_parameters, torch::optim::AdamOptions(1e-3));
  alpha_optimizer_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{log_alpha_},
                                                          torch::optim::AdamOptions(1e-3));
}

torch::Tensor ReferenceSac::q(torch::nn::Sequential critic, const torch::Tensor& obs, const torch::Tensor& act) {
  return critic->forward(torch::cat({obs, act}, 1));
}

const torch::nn::Linear& ReferenceSac::linear(int k, std::size_t layer, bool target) const {
  return (target ? target_linears_[k] : linears_[k]).at(layer);
}

torch::Tensor ReferenceSac::critic_weight(int k, std::size_t layer, bool target) const {
  return linear(k, layer, target)->weight.detach().t();
}

torch::Tensor ReferenceSac::critic_bias(int k, std::size_t layer, bool target) const {
  return linear(k, layer, target)->bias.detach();
}

UpdateStats ReferenceSac::update_with_noise(const SacBatch& batch, const torch::Tensor& unit_noise, double actor_lr,
                                            double critic_lr) {
  const std::int64_t b = settings_.batch_size;
  const torch::Tensor obs = batch.observations.narrow(0, 0, b), next_obs = batch.observations.narrow(0, b, b);
  const bool gsde = settings_.actor.gsde;
  set_learning_rate(*actor_optimizer_, actor_lr);
  set_learning_rate(*alpha_optimizer_, actor_lr);
  set_learning_rate(*critic_optimizer_, critic_lr);

  const ActorImpl::Sample pi = actor_->sample(obs, gsde ? unit_noise : unit_noise.narrow(0, 0, b));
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
    const ActorImpl::Sample next = actor_->sample(next_obs, gsde ? unit_noise : unit_noise.narrow(0, b, b));
    const torch::Tensor next_q = torch::min(q(q_target_[0], next_obs, next.action), q(q_target_[1], next_obs, next.action));
    target = batch.rewards + settings_.gamma * batch.continues * (next_q - alpha * next.log_prob.view({b, 1}));
  }
  const torch::Tensor critic_loss =
      0.5 * (torch::mse_loss(q(q_[0], obs, batch.actions), target) + torch::mse_loss(q(q_[1], obs, batch.actions), target));
  stats.critic_loss = critic_loss.item<double>();
  critic_optimizer_->zero_grad();
  critic_loss.backward();
  critic_optimizer_->step();

  const torch::Tensor min_q = torch::min(q(q_[0], obs, pi.action), q(q_[1], obs, pi.action));
  const torch::Tensor actor_loss = (alpha * pi.log_prob - min_q.view({b})).mean();
  stats.actor_loss = actor_loss.item<double>();
  actor_optimizer_->zero_grad();
  actor_loss.backward();
  actor_optimizer_->step();

  updates_ += 1;
  if (updates_ % settings_.target_update_period == 0) {
    torch::NoGradGuard no_grad;
    for (int k = 0; k < 2; ++k) {
      const auto online = q_[k]->parameters();
      auto targets = q_target_[k]->parameters();
      for (std::size_t i = 0; i < online.size(); ++i) targets[i].mul_(1.0 - settings_.tau).add_(online[i], settings_.tau);
    }
  }
  return stats;
}

}  // namespace etank::rl
