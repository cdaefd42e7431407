#pragma once
// The joint-velocity P controller of robosuite (the paper's DoorOpening, "τ = kp(q̇_d − q̇), kp = 0.03"),
// run at the physics rate:
//
//   q̇_d,i = max_velocity_rad_s · a_i                               (action a ∈ [-1, 1]^A)
//   τ_i   = kp_scale · (ctrl_high_i − ctrl_low_i) · (q̇_d,i − q̇_i)  (kp scaled by the torque range)
//         + g_i(q)                                                  (optional gravity compensation)
//   τ_i   clipped to the actuator's ctrl range (the torque limit)
//
// The whole τ_i is written as the motor's control, so MuJoCo applies it through qfrc_actuator and the tank
// accounts the TOTAL actuator torque, gravity compensation included: a compensation that is paid for.
// Actuators not driven by the action (e.g. the Door's fingers, held open by a fixed policy) get a constant
// control.
//
// g(q) is the gravity part of MuJoCo's qfrc_bias, computed exactly from the state at the substep start
// (subtree masses and centres of mass): for a hinge dof with axis u through p, moving a subtree of mass M
// with centre c, g = −u · ((c − p) × M·gravity); for a slide dof, g = −u · M·gravity.
#include <mujoco/mujoco.h>

#include <span>
#include <string>
#include <vector>

#include "sim/transducer.hpp"

namespace etank::sim {

struct HeldControl {
  std::string actuator;
  double control = 0.0;  // actuator control held constant (N or N·m for a motor with gear 1)
};

struct JointVelocityConfig {
  std::vector<std::string> velocity_actuators;  // one per action component, in action order
  std::vector<HeldControl> held_controls;       // constant controls; any other actuator gets 0
  double kp_scale = 0.03;                       // kp_i = kp_scale · ctrl range width [N·m·s/rad]
  double max_velocity_rad_s = 1.0;              // target velocity at action ±1
  bool gravity_compensation = true;
};

class JointVelocityTransducer final : public Transducer {
 public:
  // Throws UserError naming the actuator when it is unknown, not a motor on a hinge/slide joint, or has no
  // control range (kp needs it); std::invalid_argument for a non-positive kp_scale or velocity.
  JointVelocityTransducer(const mjModel& model, JointVelocityConfig config);

  std::size_t action_size() const override { return velocity_actuators_.size(); }
  void compute_controls(const mjModel& model, const mjData& data, std::span<const double> action,
                        std::span<double> ctrl) override;

  double kp(std::size_t action_index) const { return kp_[action_index]; }

 private:
  struct VelocityActuator {
    int actuator = -1;
    int dof = -1;
    int joint = -1;
  };
  std::vector<VelocityActuator> velocity_actuators_;
  std::vector<double> kp_;           // per velocity actuator
  std::vector<double> held_ctrl_;    // nu entries: the constant controls (0 for velocity actuators)
  double max_velocity_rad_s_;
  bool gravity_compensation_;
};

// −(gravity's generalised force) on one hinge or slide dof: the torque that holds the joint against gravity.
// Needs the position stage of `data` (xanchor, xaxis, subtree_com) current.
double gravity_compensation_torque(const mjModel& model, const mjData& data, int joint);

}  // namespace etank::sim
