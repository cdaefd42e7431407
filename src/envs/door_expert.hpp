#pragma once
// The scripted "third-party" agent of the DoorOpening experiment (`--policy scripted:door`): it plays the
// role of the paper's pretrained robosuite agent. It sees only the Door observation and answers joint
// velocities in [-1, 1] (= [-1, 1] rad/s), like any agent.
//
// How: task-space waypoints for the tool centre point (TCP) between the open fingers, turned into joint
// velocities through the grip site's Jacobian (mj_jacSite on the expert's own kinematic copy of the arm) and
// damped least squares, with a null-space pull toward the initial posture:
//   1. approach: TCP 10 cm above the lever's grip point, fingers pointing down, the finger axis along the
//      door normal (so the lever will sit between the open fingers);
//   2. press:    descend so the palm pushes the lever down, until the latch has turned by 0.4 rad (the bolt
//      then clears the striker);
//   3. pull:     keep pressing until the bolt has passed the striker and move the TCP along the door's circle
//      about the hinge; the finger between lever and door hooks the lever and pulls the door open;
//   4. hold:     beyond 0.34 rad (success is 0.3 rad) hold the TCP where it is.
// Pressing and pulling are forces, commanded through the velocity loop (see solve_joint_velocities).
// If the lever slips out before the bolt has cleared the striker, the expert presses again.
// The door's yaw is not observed; it is recovered from the door and handle positions and the handle's known
// offset in the door (read from the model).
#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <vector>
#include <filesystem>
#include <span>

#include "core/policy.hpp"
#include "sim/model.hpp"

namespace etank::envs {

class DoorExpert final : public core::Policy {
 public:
  enum class Phase { approach, press, pull, hold };

  // mjcf_path: the Door model (the expert uses its arm kinematics and the handle's placement in the door).
  explicit DoorExpert(const std::filesystem::path& mjcf_path);

  std::size_t action_size() const override { return 7; }
  void reset(std::uint64_t episode_seed) override;
  void act(std::span<const double> observation, std::span<double> action) override;

  Phase phase() const { return phase_; }

 private:
  struct DoorFrame;  // the door's axes and the lever's grip point, recovered from one observation
  DoorFrame door_frame(std::span<const double> observation) const;
  void update_phase(std::span<const double> observation, const DoorFrame& door);
  void tcp_target(const DoorFrame& door, double (&target_m)[3]) const;
  void linear_velocity(const DoorFrame& door, double (&velocity_m_s)[3]) const;
  void contact_force(const DoorFrame& door, double (&force_n)[3]) const;
  void solve_joint_velocities(const double (&twist)[6], const double (&force_n)[3], std::span<double> action);

  sim::ModelPtr model_;
  sim::DataPtr data_;
  std::array<int, 7> arm_qpos_{}, arm_dof_{};
  std::array<double, 7> kp_{};       // the velocity loop's gains the expert assumes [N·m·s/rad]
  int grip_site_ = -1;
  double lever_offset_m_ = 0.0;      // handle site from the door plane, along the door's normal (y)
  double latch_from_hinge_m_ = 0.0;  // latch axis from the hinge axis, along the door (x; negative)
  double lever_grip_radius_m_ = 0.0; // handle site from the latch axis along the lever
  Phase phase_ = Phase::approach;
  int phase_steps_ = 0;
  std::array<double, 6 * 7> jacobian_{};  // rows: linear (3), angular (3); columns: arm joints
  std::vector<double> site_jacp_, site_jacr_;   // 3 × nv each, sized once
  double finger_axis_sign_ = 1.0;               // which of ±door normal the hand's finger axis tracks
  bool finger_axis_chosen_ = false;             // chosen at the first step of an episode
  double orientation_error_rad_ = 0.0;
  double hold_tcp_m_[3] = {0.0, 0.0, 0.0};
};

}  // namespace etank::envs
