#pragma once
// A SAC agent as a training run holds it: the learner (networks, optimisers), the running normalisers, and
// the collection-side exploration state (gSDE's exploration matrix W, drawn at every episode start).
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "config/train_config.hpp"
#include "rl/normalization.hpp"
#include "rl/sac.hpp"
#include <torch/torch.h>

namespace etank::rl {

// Table I / config → learner settings for an environment of these sizes.
SacSettings sac_settings(const config::TrainConfig& config, std::size_t observation_size, std::size_t action_size);

class SacAgent {
 public:
  SacAgent(const config::TrainConfig& config, std::size_t observation_size, std::size_t action_size,
           std::uint64_t seed);

  // Draws a new exploration matrix W = σ ⊙ ξ (gSDE); call at every episode start while collecting.
  void reset_exploration(std::mt19937_64& rng);
  // Action for a raw observation. Stochastic gSDE uses the W of the last reset_exploration(); stochastic
  // Gaussian draws ξ from rng at every call. A torch forward at batch 1 under NoGradGuard.
  void act(std::span<const double> observation, std::span<double> action, bool deterministic, std::mt19937_64& rng);

  SacLearner& learner() { return learner_; }
  const SacLearner& learner() const { return learner_; }
  ObservationNormalizer& observations() { return observations_; }
  const ObservationNormalizer& observations() const { return observations_; }
  RewardScaler& rewards() { return rewards_; }
  const RewardScaler& rewards() const { return rewards_; }
  std::size_t observation_size() const { return observation_size_; }
  std::size_t action_size() const { return action_size_; }
  std::int64_t exploration_resets() const { return exploration_resets_; }

 private:
  std::size_t observation_size_, action_size_;
  SacLearner learner_;
  ObservationNormalizer observations_;
  RewardScaler rewards_;
  std::normal_distribution<float> unit_normal_{0.0f, 1.0f};
  std::vector<float> normalized_;
  torch::Tensor input_;        // [1, O] normalised observation
  torch::Tensor unit_noise_;   // gSDE ξ [F, A]; Gaussian ξ [1, A]
  torch::Tensor exploration_;  // gSDE W = σ ⊙ ξ [F, A], fixed for the episode
  std::int64_t exploration_resets_ = 0;
};

}  // namespace etank::rl
