#include "wrappers/periodic_force_field.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "io/error.hpp"

namespace etank::wrappers {

PeriodicForceField::PeriodicForceField(std::unique_ptr<envs::Env> inner, sim::MujocoEnv& physics,
                                       const PeriodicForce& force)
    : EnvWrapper(std::move(inner)), physics_(physics), body_id_(physics.body_id(force.body)), force_(force) {
  if (!std::isfinite(force.amplitude_n) || force.amplitude_n < 0.0) {
    throw UserError(fmt::format("force field amplitude {} N: must be finite and >= 0", force.amplitude_n));
  }
  if (!std::isfinite(force.frequency_hz) || force.frequency_hz < 0.0) {
    throw UserError(fmt::format("force field frequency {} Hz: must be finite and >= 0", force.frequency_hz));
  }
}

envs::ResetResult PeriodicForceField::reset(std::optional<std::uint64_t> seed) {
  step_ = 0;
  return inner_->reset(seed);  // the base clears external wrenches on reset
}

envs::StepResult PeriodicForceField::step(std::span<const double> action) {
  const double t_s = step_ * spec().control_dt_s;
  const double magnitude_n = force_.amplitude_n * std::sin(2.0 * std::numbers::pi * force_.frequency_hz * t_s);
  const double force_n[3] = {magnitude_n * force_.direction[0], magnitude_n * force_.direction[1],
                             magnitude_n * force_.direction[2]};
  const double no_torque[3] = {0.0, 0.0, 0.0};
  physics_.set_external_wrench(body_id_, force_n, no_torque);
  ++step_;
  return inner_->step(action);
}

}  // namespace etank::wrappers
