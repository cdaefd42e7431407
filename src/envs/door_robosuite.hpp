#pragma once
// door_robosuite: robosuite v1.0's Door (Door-Panda, use_latch, reward_shaping) as robosuite-benchmark's agents
// saw it, so that their published weights run here: assets/door/door_robosuite.xml in robosuite's world frame,
// 20 Hz control (25 substeps of 0.002 s), robosuite's JOINT_VELOCITY controller and Panda gripper
// (sim/robosuite_joint_velocity.hpp), an 8-D action (7 joint velocities, 1 gripper), robosuite's 46-D
// observation in its order, horizon 500. A separate task rather than an option of `door`: it is another
// scene (robot base, door geometry, inertias, torque limits), another rate and another interface, and the
// published `door` results must keep meaning one thing.
//
//   reset:       door object at (-0.2, -0.35, 1.1) + (x ∈ [0.07, 0.09] m, y ∈ [−0.01, 0.01] m, 0), yaw ∈
//                [−π/2 − 0.25, −π/2] (uniform); arm at q0 + N(0, 0.02² rad²) (robosuite's Panda q0, the same
//                as the Door's); fingers at (0.020833, −0.020833) m; everything at rest
//   observation: see RobosuiteDoorObservation (46 values, robot part first, as robosuite's GymWrapper)
//   reward:      robosuite's: 1 on success (hinge > 0.3 rad), else 0.25 (1 − tanh(10 ‖handle − eef‖))
//                + clip(0.25 |latch / (π/2)|, −0.25, 0.25): in [0, 1] (the same formula as `door`)
//   metrics:     hinge_angle_rad, latch_angle_rad, success (as `door`)
#include <cstddef>
#include <filesystem>
#include <memory>

#include "sim/mujoco_env.hpp"

namespace etank::envs {

inline constexpr const char* kDoorRobosuiteAsset = "door/door_robosuite.xml";

// Index ranges of the observation, in robosuite v1.0's order: robot0_robot-state (SingleArm.get_observations)
// then object-state (Door._get_observation). Positions in robosuite's world frame [m], angles [rad].
struct RobosuiteDoorObservation {
  static constexpr std::size_t joint_sin = 0;        // 7
  static constexpr std::size_t joint_cos = 7;        // 7
  static constexpr std::size_t joint_velocity = 14;  // 7 [rad/s]
  static constexpr std::size_t eef_pos = 21;         // 3: the gripper's grip_site
  static constexpr std::size_t eef_quat = 24;        // 4: the hand body's orientation, (x, y, z, w)
  static constexpr std::size_t finger_qpos = 28;     // 2: finger_joint1 (0 … 0.04), finger_joint2 (−0.04 … 0)
  static constexpr std::size_t finger_qvel = 30;     // 2 [m/s]
  static constexpr std::size_t door_pos = 32;        // 3: the door panel body's origin (it swings with the hinge)
  static constexpr std::size_t handle_pos = 35;      // 3: the door_handle site on the lever
  static constexpr std::size_t door_to_eef = 38;     // 3: door_pos − eef_pos (robosuite's sign)
  static constexpr std::size_t handle_to_eef = 41;   // 3: handle_pos − eef_pos
  static constexpr std::size_t hinge_angle = 44;     // 1
  static constexpr std::size_t latch_angle = 45;     // 1
  static constexpr std::size_t size = 46;
};

// Throws UserError if the model lacks a body, joint, site or actuator the task needs.
std::unique_ptr<sim::MujocoEnv> make_door_robosuite(const std::filesystem::path& mjcf_path,
                                                    const sim::PhysicsOptions& options);

}  // namespace etank::envs
