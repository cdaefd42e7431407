#include "policies/scripted_policies.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace etank::policies {

void ZeroPolicy::act(std::span<const double> observation, std::span<double> action) {
  (void)observation;
  assert(action.size() == action_size_);
  std::fill(action.begin(), action.end(), 0.0);
}

void RandomPolicy::act(std::span<const double> observation, std::span<double> action) {
  (void)observation;
  assert(action.size() == action_size_);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (double& a : action) a = uniform(rng_);
}

void ConstantPolicy::act(std::span<const double> observation, std::span<double> action) {
  (void)observation;
  assert(action.size() == action_.size());
  std::copy(action_.begin(), action_.end(), action.begin());
}

void SinePolicy::reset(std::uint64_t episode_seed) {
  (void)episode_seed;
  step_ = 0;
}

void SinePolicy::act(std::span<const double> observation, std::span<double> action) {
  (void)observation;
  assert(action.size() == action_size_);
  const double t_s = static_cast<double>(step_) * control_dt_s_;
  const double value = amplitude_ * std::sin(2.0 * std::numbers::pi * frequency_hz_ * t_s);
  std::fill(action.begin(), action.end(), value);
  ++step_;
}

}  // namespace etank::policies
