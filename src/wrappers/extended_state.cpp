#include "wrappers/extended_state.hpp"

#include <algorithm>
#include <cassert>

namespace etank::wrappers {

ExtendedState::ExtendedState(std::unique_ptr<core::Env> inner, double initial_energy_j)
    : EnvWrapper(std::move(inner)), spec_(inner_->spec()), initial_energy_j_(initial_energy_j) {
  assert(initial_energy_j_ > 0.0);
  spec_.observation_size += 1;
  observation_.resize(spec_.observation_size);
}

std::span<const double> ExtendedState::extend(std::span<const double> observation, double tank_level_j) {
  assert(observation.size() + 1 == observation_.size());
  std::copy(observation.begin(), observation.end(), observation_.begin());
  observation_.back() = tank_level_j / initial_energy_j_;
  return observation_;
}

core::ResetResult ExtendedState::reset(std::optional<std::uint64_t> seed) {
  core::ResetResult result = inner_->reset(seed);
  result.observation = extend(result.observation, result.info.tank_level_j);
  return result;
}

core::StepResult ExtendedState::step(std::span<const double> action) {
  core::StepResult result = inner_->step(action);
  result.observation = extend(result.observation, result.info.tank_level_j);
  return result;
}

}  // namespace etank::wrappers
