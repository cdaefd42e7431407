#include "rl/agent.hpp"

#include <fmt/format.h>

#include <cassert>

#include "io/error.hpp"
#include "rl/fused_sac.hpp"

namespace etank::rl {

SacSettings sac_settings(const config::TrainConfig& config, std::size_t observation_size, std::size_t action_size) {
  SacSettings s;
  s.actor.observation_size = static_cast<std::int64_t>(observation_size);
  s.actor.action_size = static_cast<std::int64_t>(action_size);
  s.actor.hidden.assign(config.sac.hidden_layers.begin(), config.sac.hidden_layers.end());
  s.actor.gsde = config.exploration.mode == config::ExplorationMode::gsde;
  s.actor.full_std = config.exploration.full_std;
  s.actor.use_expln = config.exploration.use_expln;
  s.actor.learn_features = config.exploration.learn_features;
  s.actor.log_std_init = config.exploration.log_std_init;
  s.critic_hidden = s.actor.hidden;
  s.gamma = config.sac.gamma;
  s.tau = config.sac.tau;
  s.target_update_period = config.sac.target_update_period;
  s.initial_alpha = config.sac.initial_alpha;
  s.target_entropy =
      config.sac.target_entropy_auto ? -static_cast<double>(action_size) : config.sac.target_entropy;
  s.batch_size = config.sac.batch_size;
  return s;
}

std::unique_ptr<Learner> make_learner(config::LearnerKind kind, const SacSettings& settings, std::uint64_t seed) {
  switch (kind) {
    case config::LearnerKind::autograd: return std::make_unique<SacLearner>(settings, seed);
    case config::LearnerKind::fused: return std::make_unique<FusedSacLearner>(settings, seed);
  }
  throw UserError(fmt::format("sac.learner = {} is not available in this build (known: autograd, fused)",
                              config::to_string(kind)));
}

namespace {
std::size_t noise_size(const SacSettings& settings) {
  const std::int64_t features = settings.actor.hidden.back(), actions = settings.actor.action_size;
  return static_cast<std::size_t>(settings.actor.gsde ? features * actions : actions);
}
}  // namespace

SacAgent::SacAgent(const config::TrainConfig& config, std::size_t observation_size, std::size_t action_size,
                   std::uint64_t seed)
    : observation_size_(observation_size),
      action_size_(action_size),
      gsde_(config.exploration.mode == config::ExplorationMode::gsde),
      learner_(make_learner(config.sac.learner, sac_settings(config, observation_size, action_size), seed)),
      observations_(observation_size, config.normalization.observations, config.normalization.observation_clip),
      rewards_(config.normalization.rewards, config.sac.gamma, config.normalization.reward_clip),
      input_(observation_size),
      unit_noise_(noise_size(sac_settings(config, observation_size, action_size))),
      sigma_(gsde_ ? unit_noise_.size() : 0),
      exploration_(gsde_ ? unit_noise_.size() : 0),
      output_(action_size) {}

void SacAgent::reset_exploration(std::mt19937_64& rng) {
  exploration_resets_ += 1;
  if (!gsde_) return;
  for (float& xi : unit_noise_) xi = unit_normal_(rng);
  learner_->exploration_std(sigma_);
  for (std::size_t i = 0; i < exploration_.size(); ++i) exploration_[i] = sigma_[i] * unit_noise_[i];
}

void SacAgent::act(std::span<const double> observation, std::span<double> action, bool deterministic,
                   std::mt19937_64& rng) {
  assert(observation.size() == observation_size_ && action.size() == action_size_);
  observations_.normalize(observation, input_);
  if (!deterministic && !gsde_) {
    for (std::size_t j = 0; j < action_size_; ++j) unit_noise_[j] = unit_normal_(rng);
  }
  learner_->act(input_, gsde_ ? exploration_ : unit_noise_, deterministic, output_);
  for (std::size_t j = 0; j < action_size_; ++j) action[j] = output_[j];
}

}  // namespace etank::rl
