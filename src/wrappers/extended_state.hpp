#pragma once
// Extended State (paper Sec. IV): the observation gets the tank level normalised by e0 appended, so the
// gated dynamics are Markov again in the extended state. Wrap an environment whose tank gate is enabled.
#include <vector>

#include "wrappers/wrapper.hpp"

namespace etank::wrappers {

class ExtendedState final : public EnvWrapper {
 public:
  ExtendedState(std::unique_ptr<core::Env> inner, double initial_energy_j);  // e0 > 0
  const core::EnvSpec& spec() const override { return spec_; }
  core::ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  core::StepResult step(std::span<const double> action) override;

 private:
  std::span<const double> extend(std::span<const double> observation, double tank_level_j);

  core::EnvSpec spec_;
  double initial_energy_j_;
  std::vector<double> observation_;
};

}  // namespace etank::wrappers
