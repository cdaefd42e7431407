#include "wrappers/periodic_force_field.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <numbers>

#include "io/error.hpp"
#include "wrappers/force_text.hpp"

namespace etank::wrappers {

PeriodicForce parse_periodic_force(std::string_view text) {
  constexpr std::string_view kForm = "BODY:FX,FY,FZ~HZ: amplitude vector in N, frequency in Hz";
  const ForceText parsed = parse_force_text(text, '~', "--force-periodic", kForm);
  if (!parsed.has_tail) malformed_force_text(text, "missing '~HZ'", "--force-periodic", kForm);
  PeriodicForce force;
  force.body = parsed.body;
  const auto& f = parsed.components;
  force.amplitude_n = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  if (force.amplitude_n > 0.0)
    for (int axis = 0; axis < 3; ++axis) force.direction[axis] = f[axis] / force.amplitude_n;
  const std::string_view hz = parsed.tail;
  double frequency = 0.0;
  const auto [end, error] = std::from_chars(hz.data(), hz.data() + hz.size(), frequency);
  if (hz.empty() || error != std::errc() || end != hz.data() + hz.size() || !std::isfinite(frequency) || frequency < 0.0)
    malformed_force_text(text, fmt::format("frequency '{}' is not a finite number >= 0", hz), "--force-periodic", kForm);
  force.frequency_hz = frequency;
  return force;
}

std::string to_string(const PeriodicForce& force) {
  return fmt::format("{}:{},{},{}~{}", force.body, force.amplitude_n * force.direction[0],
                     force.amplitude_n * force.direction[1], force.amplitude_n * force.direction[2], force.frequency_hz);
}

PeriodicForceField::PeriodicForceField(std::unique_ptr<core::Env> inner, const PeriodicForce& force)
    : EnvWrapper(std::move(inner)),
      physics_(mujoco_env_below(*inner_, "--force-periodic")),
      body_id_(physics_.body_id(force.body)),
      force_(force) {
  if (body_id_ == 0) throw UserError("--force-periodic: the world body cannot be pushed; name a moving body");
  if (!std::isfinite(force.amplitude_n) || force.amplitude_n < 0.0) {
    throw UserError(fmt::format("force field amplitude {} N: must be finite and >= 0", force.amplitude_n));
  }
  if (!std::isfinite(force.frequency_hz) || force.frequency_hz < 0.0) {
    throw UserError(fmt::format("force field frequency {} Hz: must be finite and >= 0", force.frequency_hz));
  }
}

core::ResetResult PeriodicForceField::reset(std::optional<std::uint64_t> seed) {
  step_ = 0;
  return inner_->reset(seed);  // the base clears external wrenches on reset
}

core::StepResult PeriodicForceField::step(std::span<const double> action) {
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
