#pragma once
// The one place environment stacks are composed: a task by name (envs/tasks.hpp) with the tank mode and the
// perturbations around it as wrappers:
//   task (MujocoEnv: tank, gate, monitor) → ForceField → PeriodicForceField → TimeLimit
//     → ExtendedTermination | ExtendedState
// Tank modes: core/tank_mode.hpp (paper Sec. IV).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/train_config.hpp"
#include "core/env.hpp"
#include "tank/energy_tank.hpp"
#include "tank/tank_ports.hpp"
#include "core/tank_mode.hpp"
#include "wrappers/force_field.hpp"
#include "wrappers/periodic_force_field.hpp"

namespace etank::stack {

struct EnvConfig {
  std::string name = "pendulum";
  tank::TankConfig tank;
  std::vector<tank::TankPort> tank_ports;  // named ports of the tank (empty: the paper's single tank)
  core::TankMode tank_mode = core::TankMode::off;
  std::optional<wrappers::ForceFieldConfig> force_field;
  std::optional<wrappers::PeriodicForce> periodic_force;
  double passivity_tolerance_j = 1e-6;
  double power_penalty_per_w = 0.0;  // λ of wrappers/power_penalty.hpp (reward − λ·Δe/T); 0 = not wrapped
  std::optional<int> max_episode_steps;  // time limit in agent steps (>= 1); the task's own when unset
  // Replaces the task's MJCF (a path relative to the assets directory, or absolute): model variants, tests.
  std::optional<std::filesystem::path> model_file;
};

// Throws UserError for an unknown name (listing the known ones), a bad tank config, tank ports that are not the
// task's joint groups, a missing or malformed model, an unknown force-field body, or Extended Termination with
// negative rewards.
std::unique_ptr<core::Env> make_env(const EnvConfig& config);

std::vector<std::string> known_env_names();

// The environment a training run describes (its env and tank sections), with episodes of max_episode_steps.
// Throws UserError naming the config key of a malformed force field.
EnvConfig env_config_of(const config::TrainConfig& config, int max_episode_steps);

}  // namespace etank::stack
