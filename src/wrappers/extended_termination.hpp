#pragma once
// Extended Termination (paper Sec. IV, "Passivization in Training"): a depleted tank ends the episode with
// terminated = true, so the agent never meets the gated free dynamics and the Markov property holds without
// changing state or reward. Wrap an environment whose tank gate is enabled.
#include "wrappers/wrapper.hpp"

namespace etank::wrappers {

class ExtendedTermination final : public EnvWrapper {
 public:
  // Throws UserError when spec().reward_min < 0: with negative rewards and episodes of variable length, an
  // agent can raise its return by depleting the tank on purpose (Sec. IV requires non-negative rewards).
  explicit ExtendedTermination(std::unique_ptr<core::Env> inner);
  core::StepResult step(std::span<const double> action) override;
};

}  // namespace etank::wrappers
