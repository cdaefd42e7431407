#include "rl/agent.hpp"

#include <cassert>

namespace etank::rl {

SacSettings sac_settings(const config::TrainConfig& config, std::size_t observation_size, std::size_t action_size) {
  SacSettings s;
  s.actor.observation_size = static_cast<std::int64_t>(observation_size);
  s.actor.action_size = static_cast<std::int64_t>(action_size);
  s.actor.hidden.assign(config.sac.hidden_layers.begin(), config.sac.hidden_layers.end());
  s.actor.gsde = config.exploration.mode == "gsde";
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

SacAgent::SacAgent(const config::TrainConfig& config, std::size_t observation_size, std::size_t action_size,
                   std::uint64_t seed)
    : observation_size_(observation_size),
      action_size_(action_size),
      learner_(sac_settings(config, observation_size, action_size), seed),
      observations_(observation_size, config.normalization.observations, config.normalization.observation_clip),
      rewards_(config.normalization.rewards, config.sac.gamma, config.normalization.reward_clip),
      normalized_(observation_size),
      input_(torch::zeros({1, static_cast<std::int64_t>(observation_size)})),
      unit_noise_(torch::zeros(learner_.actor()->noise_shape(1))),
      exploration_(torch::zeros(learner_.actor()->noise_shape(1))) {}

void SacAgent::reset_exploration(std::mt19937_64& rng) {
  exploration_resets_ += 1;
  if (!learner_.actor()->shape().gsde) return;
  torch::NoGradGuard no_grad;
  float* xi = unit_noise_.data_ptr<float>();
  for (std::int64_t i = 0; i < unit_noise_.numel(); ++i) xi[i] = unit_normal_(rng);
  exploration_.copy_(learner_.actor()->gsde_std() * unit_noise_);
}

void SacAgent::act(std::span<const double> observation, std::span<double> action, bool deterministic,
                   std::mt19937_64& rng) {
  assert(observation.size() == observation_size_ && action.size() == action_size_);
  torch::NoGradGuard no_grad;
  observations_.normalize(observation, std::span<float>(input_.data_ptr<float>(), observation_size_));
  const bool gsde = learner_.actor()->shape().gsde;
  if (!deterministic && !gsde) {
    float* xi = unit_noise_.data_ptr<float>();
    for (std::size_t j = 0; j < action_size_; ++j) xi[j] = unit_normal_(rng);
  }
  const torch::Tensor out = learner_.actor()->act(input_, gsde ? exploration_ : unit_noise_, deterministic);
  const float* values = out.data_ptr<float>();
  for (std::size_t j = 0; j < action_size_; ++j) action[j] = values[j];
}

}  // namespace etank::rl
