#pragma once
// A planar cheetah that must keep injecting energy to run (issue 35: energy budgets beyond the paper) on
// assets/cheetah.xml, with the published structure of Gymnasium's HalfCheetah-v5: six torque-driven hinges
// (back thigh, shin, foot; front thigh, shin, foot), Euler physics at 0.01 s, 5 substeps per action (20 Hz),
// 1000 steps per episode, never terminal. Gymnasium's defaults throughout:
//   reset:       every qpos coordinate (root x too) + U(−0.1, 0.1), every qvel + N(0, 0.1²)
//                (reset_noise_scale 0.1). Kept as published although about one start in five has a foot inside
//                the floor: the contact pushes it out in the first step, a positive passivity residual (tests/envs)
//   observation: qpos without root x (8), then qvel (9): 17 values
//   reward:      ẋ − 0.1 ‖u‖² (forward_reward_weight 1, ctrl_cost_weight 0.1), ẋ = (x_{k+1} − x_k) / 0.05 s the
//                torso's forward velocity over the step, u the control MuJoCo applied (τ_i / gear_i, averaged
//                over the step: the action itself while the gate is open, zero where the tank cut it).
//                Unbounded below, so Extended Termination is refused; Extended State is the mode for it.
//   metrics:     forward_velocity_m_s ẋ [m/s]; positive_power_w [W]: Σ_i max(0, τ_i Δq_i) summed over the
//                step's physics steps and divided by its 0.05 s — the mean positive mechanical power of the
//                motors joint by joint (a motor that cannot regenerate delivers at least this). It is not the
//                tank's outflow: the tank books max(0, Σ_i τ_i Δq_i), where one joint's negative work pays
//                for another's, so it is <= this (delta_e / 0.05 s is the outflow per second).
// Tank ports: the two legs, `--tank-ports back:3,front:3`.
#include <array>
#include <filesystem>
#include <memory>

#include "sim/mujoco_env.hpp"

namespace etank::envs {

inline constexpr const char* kCheetahAsset = "cheetah.xml";
// The actuated joints in actuator order (the motors share their names): the back leg, then the front.
inline constexpr std::array<const char*, 6> kCheetahLegJoints = {"bthigh", "bshin", "bfoot",
                                                                 "fthigh", "fshin", "ffoot"};

// Throws UserError if the model lacks the root slide "rootx" as its first coordinate or its six actuators do
// not drive the leg joints one each, in order.
std::unique_ptr<sim::MujocoEnv> make_cheetah(const std::filesystem::path& mjcf_path,
                                             const sim::PhysicsOptions& options);

}  // namespace etank::envs
