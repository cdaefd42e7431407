#include "wrappers/power_penalty.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "io/error.hpp"

namespace etank::wrappers {

PowerPenalty::PowerPenalty(std::unique_ptr<core::Env> inner, double penalty_per_w)
    : EnvWrapper(std::move(inner)),
      spec_(inner_->spec()),
      penalty_per_w_(penalty_per_w),
      control_dt_s_(inner_->spec().control_dt_s) {
  if (!(std::isfinite(penalty_per_w) && penalty_per_w >= 0.0))
    throw UserError(fmt::format("power penalty λ = {} per W: must be a finite number >= 0", penalty_per_w));
  if (!(control_dt_s_ > 0.0))
    throw UserError(fmt::format("power penalty: task '{}' has no control period", spec_.name));
  if (penalty_per_w > 0.0) spec_.reward_min = -std::numeric_limits<double>::infinity();
}

core::StepResult PowerPenalty::step(std::span<const double> action) {
  core::StepResult result = inner_->step(action);
  result.reward -= penalty_per_w_ * result.info.delta_e_j / control_dt_s_;
  return result;
}

}  // namespace etank::wrappers
