#include "rl/normalization.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace etank::rl {

void RunningMeanStd::update(std::span<const double> sample) {
  assert(sample.size() == mean.size());
  // Parallel-variance merge of the current statistics with a batch of one sample (SB3's update_from_moments).
  const double total = count + 1.0;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    const double delta = sample[i] - mean[i];
    const double new_mean = mean[i] + delta / total;
    const double m2 = var[i] * count + delta * delta * count / total;
    mean[i] = new_mean;
    var[i] = m2 / total;
  }
  count = total;
}

ObservationNormalizer::ObservationNormalizer(std::size_t size, bool enabled, double clip)
    : stats_(size), enabled_(enabled), clip_(clip) {}

void ObservationNormalizer::normalize(std::span<const double> observation, std::span<float> out) const {
  assert(observation.size() == out.size() && out.size() == stats_.mean.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!enabled_) {
      out[i] = static_cast<float>(observation[i]);
      continue;
    }
    const double z = (observation[i] - stats_.mean[i]) / std::sqrt(stats_.var[i] + kNormalizationEpsilon);
    out[i] = static_cast<float>(std::clamp(z, -clip_, clip_));
  }
}

void ObservationNormalizer::normalize(std::span<const float> observation, std::span<float> out) const {
  assert(observation.size() == out.size() && out.size() == stats_.mean.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!enabled_) {
      out[i] = observation[i];
      continue;
    }
    const double z = (observation[i] - stats_.mean[i]) / std::sqrt(stats_.var[i] + kNormalizationEpsilon);
    out[i] = static_cast<float>(std::clamp(z, -clip_, clip_));
  }
}

RewardScaler::RewardScaler(bool enabled, double gamma, double clip) : enabled_(enabled), gamma_(gamma), clip_(clip) {}

void RewardScaler::update(double reward, bool episode_over) {
  if (!enabled_) return;
  return_ = return_ * gamma_ + reward;
  const double value[1] = {return_};
  stats_.update(value);
  if (episode_over) return_ = 0.0;
}

double RewardScaler::scale(double reward) const {
  if (!enabled_) return reward;
  return std::clamp(reward / std::sqrt(stats_.var[0] + kNormalizationEpsilon), -clip_, clip_);
}

}  // namespace etank::rl
