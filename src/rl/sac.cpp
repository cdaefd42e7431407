#include "rl/sac.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>

#include "io/error.hpp"
#include "rl/learner_state.hpp"

namespace etank::rl {
namespace {

// Temporarily turns off gradients of a module's parameters (the critic during the actor loss).
class FrozenParameters {
 public:
  explicit FrozenParameters(torch::nn::Module& module) : parameters_(module.parameters()) {
    for (auto& p : parameters_) p.requires_grad_(false);
  }
  ~FrozenParameters() {
    for (auto& p : parameters_) p.requires_grad_(true);
  }
  FrozenParameters(const FrozenParameters&) = delete;
  FrozenParameters& operator=(const FrozenParameters&) = delete;

 private:
  std::vector<torch::Tensor> parameters_;
};

// torch::optim keys per-parameter state by the parameter's TensorImpl address, as text.
std::string adam_key(const torch::Tensor& parameter) { return c10::guts::to_string(parameter.unsafeGetTensorImpl()); }

using OptimizerEntry = std::pair<const char*, torch::optim::Adam*>;

}  // namespace

std::vector<std::int64_t> critic_sizes(const SacSettings& settings) {
  std::vector<std::int64_t> sizes{settings.actor.observation_size + settings.actor.action_size};
  sizes.insert(sizes.end(), settings.critic_hidden.begin(), settings.critic_hidden.end());
  sizes.push_back(1);
  return sizes;
}

torch::Tensor soft_bellman_target(const torch::Tensor& rewards, const torch::Tensor& continues,
                                  const torch::Tensor& next_q, const torch::Tensor& next_log_prob, double alpha,
                                  double gamma) {
  return rewards + gamma * continues * (next_q - alpha * next_log_prob);
}

void set_learning_rate(torch::optim::Adam& optimizer, double learning_rate) {
  for (auto& group : optimizer.param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(learning_rate);
}

SacLearner::SacLearner(SacSettings settings, std::uint64_t seed)
    : settings_(std::move(settings)),
      generator_(at::make_generator<at::CPUGeneratorImpl>(seed)),
      actor_(settings_.actor),
      critic_(critic_sizes(settings_)),
      critic_target_(critic_sizes(settings_)),
      log_alpha_(torch::full({1}, std::log(settings_.initial_alpha)).set_requires_grad(true)) {
  actor_->initialise(generator_);
  critic_->initialise(generator_);
  {
    torch::NoGradGuard no_grad;
    const auto online = critic_->parameters();
    auto target = critic_target_->parameters();
    for (std::size_t i = 0; i < online.size(); ++i) {
      target[i].copy_(online[i]);
      target[i].requires_grad_(false);
    }
  }
  actor_optimizer_ = std::make_unique<torch::optim::Adam>(actor_->parameters(), torch::optim::AdamOptions(1e-3));
  critic_optimizer_ = std::make_unique<torch::optim::Adam>(critic_->parameters(), torch::optim::AdamOptions(1e-3));
  alpha_optimizer_ = std::make_unique<torch::optim::Adam>(std::vector<torch::Tensor>{log_alpha_},
                                                          torch::optim::AdamOptions(1e-3));
  batch_ = make_sac_batch(settings_);
  noise_ = torch::zeros(noise_shape());
}

SacBatch make_sac_batch(const SacSettings& settings) {
  const std::int64_t batch = settings.batch_size, obs = settings.actor.observation_size,
                     act = settings.actor.action_size;
  return {torch::zeros({2 * batch, obs}), torch::zeros({batch, act}), torch::zeros({batch, 1}),
          torch::ones({batch, 1})};
}

double SacLearner::alpha() const { return std::exp(log_alpha_.item<double>()); }

BatchView SacLearner::batch() {
  return {batch_.observations.data_ptr<float>(), batch_.actions.data_ptr<float>(), batch_.rewards.data_ptr<float>(),
          batch_.continues.data_ptr<float>(), static_cast<std::size_t>(settings_.batch_size)};
}

void SacLearner::act(std::span<const float> observation, std::span<const float> noise, bool deterministic,
                     std::span<float> action) {
  assert(static_cast<std::int64_t>(observation.size()) == settings_.actor.observation_size);
  assert(static_cast<std::int64_t>(action.size()) == settings_.actor.action_size);
  torch::NoGradGuard no_grad;
  // The spans are the caller's buffers: wrapped, not copied (from_blob never writes through a const input).
  const torch::Tensor input =
      torch::from_blob(const_cast<float*>(observation.data()), {1, settings_.actor.observation_size});
  const auto noise_shape = actor_->noise_shape(1);
  const torch::Tensor exploration = torch::from_blob(const_cast<float*>(noise.data()), noise_shape);
  const torch::Tensor out = actor_->act(input, exploration, deterministic);
  const float* values = out.data_ptr<float>();
  std::copy(values, values + action.size(), action.begin());
}

void SacLearner::exploration_std(std::span<float> sigma) {
  assert(settings_.actor.gsde);
  torch::NoGradGuard no_grad;
  const torch::Tensor std = actor_->gsde_std().contiguous();
  assert(static_cast<std::size_t>(std.numel()) == sigma.size());
  std::copy(std.data_ptr<float>(), std.data_ptr<float>() + sigma.size(), sigma.begin());
}

UpdateStats SacLearner::update(double actor_lr, double critic_lr) {
  {
    torch::NoGradGuard no_grad;
    noise_.normal_(0.0, 1.0, generator_);
  }
  return update_with_noise(noise_, actor_lr, critic_lr);
}

UpdateStats SacLearner::update_with_noise(const torch::Tensor& unit_noise, double actor_lr, double critic_lr) {
  const std::int64_t batch = settings_.batch_size;
  const torch::Tensor observations = batch_.observations.narrow(0, 0, batch);
  const torch::Tensor next_observations = batch_.observations.narrow(0, batch, batch);
  const bool gsde = settings_.actor.gsde;
  const torch::Tensor obs_noise = gsde ? unit_noise : unit_noise.narrow(0, 0, batch);
  const torch::Tensor next_noise = gsde ? unit_noise : unit_noise.narrow(0, batch, batch);
  set_learning_rate(*actor_optimizer_, actor_lr);
  set_learning_rate(*alpha_optimizer_, actor_lr);
  set_learning_rate(*critic_optimizer_, critic_lr);

  // ã ~ π(·|s) with gradients (actor loss); a' ~ π(·|s') without (target), same exploration matrix.
  const ActorImpl::Sample pi = actor_->sample(observations, obs_noise);
  UpdateStats stats;
  stats.alpha = alpha();
  stats.entropy = -pi.log_prob.mean().item<double>();

  // Entropy coefficient.
  const torch::Tensor alpha_loss = -(log_alpha_ * (pi.log_prob.detach() + settings_.target_entropy)).mean();
  alpha_optimizer_->zero_grad();
  alpha_loss.backward();
  alpha_optimizer_->step();

  // Target, no graph at all.
  torch::Tensor target;
  {
    torch::NoGradGuard no_grad;
    const ActorImpl::Sample next = actor_->sample(next_observations, next_noise);
    const torch::Tensor next_q = std::get<0>(critic_target_->forward(next_observations, next.action).min(0));
    target = soft_bellman_target(batch_.rewards, batch_.continues, next_q, next.log_prob.view({batch, 1}), stats.alpha,
                                 settings_.gamma);
  }

  // Critic step: both critics in one batched forward; the target broadcasts over them.
  const torch::Tensor q = critic_->forward(observations, batch_.actions);
  const torch::Tensor critic_loss = 0.5 * (q - target.unsqueeze(0)).square().mean({1, 2}).sum();
  critic_optimizer_->zero_grad();
  critic_loss.backward();
  critic_optimizer_->step();
  stats.critic_loss = critic_loss.item<double>();

  // Actor step against the updated critics, whose parameters get no gradients here.
  torch::Tensor actor_loss;
  {
    FrozenParameters frozen(*critic_);
    const torch::Tensor q_pi = std::get<0>(critic_->forward(observations, pi.action).min(0)).view({batch});
    actor_loss = (stats.alpha * pi.log_prob - q_pi).mean();
    actor_optimizer_->zero_grad();
    actor_loss.backward();
  }
  actor_optimizer_->step();
  stats.actor_loss = actor_loss.item<double>();

  updates_ += 1;
  if (updates_ % settings_.target_update_period == 0) {
    torch::NoGradGuard no_grad;
    const auto online = critic_->parameters();
    auto targets = critic_target_->parameters();
    for (std::size_t i = 0; i < online.size(); ++i) targets[i].mul_(1.0 - settings_.tau).add_(online[i], settings_.tau);
  }
  return stats;
}

std::map<std::string, torch::Tensor> SacLearner::state() const {
  std::map<std::string, torch::Tensor> state;
  for (const auto& [module_name, module] :
       {std::pair<std::string, const torch::nn::Module*>{"actor", actor_.get()}, {"critic", critic_.get()},
        {"critic_target", critic_target_.get()}})
    for (const auto& item : module->named_parameters()) state[module_name + "." + item.key()] = item.value().detach();
  state["log_alpha"] = log_alpha_.detach();
  state["generator"] = generator_.get_state();
  state["updates"] = torch::tensor({updates_}, torch::kInt64);
  for (const auto& [name, optimizer] : {OptimizerEntry{"actor_adam", actor_optimizer_.get()},
                                        OptimizerEntry{"critic_adam", critic_optimizer_.get()},
                                        OptimizerEntry{"alpha_adam", alpha_optimizer_.get()}}) {
    const auto& params = optimizer->param_groups().at(0).params();
    for (std::size_t i = 0; i < params.size(); ++i) {
      const auto found = optimizer->state().find(adam_key(params[i]));
      if (found == optimizer->state().end()) continue;  // no step taken yet
      const auto& adam = static_cast<const torch::optim::AdamParamState&>(*found->second);
      const std::string prefix = fmt::format("{}.{}.", name, i);
      state[prefix + "m"] = adam.exp_avg();
      state[prefix + "v"] = adam.exp_avg_sq();
      state[prefix + "step"] = torch::tensor({adam.step()}, torch::kInt64);
    }
  }
  return state;
}

void SacLearner::load_state(const std::map<std::string, torch::Tensor>& state) {
  auto entry = [&](const std::string& name, const torch::Tensor& like) -> const torch::Tensor& {
    return checked_entry(state, name, like);
  };
  torch::NoGradGuard no_grad;
  for (const auto& [module_name, module] :
       {std::pair<std::string, torch::nn::Module*>{"actor", actor_.get()}, {"critic", critic_.get()},
        {"critic_target", critic_target_.get()}})
    for (auto& item : module->named_parameters()) item.value().copy_(entry(module_name + "." + item.key(), item.value()));
  log_alpha_.copy_(entry("log_alpha", log_alpha_));
  updates_ = entry("updates", torch::zeros({1}, torch::kInt64)).item<std::int64_t>();
  const auto generator = state.find("generator");
  if (generator == state.end()) throw UserError("checkpoint: missing entry 'generator'");
  generator_.set_state(generator->second);
  for (const auto& [name, optimizer] : {OptimizerEntry{"actor_adam", actor_optimizer_.get()},
                                        OptimizerEntry{"critic_adam", critic_optimizer_.get()},
                                        OptimizerEntry{"alpha_adam", alpha_optimizer_.get()}}) {
    const auto& params = optimizer->param_groups().at(0).params();
    for (std::size_t i = 0; i < params.size(); ++i) {
      const std::string prefix = fmt::format("{}.{}.", name, i);
      if (!state.count(prefix + "step")) continue;  // saved before the first step
      auto adam = std::make_unique<torch::optim::AdamParamState>();
      adam->step(entry(prefix + "step", torch::zeros({1}, torch::kInt64)).item<std::int64_t>());
      adam->exp_avg(entry(prefix + "m", params[i]).clone());
      adam->exp_avg_sq(entry(prefix + "v", params[i]).clone());
      optimizer->state()[adam_key(params[i])] = std::move(adam);
    }
  }
}

}  // namespace etank::rl
