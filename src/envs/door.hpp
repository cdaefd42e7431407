#pragma once
// DoorOpening (the paper's Sec. V, after robosuite's Door with the latch) on assets/door/door.xml: a Panda
// commands joint velocities at 50 Hz (10 Euler substeps of 0.002 s), 500 steps per episode; the joint-velocity
// transducer τ = kp(q̇_d − q̇) + g(q) runs every substep (sim/joint_velocity_transducer.hpp). The gripper is
// held open by a fixed policy (20 N outward on each finger), so the action has 7 components.
//
//   reset:       door object at table point + (x ∈ [0.07, 0.09] m, y ∈ [−0.01, 0.01] m), yaw ∈ [−π/2 − 0.25,
//                −π/2] (uniform); arm at q0 = [0, π/16, 0, −π/2 − π/3, 0, π − 0.2, π/4] + N(0, 0.02² rad²);
//                fingers open; everything at rest
//   observation: see DoorObservation (44 values)
//   reward:      1 on success (hinge > 0.3 rad), else 0.25 (1 − tanh(10 ‖handle − grip‖))
//                + clip(0.25 |latch / (π/2)|, 0, 0.25): in [0, 1], so Extended Termination is admissible
//   metrics:     hinge_angle_rad, latch_angle_rad, success (1 while the hinge exceeds 0.3 rad, else 0)
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <numbers>
#include <span>

#include "sim/mujoco_env.hpp"

namespace etank::envs {

inline constexpr const char* kDoorAsset = "door/door.xml";
inline constexpr double kDoorSuccessHingeRad = 0.3;

// robosuite's Door reward with the latch, per agent step (etank's Door and the robosuite-compatible one): 1
// once the hinge is past kDoorSuccessHingeRad, otherwise reach 0.25·(1 − tanh(10·d)) for the handle-to-gripper
// distance d [m] plus turn 0.25·min(1, |latch| / (π/2)). In [0, 1].
inline double door_reward(double hinge_rad, double latch_rad, double handle_to_gripper_m) {
  if (hinge_rad > kDoorSuccessHingeRad) return 1.0;
  const double reach = 0.25 * (1.0 - std::tanh(10.0 * handle_to_gripper_m));
  const double turn = std::clamp(0.25 * std::abs(latch_rad / (std::numbers::pi / 2.0)), 0.0, 0.25);
  return reach + turn;
}

// The Door tasks' metrics, in TaskSpec::metric_names' order: hinge_angle_rad, latch_angle_rad, success.
inline void write_door_metrics(double hinge_rad, double latch_rad, std::span<double> metrics) {
  metrics[0] = hinge_rad;
  metrics[1] = latch_rad;
  metrics[2] = hinge_rad > kDoorSuccessHingeRad ? 1.0 : 0.0;
}
// The Panda's arm joints (their actuators share the names) and its initial posture q₀ (robosuite's).
inline constexpr std::array<const char*, 7> kDoorArmJoints = {"joint1", "joint2", "joint3", "joint4",
                                                              "joint5", "joint6", "joint7"};
inline constexpr std::array<double, 7> kDoorInitialJointsRad = {
    0.0, std::numbers::pi / 16.0, 0.0, -std::numbers::pi / 2.0 - std::numbers::pi / 3.0,
    0.0, std::numbers::pi - 0.2,  std::numbers::pi / 4.0};

// Index ranges of the Door observation (all positions in the world frame [m], angles [rad]).
struct DoorObservation {
  static constexpr std::size_t door_pos = 0;            // 3: a point on the hinge axis at latch height
  static constexpr std::size_t handle_pos = 3;          // 3: the grip point on the latch lever
  static constexpr std::size_t door_to_grip = 6;        // 3: grip − door_pos
  static constexpr std::size_t handle_to_grip = 9;      // 3: grip − handle_pos
  static constexpr std::size_t hinge_angle = 12;        // 1
  static constexpr std::size_t latch_angle = 13;        // 1
  static constexpr std::size_t joint_sin = 14;          // 7
  static constexpr std::size_t joint_cos = 21;          // 7
  static constexpr std::size_t joint_velocity = 28;     // 7 [rad/s]
  static constexpr std::size_t grip_pos = 35;           // 3: tool centre point between the finger pads
  static constexpr std::size_t grip_quat = 38;          // 4: hand orientation (w, x, y, z)
  static constexpr std::size_t finger_pos = 42;         // 2: finger openings [m], 0 … 0.04
  static constexpr std::size_t size = 44;
};

struct DoorOptions {
  bool gravity_compensation = true;  // the compensation torque is applied by the motors and accounted
  double kp_scale = 0.03;            // the paper's kp, scaled by each actuator's torque range
};

// Throws UserError if the model lacks a body, joint, site or actuator the task needs.
std::unique_ptr<sim::MujocoEnv> make_door(const std::filesystem::path& mjcf_path,
                                          const sim::PhysicsOptions& options,
                                          const DoorOptions& door_options = {});

}  // namespace etank::envs
