#pragma once
// A periodic external force on a body (the Door study's field δ): unlike a constant force, which only moves
// the arm to a new rest point, a periodic one keeps doing work, so spending without the tank grows without
// bound. Its work is accounted by the base environment like any wrench set through set_external_wrench.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "sim/mujoco_env.hpp"
#include "wrappers/wrapper.hpp"

namespace etank::wrappers {

struct PeriodicForce {
  std::string body = "hand";
  std::array<double, 3> direction = {0.0, 0.0, 1.0};  // unit vector, world frame
  double amplitude_n = 20.0;
  double frequency_hz = 1.0;
};

// Parses "BODY:FX,FY,FZ~HZ": the force amplitude vector [N] (world frame) and the frequency [Hz], i.e.
// F(t) = (FX, FY, FZ) · sin(2π·HZ·t). Throws UserError quoting the text and the expected form.
PeriodicForce parse_periodic_force(std::string_view text);
std::string to_string(const PeriodicForce& force);

// F_k = A sin(2π f t_k) · direction at agent step k (t_k = k · control_dt), on the body's centre of mass.
class PeriodicForceField final : public EnvWrapper {
 public:
  // Pushes the MujocoEnv at the bottom of inner (inner->unwrapped()). Throws UserError when that is not a MuJoCo
  // environment, for an unknown body (listing the bodies) or a non-finite/negative amplitude or frequency.
  PeriodicForceField(std::unique_ptr<core::Env> inner, const PeriodicForce& force);
  core::ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  core::StepResult step(std::span<const double> action) override;

 private:
  sim::MujocoEnv& physics_;
  int body_id_;
  PeriodicForce force_;
  int step_ = 0;
};

}  // namespace etank::wrappers
