#pragma once
// A force field: a constant external wrench on a named body (MuJoCo xfrc_applied: world frame, at the body's
// centre of mass), switched on from a given agent step to the end of the episode. The wrench acts through the
// environment port (the paper's s-environment); MujocoEnv accounts its work W_k per substep, so the passivity
// monitor checks eq:passivityEnvDisc with it.
#include <array>
#include <string>
#include <string_view>

#include "sim/mujoco_env.hpp"
#include "wrappers/wrapper.hpp"

namespace etank::wrappers {

struct ForceFieldConfig {
  std::string body;
  std::array<double, 3> force_n{};
  std::array<double, 3> torque_nm{};
  int start_step = 0;  // active during agent steps k >= start_step (0: from the first step)
};

// Parses "BODY:FX,FY,FZ[@STEP]" (forces in N, world frame). Throws UserError quoting the text and the
// expected form.
ForceFieldConfig parse_force_field(std::string_view text);
std::string to_string(const ForceFieldConfig& config);

class ForceField final : public EnvWrapper {
 public:
  // Pushes the MujocoEnv at the bottom of `inner` (inner->unwrapped()). Throws UserError when that is not a
  // MuJoCo environment or has no such body (listing the bodies).
  ForceField(std::unique_ptr<core::Env> inner, const ForceFieldConfig& config);
  core::ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  core::StepResult step(std::span<const double> action) override;

 private:
  sim::MujocoEnv& physics_;
  int body_id_;
  double force_n_[3];
  double torque_nm_[3];
  int start_step_;
  int step_ = 0;
};

}  // namespace etank::wrappers
