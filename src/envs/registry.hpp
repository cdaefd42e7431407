#pragma once
// Environments by name, with the tank mode and perturbations composed around the task as wrappers:
//   task (MujocoEnv: tank, gate, monitor) → ForceField → TimeLimit → ExtendedTermination | ExtendedState
// Tank modes (paper Sec. IV):
//   off                   no gate; ê is still measured (how the task energy e* is estimated)
//   inference             gate: after depletion the torque is zero for the rest of the episode
//   extended_termination  gate, and depletion ends the episode with terminated = true
//   extended_state        gate, and the observation gets e_k / e0 appended
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "envs/env.hpp"
#include "tank/energy_tank.hpp"
#include "wrappers/force_field.hpp"

namespace etank::envs {

enum class TankMode { off, inference, extended_termination, extended_state };

std::string_view to_string(TankMode mode);
// Throws UserError naming the text and listing the modes.
TankMode parse_tank_mode(std::string_view text);
bool gates_torque(TankMode mode);  // every mode but off

struct EnvConfig {
  std::string name = "pendulum";
  tank::TankConfig tank;
  TankMode tank_mode = TankMode::off;
  std::optional<wrappers::ForceFieldConfig> force_field;
  double passivity_tolerance_j = 1e-6;
  // Replaces the task's MJCF (a path relative to the assets directory, or absolute): model variants, tests.
  std::optional<std::filesystem::path> model_file;
};

// Throws UserError for an unknown name (listing the known ones), a bad tank config, a missing or malformed
// model, an unknown force-field body, or Extended Termination with negative rewards.
std::unique_ptr<Env> make_env(const EnvConfig& config);

std::vector<std::string> known_env_names();

}  // namespace etank::envs
