#pragma once
// The soft alternative to an energy budget (issue 35): the reward minus λ times the power the tank let out,
//   r' = r − λ · Δe / T      [Δe: the step's outflow booked by the tank, J; T: the control period, s]
// so the learner trades speed against mean power instead of being cut off by a level. Δe is what the tank
// books whether or not it gates (max(0, τᵀΔq) per physics step: a joint's negative work pays for another's),
// so the penalty and the recharging tank limit the same quantity. λ >= 0 [reward per W]; 0 is the identity.
// Per step: no allocation; a non-finite Δe leaves the reward non-finite, for the trainer's guard to name.
#include "wrappers/wrapper.hpp"

namespace etank::wrappers {

class PowerPenalty final : public EnvWrapper {
 public:
  // Throws UserError for λ that is negative or not finite.
  PowerPenalty(std::unique_ptr<core::Env> inner, double penalty_per_w);
  const core::EnvSpec& spec() const override { return spec_; }
  core::StepResult step(std::span<const double> action) override;

 private:
  core::EnvSpec spec_;  // the inner spec with reward_min lowered: the penalty is unbounded below
  double penalty_per_w_;
  double control_dt_s_;
};

}  // namespace etank::wrappers
