#include "wrappers/extended_termination.hpp"

#include <fmt/format.h>

#include "io/error.hpp"

namespace etank::wrappers {

ExtendedTermination::ExtendedTermination(std::unique_ptr<core::Env> inner) : EnvWrapper(std::move(inner)) {
  const core::EnvSpec& spec = inner_->spec();
  if (spec.reward_min < 0.0) {
    throw UserError(fmt::format(
        "--tank extended_termination needs non-negative rewards, but environment '{}' has rewards down to "
        "{}: "
        "with a variable episode length the agent could raise its return by depleting the tank on purpose "
        "(paper Sec. IV, Extended Termination); use --tank extended_state instead",
        spec.name, spec.reward_min));
  }
}

core::StepResult ExtendedTermination::step(std::span<const double> action) {
  core::StepResult result = inner_->step(action);
  if (result.info.tank_depleted) result.terminated = true;
  return result;
}

}  // namespace etank::wrappers
