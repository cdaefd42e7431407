#pragma once
// A SAC agent as a training run holds it: the learner (networks, optimisers — autograd or fused, per
// `sac.learner`), the running normalisers, and the collection-side exploration state (gSDE's exploration
// matrix W, drawn when the schedule says: every rollout or every episode).
#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include "config/train_config.hpp"
#include "rl/learner.hpp"
#include "rl/normalization.hpp"
#include "rl/sac.hpp"

namespace etank::rl {

// Table I / config → learner settings for an environment of these sizes.
SacSettings sac_settings(const config::TrainConfig& config, std::size_t observation_size, std::size_t action_size);

// The learner `kind` names, built for these settings. Throws UserError for a kind this build does not have.
std::unique_ptr<Learner> make_learner(config::LearnerKind kind, const SacSettings& settings, std::uint64_t seed);

class SacAgent {
 public:
  SacAgent(const config::TrainConfig& config, std::size_t observation_size, std::size_t action_size,
           std::uint64_t seed);

  // Draws a new exploration matrix W = σ ⊙ ξ (gSDE); the stochastic actions until the next call use it.
  void reset_exploration(std::mt19937_64& rng);
  // Action for a raw observation. Stochastic gSDE uses the W of the last reset_exploration(); stochastic
  // Gaussian draws ξ from rng at every call. No allocation.
  void act(std::span<const double> observation, std::span<double> action, bool deterministic, std::mt19937_64& rng);

  Learner& learner() { return *learner_; }
  const Learner& learner() const { return *learner_; }
  ObservationNormalizer& observations() { return observations_; }
  const ObservationNormalizer& observations() const { return observations_; }
  RewardScaler& rewards() { return rewards_; }
  const RewardScaler& rewards() const { return rewards_; }
  std::size_t observation_size() const { return observation_size_; }
  std::size_t action_size() const { return action_size_; }
  bool gsde() const { return gsde_; }
  // Drops the normal distribution's cached second deviate, so that the draws after this point depend on the
  // random engine's state alone (the trainer calls it where it checkpoints: a resumed run draws the same).
  void discard_cached_noise() { unit_normal_.reset(); }
  std::int64_t exploration_resets() const { return exploration_resets_; }

 private:
  std::size_t observation_size_, action_size_;
  bool gsde_;
  std::unique_ptr<Learner> learner_;
  ObservationNormalizer observations_;
  RewardScaler rewards_;
  std::normal_distribution<float> unit_normal_{0.0f, 1.0f};
  std::vector<float> input_;        // [O] normalised observation
  std::vector<float> unit_noise_;   // gSDE ξ [F × A]; Gaussian ξ [A]
  std::vector<float> sigma_;        // gSDE σ [F × A]
  std::vector<float> exploration_;  // gSDE W = σ ⊙ ξ [F × A], fixed until the next reset_exploration()
  std::vector<float> output_;       // [A]
  std::int64_t exploration_resets_ = 0;
};

}  // namespace etank::rl
