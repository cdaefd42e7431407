#include "rl/sac.hpp"

#include <torch/torch.h>

#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "io/error.hpp"

namespace etank::rl {
namespace {

torch::Tensor flat_zeros(std::int64_t count) { return torch::zeros({count}, torch::kFloat32); }

std::string shape_text(const torch::Tensor& tensor) {
  std::vector<std::int64_t> sizes(tensor.sizes().begin(), tensor.sizes().end());
  return fmt::format("[{}]", fmt::join(sizes, ", "));
}

}  // namespace

std::vector<std::int64_t> critic_sizes(const SacSettings& settings) {
  std::vector<std::int64_t> sizes{settings.actor.observation_size + settings.actor.action_size};
  sizes.insert(sizes.end(), settings.critic_hidden.begin(), settings.critic_hidden.end());
  sizes.push_back(1);
  return sizes;
}

SacLearner::SacLearner(SacSettings settings, std::uint64_t seed)
    : settings_(std::move(settings)),
      generator_(at::make_generator<at::CPUGeneratorImpl>(seed)),
      actor_params_(flat_zeros(SquashedActor::parameter_count(settings_.actor))),
      actor_grads_(torch::zeros_like(actor_params_)),
      critic_params_(flat_zeros(2 * Mlp::parameter_count(critic_sizes(settings_)))),
      critic_grads_(torch::zeros_like(critic_params_)),
      target_params_(torch::zeros_like(critic_params_)),
      target_grads_(torch::zeros_like(critic_params_)),
      log_alpha_(torch::full({1}, std::log(settings_.initial_alpha), torch::kFloat32)),
      log_alpha_grad_(torch::zeros({1}, torch::kFloat32)),
      actor_(settings_.actor, actor_params_, actor_grads_, 2 * settings_.batch_size),
      critic1_(critic_sizes(settings_), false, critic_params_, critic_grads_, 0, settings_.batch_size),
      critic2_(critic_sizes(settings_), false, critic_params_, critic_grads_,
               Mlp::parameter_count(critic_sizes(settings_)), settings_.batch_size),
      target1_(critic_sizes(settings_), false, target_params_, target_grads_, 0, settings_.batch_size),
      target2_(critic_sizes(settings_), false, target_params_, target_grads_,
               Mlp::parameter_count(critic_sizes(settings_)), settings_.batch_size) {
  actor_.initialise(generator_);
  critic1_.initialise(generator_);
  critic2_.initialise(generator_);
  target_params_.copy_(critic_params_);
  actor_adam_ = AdamState::like(actor_params_);
  critic_adam_ = AdamState::like(critic_params_);
  alpha_adam_ = AdamState::like(log_alpha_);
  const std::int64_t batch = settings_.batch_size, obs = settings_.actor.observation_size,
                     act = settings_.actor.action_size;
  batch_.observations = torch::zeros({2 * batch, obs});
  batch_.actions = torch::zeros({batch, act});
  batch_.rewards = torch::zeros({batch, 1});
  batch_.continues = torch::ones({batch, 1});
  replay_input_ = torch::zeros({batch, obs + act});
  target_input_ = torch::zeros({batch, obs + act});
  policy_input_ = torch::zeros({batch, obs + act});
  noise_ = torch::zeros(actor_.noise_shape(2 * batch));
}

double SacLearner::alpha() const { return std::exp(log_alpha_.item<double>()); }

void SacLearner::copy_into_critic_input(torch::Tensor& input, const torch::Tensor& observations,
                                        const torch::Tensor& actions) {
  const std::int64_t obs = settings_.actor.observation_size;
  input.narrow(1, 0, obs).copy_(observations);
  input.narrow(1, obs, settings_.actor.action_size).copy_(actions);
}

UpdateStats SacLearner::update(double actor_lr, double critic_lr) {
  noise_.normal_(0.0, 1.0, generator_);
  return update_with_noise(noise_, actor_lr, critic_lr);
}

UpdateStats SacLearner::update_with_noise(const torch::Tensor& unit_noise, double actor_lr, double critic_lr) {
  torch::NoGradGuard no_autograd;
  const std::int64_t batch = settings_.batch_size;
  const torch::Tensor observations = batch_.observations.narrow(0, 0, batch);
  const torch::Tensor next_observations = batch_.observations.narrow(0, batch, batch);

  // One actor forward on [s; s'] with the same noise: ã for the actor loss, a' for the target.
  const SquashedActor::Sample sample = actor_.forward(batch_.observations, unit_noise);
  const torch::Tensor policy_actions = sample.action.narrow(0, 0, batch);
  const torch::Tensor log_prob = sample.log_prob.narrow(0, 0, batch);
  const torch::Tensor next_log_prob = sample.log_prob.narrow(0, batch, batch).view({batch, 1});
  UpdateStats stats;
  stats.alpha = alpha();
  stats.entropy = -log_prob.mean().item<double>();

  // Entropy coefficient: dL_α/dlog α = −mean(log π + H̄).
  log_alpha_grad_.fill_(-(log_prob.mean().item<double>() + settings_.target_entropy));
  adam_step(log_alpha_, log_alpha_grad_, alpha_adam_, actor_lr);

  // Target: y = r + γ (1 − terminated) (min Q̄(s', a') − α log π(a'|s')).
  copy_into_critic_input(target_input_, next_observations, sample.action.narrow(0, batch, batch));
  const torch::Tensor next_q = torch::min(target1_.forward(target_input_), target2_.forward(target_input_));
  const torch::Tensor target =
      batch_.rewards + settings_.gamma * batch_.continues * (next_q - stats.alpha * next_log_prob);

  // Critic step.
  copy_into_critic_input(replay_input_, observations, batch_.actions);
  const torch::Tensor error1 = critic1_.forward(replay_input_) - target;
  const torch::Tensor error2 = critic2_.forward(replay_input_) - target;
  stats.critic_loss = 0.5 * (error1.square().mean().item<double>() + error2.square().mean().item<double>());
  critic_grads_.zero_();
  critic1_.backward(error1 / static_cast<double>(batch), true, false);
  critic2_.backward(error2 / static_cast<double>(batch), true, false);
  adam_step(critic_params_, critic_grads_, critic_adam_, critic_lr);

  // Actor step against the updated critics: only dQ/da is needed from them.
  copy_into_critic_input(policy_input_, observations, policy_actions);
  const torch::Tensor q1 = critic1_.forward(policy_input_);
  const torch::Tensor q2 = critic2_.forward(policy_input_);
  stats.actor_loss = (stats.alpha * log_prob - torch::min(q1, q2).view({batch})).mean().item<double>();
  const torch::Tensor first_is_min = (q1 <= q2).to(torch::kFloat32);
  const double scale = -1.0 / static_cast<double>(batch);
  const std::int64_t obs = settings_.actor.observation_size, act = settings_.actor.action_size;
  torch::Tensor grad_action = critic1_.backward(first_is_min * scale, false, true).narrow(1, obs, act).clone();
  grad_action += critic2_.backward((1.0 - first_is_min) * scale, false, true).narrow(1, obs, act);
  actor_grads_.zero_();
  actor_.backward(grad_action, torch::full({batch}, stats.alpha / static_cast<double>(batch)));
  adam_step(actor_params_, actor_grads_, actor_adam_, actor_lr);

  updates_ += 1;
  if (updates_ % settings_.target_update_period == 0)
    target_params_.mul_(1.0 - settings_.tau).add_(critic_params_, settings_.tau);
  return stats;
}

std::map<std::string, torch::Tensor> SacLearner::state() const {
  std::map<std::string, torch::Tensor> state{
      {"actor", actor_params_},
      {"critic", critic_params_},
      {"critic_target", target_params_},
      {"log_alpha", log_alpha_},
      {"generator", generator_.get_state()},
      {"counters", torch::tensor({updates_, actor_adam_.step, critic_adam_.step, alpha_adam_.step}, torch::kInt64)}};
  for (const auto& [name, adam] : {std::pair{"actor", &actor_adam_}, std::pair{"critic", &critic_adam_},
                                   std::pair{"alpha", &alpha_adam_}}) {
    state[std::string(name) + ".adam_m"] = adam->exp_avg;
    state[std::string(name) + ".adam_v"] = adam->exp_avg_sq;
  }
  return state;
}

void SacLearner::load_state(const std::map<std::string, torch::Tensor>& state) {
  auto copy = [&](const std::string& name, torch::Tensor& into) {
    const auto found = state.find(name);
    if (found == state.end()) throw UserError(fmt::format("checkpoint: missing entry '{}'", name));
    if (found->second.sizes() != into.sizes() || found->second.scalar_type() != into.scalar_type())
      throw UserError(fmt::format("checkpoint: entry '{}' has shape {} but this configuration needs {}", name,
                                  shape_text(found->second), shape_text(into)));
    into.copy_(found->second);
  };
  torch::NoGradGuard no_autograd;
  copy("actor", actor_params_);
  copy("critic", critic_params_);
  copy("critic_target", target_params_);
  copy("log_alpha", log_alpha_);
  for (const auto& [name, adam] : {std::pair{"actor", &actor_adam_}, std::pair{"critic", &critic_adam_},
                                   std::pair{"alpha", &alpha_adam_}}) {
    copy(std::string(name) + ".adam_m", adam->exp_avg);
    copy(std::string(name) + ".adam_v", adam->exp_avg_sq);
  }
  torch::Tensor counters = torch::zeros({4}, torch::kInt64);
  copy("counters", counters);
  updates_ = counters[0].item<std::int64_t>();
  actor_adam_.step = counters[1].item<std::int64_t>();
  critic_adam_.step = counters[2].item<std::int64_t>();
  alpha_adam_.step = counters[3].item<std::int64_t>();
  const auto generator = state.find("generator");
  if (generator == state.end()) throw UserError("checkpoint: missing entry 'generator'");
  generator_.set_state(generator->second);
}

}  // namespace etank::rl
