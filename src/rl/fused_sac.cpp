#include "rl/fused_sac.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>

#include "io/error.hpp"
#include "rl/fused_mlp.hpp"
#include "rl/learner_state.hpp"

namespace etank::rl {
namespace {

// Built and initialised in SacLearner's order (actor, then critic, from one generator), so that a seed gives
// both learners the same initial parameters.
Actor initialised_actor(const ActorShape& shape, at::Generator& generator) {
  Actor actor(shape);
  actor->initialise(generator);
  return actor;
}

TwinCritic initialised_critic(const std::vector<std::int64_t>& sizes, at::Generator& generator) {
  TwinCritic critic(sizes);
  critic->initialise(generator);
  return critic;
}

TwinCritic copy_of(const TwinCritic& online, const std::vector<std::int64_t>& sizes) {
  TwinCritic copy(sizes);
  torch::NoGradGuard no_grad;
  const auto from = online->parameters();
  auto to = copy->parameters();
  for (std::size_t i = 0; i < from.size(); ++i) to[i].copy_(from[i]);
  return copy;
}

float* data(torch::Tensor& tensor) { return tensor.data_ptr<float>(); }

// The interleaved layer-0 weight of the critics (see FusedTwinCritic).
const std::set<std::string> kTwinInterleaved = {"w0"};

}  // namespace

FusedSacLearner::FusedSacLearner(SacSettings settings, std::uint64_t seed)
    : settings_(std::move(settings)),
      generator_(at::make_generator<at::CPUGeneratorImpl>(seed)),
      actor_(initialised_actor(settings_.actor, generator_)),
      critic_(initialised_critic(critic_sizes(settings_), generator_)),
      critic_target_(copy_of(critic_, critic_sizes(settings_))),
      actor_flat_(*actor_),
      critic_flat_(*critic_, kTwinInterleaved),
      target_flat_(*critic_target_, kTwinInterleaved),
      actor_gradient_(torch::zeros({actor_flat_.size()})),
      critic_gradient_(torch::zeros({critic_flat_.size()})),
      actor_adam_(actor_flat_.size()),
      critic_adam_(critic_flat_.size()),
      alpha_adam_(1),
      soft_update_(settings_.tau),
      log_alpha_(torch::full({1}, std::log(settings_.initial_alpha))),
      log_alpha_gradient_(torch::zeros({1})),
      fused_actor_(settings_.actor, 2 * settings_.batch_size, actor_flat_),
      fused_critic_(critic_sizes(settings_), settings_.batch_size, critic_flat_),
      target_(static_cast<std::size_t>(settings_.batch_size)),
      action_gradient_(static_cast<std::size_t>(settings_.batch_size * settings_.actor.action_size)) {
  for (auto& p : critic_target_->parameters()) p.requires_grad_(false);
  batch_ = make_sac_batch(settings_);
  noise_ = torch::zeros(noise_shape());
}

double FusedSacLearner::alpha() const { return std::exp(log_alpha_.item<double>()); }

BatchView FusedSacLearner::batch() {
  return {data(batch_.observations), data(batch_.actions), data(batch_.rewards), data(batch_.continues),
          static_cast<std::size_t>(settings_.batch_size)};
}

void FusedSacLearner::act(std::span<const float> observation, std::span<const float> noise, bool deterministic,
                          std::span<float> action) {
  assert(static_cast<std::int64_t>(observation.size()) == settings_.actor.observation_size);
  assert(static_cast<std::int64_t>(action.size()) == settings_.actor.action_size);
  fused_actor_.act(gemm_, data(actor_flat_.values()), observation.data(), noise.data(), deterministic, action.data());
}

void FusedSacLearner::exploration_std(std::span<float> sigma) {
  assert(settings_.actor.gsde);
  assert(static_cast<std::int64_t>(sigma.size()) == settings_.actor.hidden.back() * settings_.actor.action_size);
  fused_actor_.exploration_std(data(actor_flat_.values()), sigma.data());
}

UpdateStats FusedSacLearner::update(double actor_lr, double critic_lr) {
  {
    torch::NoGradGuard no_grad;
    noise_.normal_(0.0, 1.0, generator_);
  }
  return update_with_noise(noise_, actor_lr, critic_lr);
}

std::vector<GemmCall> FusedSacLearner::record_update_products(double actor_lr, double critic_lr) {
  std::vector<GemmCall> calls;
  gemm_.record_into(&calls);
  update(actor_lr, critic_lr);
  gemm_.record_into(nullptr);
  return calls;
}

void FusedSacLearner::set_critic_input(const float* observations, const float* actions) {
  const std::int64_t b = settings_.batch_size, o = settings_.actor.observation_size, a = settings_.actor.action_size;
  mlp::copy_columns(observations, o, fused_critic_.input(), o + a, b, o);
  mlp::copy_columns(actions, a, fused_critic_.input() + o, o + a, b, a);
}

UpdateStats FusedSacLearner::update_with_noise(const torch::Tensor& unit_noise, double actor_lr, double critic_lr) {
  const std::int64_t b = settings_.batch_size, o = settings_.actor.observation_size, a = settings_.actor.action_size;
  assert(unit_noise.is_contiguous() && unit_noise.scalar_type() == torch::kFloat32);
  const float* xi = unit_noise.data_ptr<float>();
  const float* observations = data(batch_.observations);
  UpdateStats stats;
  stats.alpha = alpha();
  const auto alpha_f = static_cast<float>(stats.alpha);  // torch multiplies float tensors by it as a float

  // ã ~ π(·|s) and a' ~ π(·|s') in one pass of 2B rows (same parameters, same exploration matrix).
  fused_actor_.sample(gemm_, data(actor_flat_.values()), observations, xi, 2 * b);
  const float* log_probs = fused_actor_.log_probs();
  double log_prob_sum = 0.0;
  for (std::int64_t i = 0; i < b; ++i) log_prob_sum += log_probs[i];
  stats.entropy = -log_prob_sum / static_cast<double>(b);

  update_alpha(log_probs, actor_lr);
  set_critic_input(observations + b * o, fused_actor_.actions() + b * a);
  fused_critic_.forward(gemm_, data(target_flat_.values()));
  bellman_target(log_probs + b, alpha_f);
  stats.critic_loss = critic_step(critic_lr);
  stats.actor_loss = actor_step(xi, alpha_f, actor_lr);

  updates_ += 1;
  if (updates_ % settings_.target_update_period == 0)
    soft_update_(target_flat_.values(), critic_flat_.values());
  return stats;
}

void FusedSacLearner::update_alpha(const float* log_probs, double learning_rate) {
  // L_α = −mean(log α · (log π + H̄)) ⇒ dL_α/dlog α = −mean(log π + H̄).
  const std::int64_t b = settings_.batch_size;
  const auto target_entropy = static_cast<float>(settings_.target_entropy);
  double sum = 0.0;
  for (std::int64_t i = 0; i < b; ++i) sum += log_probs[i] + target_entropy;
  log_alpha_gradient_.fill_(-sum / static_cast<double>(b));
  alpha_adam_.step(log_alpha_, log_alpha_gradient_, learning_rate);
}

void FusedSacLearner::bellman_target(const float* next_log_probs, float alpha) {
  // y = r + γ (1 − terminated)(min_k Q̄_k(s', a') − α log π(a'|s')), in soft_bellman_target's float order.
  const float* q = fused_critic_.q();
  const float* rewards = data(batch_.rewards);
  const float* continues = data(batch_.continues);
  const auto gamma = static_cast<float>(settings_.gamma);
  for (std::int64_t i = 0; i < settings_.batch_size; ++i) {
    const float next_q = std::min(q[2 * i], q[2 * i + 1]);
    target_[i] = rewards[i] + (gamma * continues[i]) * (next_q - alpha * next_log_probs[i]);
  }
}

double FusedSacLearner::critic_step(double learning_rate) {
  // L_Q = ½ Σ_k mean_i (Q_k(s_i, a_i) − y_i)²  ⇒  dL_Q/dQ_ki = (½ / B) · 2 (Q_ki − y_i).
  const std::int64_t b = settings_.batch_size;
  set_critic_input(data(batch_.observations), data(batch_.actions));
  float* parameters = data(critic_flat_.values());
  fused_critic_.forward(gemm_, parameters);
  const float* q = fused_critic_.q();
  float* q_gradient = fused_critic_.q_gradient();
  const float half_mean = 0.5f / static_cast<float>(b);
  double squares = 0.0;
  for (std::int64_t i = 0; i < 2 * b; ++i) {
    const float difference = q[i] - target_[i / 2];
    squares += static_cast<double>(difference) * difference;
    q_gradient[i] = half_mean * (2.0f * difference);
  }
  fused_critic_.backward_parameters(gemm_, parameters, data(critic_gradient_));
  critic_adam_.step(critic_flat_.values(), critic_gradient_, learning_rate);
  // Reported as the float32 loss the autograd learner computes: one beyond float's range is inf, which the
  // divergence guard stops at the gradient step that produced it (the double sum alone would hide it).
  return static_cast<float>(0.5 * squares / static_cast<double>(b));
}

double FusedSacLearner::actor_step(const float* unit_noise, float alpha, double learning_rate) {
  // L_π = mean_i(α log π(ã_i|s_i) − min_k Q_k(s_i, ã_i)) against the critics just updated: the gradient
  // −1/B reaches the smaller critic of each row (the first on a tie, as torch::min's index), and α/B each log π.
  const std::int64_t b = settings_.batch_size, o = settings_.actor.observation_size, a = settings_.actor.action_size;
  const float* observations = data(batch_.observations);
  set_critic_input(observations, fused_actor_.actions());
  const float* critic_parameters = data(critic_flat_.values());
  fused_critic_.forward(gemm_, critic_parameters);
  const float* q = fused_critic_.q();
  const float* log_probs = fused_actor_.log_probs();
  float* q_gradient = fused_critic_.q_gradient();
  const float mean_weight = 1.0f / static_cast<float>(b);
  double loss = 0.0;
  for (std::int64_t i = 0; i < b; ++i) {
    const bool first = q[2 * i] <= q[2 * i + 1];
    loss += alpha * log_probs[i] - (first ? q[2 * i] : q[2 * i + 1]);
    q_gradient[2 * i] = first ? -mean_weight : 0.0f;
    q_gradient[2 * i + 1] = first ? 0.0f : -mean_weight;
  }
  fused_critic_.backward_input(gemm_, critic_parameters);
  mlp::copy_columns(fused_critic_.input_gradient() + o, o + a, action_gradient_.data(), a, b, a);
  fused_actor_.backward(gemm_, data(actor_flat_.values()), observations, unit_noise, action_gradient_.data(),
                        mean_weight * alpha, b, data(actor_gradient_));
  actor_adam_.step(actor_flat_.values(), actor_gradient_, learning_rate);
  return static_cast<float>(loss / static_cast<double>(b));  // float32, as the critic loss above
}

}  // namespace etank::rl
