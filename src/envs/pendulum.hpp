#pragma once
// The paper's Pendulum (Sec. V) on assets/pendulum.xml: β is the hinge angle (β = 0 horizontal, sin β = 1
// upright), torque control at 50 Hz (2 RK4 substeps of 0.01 s), 500 steps per episode.
//   reset:       β0 ~ N(−π/2, 0.05π) (standard deviation 0.05π rad), β̇0 = 0
//   observation: [sin β, cos β, tanh β̇]
//   reward:      1 / (1 + |sin β − 1| + 0.1 |tanh β̇| + 0.01 |τ|), τ the applied torque [N·m]: in (0, 1]
//   metric:      position_error d = 1 − sin β
#include <filesystem>
#include <memory>

#include "sim/mujoco_env.hpp"

namespace etank::envs {

inline constexpr const char* kPendulumAsset = "pendulum.xml";

// Throws UserError if the model lacks the hinge joint "hinge" driven by exactly one actuator.
std::unique_ptr<sim::MujocoEnv> make_pendulum(const std::filesystem::path& mjcf_path,
                                              const sim::PhysicsOptions& options);

}  // namespace etank::envs
