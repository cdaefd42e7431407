#pragma once
// robosuite v1.0's JOINT_VELOCITY arm controller and its Panda gripper, as a transducer run every physics
// substep (robosuite runs both every 2 ms physics step too: SingleArm.control inside the substep loop).
// Per substep, from the state at the substep's start:
//
//   arm (joints i = 1..7, action a_i in [-1, 1]):
//     v_d,i  = target_velocity_rad_s · clip(a_i, -1, 1)                 (joint_velocity.json: ±1 → ±0.5 rad/s)
//     v_i    = clip(q̇_i, -target_velocity_rad_s, +target_velocity_rad_s) (robosuite clips the measured
//                                                                          velocity to the output range too)
//     e_i    = v_d,i − v_i;  Δe_i = e_i − e_i(previous substep)  (0 before the first: e starts at 0)
//     S_i   += e_i           unless the previous substep's torque was clipped (anti-windup)
//     D_i    = mean of the last 5 Δe_i (a ring of 5 that starts at zeros)
//     τ_i    = kp_i e_i + ki_i S_i + kd_i D_i + qfrc_bias_i             (bias: gravity + Coriolis, MuJoCo's)
//     τ_i    clipped to the actuator's ctrlrange; kp_i = kp_scale · ctrlrange width, ki = 0.005 kp, kd = 0.001 kp
//            (v1.0.0's joint_velocity.json: kp 0.03 → 4.8 N·m·s/rad for the ±80 N·m joints, 0.72 for ±12 N·m;
//             robosuite raised it to 3.0 and dropped the measured-velocity clip only in September 2021, a year
//             after the benchmark's runs)
//   gripper (action a_8, robosuite's PandaGripper.format_action, called every substep):
//     c     += 0.01 · sign(a_8) · (−1, +1), clipped to [−1, 1]  (c = 0 at reset: fingers half open)
//     target_f = mid_f + half_f · c_f over each finger joint's range (robosuite: its position servo's ctrlrange)
//     τ_f    = clip(finger_kp · (target_f − q_f), ctrlrange)           (robosuite's position servo, kp 1e6, ±20 N)
//   so a_8 > 0 closes the fingers, a_8 < 0 opens them, and a full stroke takes 8 agent steps at 20 Hz.
//
// The integral, derivative and gripper state live here and are cleared by reset() (robosuite builds a new
// controller at every reset; its gripper command is NOT reset between episodes without a hard reset — here it
// is, so that an episode depends on its seed only). Every torque is written as a motor control, so MuJoCo
// applies it through qfrc_actuator and the tank accounts all of it, bias compensation and fingers included.
#include <mujoco/mujoco.h>

#include <array>
#include <span>
#include <string>
#include <vector>

#include "sim/transducer.hpp"

namespace etank::sim {

struct RobosuiteJointVelocityConfig {
  std::vector<std::string> arm_actuators;        // one per arm action component, in action order
  std::array<std::string, 2> finger_actuators;   // robosuite's finger_joint1 (range 0 … 0.04), finger_joint2
  double kp_scale = 0.03;                        // v1.0.0's joint_velocity.json "kp": × each ctrlrange width
  double integral_ratio = 0.005;                 // ki = ratio · kp (joint_vel.py)
  double derivative_ratio = 0.001;               // kd = ratio · kp
  double target_velocity_rad_s = 0.5;            // "output_max": velocity at action ±1, and the measured clip
  double finger_kp_n_per_m = 1e6;                // panda_gripper.xml's position servo gain
  double gripper_speed = 0.01;                   // PandaGripper.speed: command change per substep
};

class RobosuiteJointVelocityController final : public Transducer {
 public:
  static constexpr std::size_t kDerivativeWindow = 5;  // robosuite's RingBuffer length

  // Throws UserError naming an actuator that is unknown, not a gear-1 motor on a hinge/slide joint, without a
  // ctrlrange, or (fingers) on a joint without a range; std::invalid_argument for non-positive gains.
  RobosuiteJointVelocityController(const mjModel& model, RobosuiteJointVelocityConfig config);

  std::size_t action_size() const override { return arm_.size() + 1; }
  void compute_controls(const mjModel& model, const mjData& data, std::span<const double> action,
                        std::span<double> ctrl) override;
  void reset() override;

  double kp(std::size_t arm_index) const { return arm_[arm_index].kp; }
  double gripper_command(std::size_t finger) const { return gripper_command_[finger]; }

 private:
  struct ArmJoint {
    int actuator = -1;
    int dof = -1;
    double kp = 0.0;
    double low_nm = 0.0, high_nm = 0.0;
    double last_error = 0.0;
    double summed_error = 0.0;
    std::array<double, kDerivativeWindow> error_changes{};
  };
  struct Finger {
    int actuator = -1;
    int qpos = -1;
    double range_mid_m = 0.0, range_half_m = 0.0;
    double low_n = 0.0, high_n = 0.0;
  };

  double arm_torque(const mjData& data, ArmJoint& joint, double action);
  void advance_gripper_command(double action);

  RobosuiteJointVelocityConfig config_;
  std::vector<ArmJoint> arm_;
  std::array<Finger, 2> fingers_;
  std::array<double, 2> gripper_command_{};
  std::size_t ring_position_ = 0;
  bool saturated_ = false;  // the previous substep clipped some arm torque
};

}  // namespace etank::sim
