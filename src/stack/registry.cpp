#include "stack/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <stdexcept>

#include "envs/tasks.hpp"
#include "io/error.hpp"
#include "wrappers/extended_state.hpp"
#include "wrappers/extended_termination.hpp"
#include "wrappers/power_penalty.hpp"
#include "wrappers/time_limit.hpp"

namespace etank::stack {
namespace {

tank::TankConfig validated(const tank::TankConfig& config) {
  try {
    tank::validate(config);
  } catch (const std::invalid_argument& error) {
    throw UserError(fmt::format("tank configuration: {}", error.what()));
  }
  return config;
}

std::vector<tank::TankPort> validated(const std::vector<tank::TankPort>& ports) {
  if (ports.empty()) return ports;
  try {
    tank::validate_ports(ports);
  } catch (const std::invalid_argument& error) {
    throw UserError(error.what());
  }
  return ports;
}

}  // namespace

std::vector<std::string> known_env_names() { return envs::task_names(); }

std::unique_ptr<core::Env> make_env(const EnvConfig& config) {
  sim::PhysicsOptions physics;
  physics.tank = validated(config.tank);
  physics.tank_ports = validated(config.tank_ports);
  physics.gate_enabled = core::gates_torque(config.tank_mode);
  physics.passivity_tolerance_j = config.passivity_tolerance_j;

  std::unique_ptr<sim::MujocoEnv> task_env = envs::make_task(config.name, physics, config.model_file);
  const int max_steps = config.max_episode_steps.value_or(task_env->spec().max_episode_steps);
  if (max_steps < 1) throw UserError(fmt::format("episode length {} steps: must be >= 1", max_steps));
  std::unique_ptr<core::Env> env = std::move(task_env);
  if (config.force_field) {
    env = std::make_unique<wrappers::ForceField>(std::move(env), *config.force_field);
  }
  if (config.periodic_force) {
    env = std::make_unique<wrappers::PeriodicForceField>(std::move(env), *config.periodic_force);
  }
  env = std::make_unique<wrappers::TimeLimit>(std::move(env), max_steps);
  if (config.power_penalty_per_w != 0.0) {
    env = std::make_unique<wrappers::PowerPenalty>(std::move(env), config.power_penalty_per_w);
  }
  if (config.tank_mode == core::TankMode::extended_termination) {
    env = std::make_unique<wrappers::ExtendedTermination>(std::move(env));
  } else if (config.tank_mode == core::TankMode::extended_state) {
    env = std::make_unique<wrappers::ExtendedState>(std::move(env), config.tank.initial_energy_j);
  }
  return env;
}

EnvConfig env_config_of(const config::TrainConfig& c, int max_episode_steps) {
  EnvConfig e;
  e.name = c.env.name;
  e.tank_mode = c.tank.mode;
  e.tank = c.tank.settings();
  e.tank_ports = c.tank.ports;
  e.passivity_tolerance_j = c.env.passivity_tolerance_j;
  e.power_penalty_per_w = c.env.power_penalty_per_w;
  e.max_episode_steps = max_episode_steps;
  try {
    if (c.env.force) e.force_field = wrappers::parse_force_field(*c.env.force);
    if (c.env.periodic_force) e.periodic_force = wrappers::parse_periodic_force(*c.env.periodic_force);
  } catch (const UserError& error) {
    throw UserError(fmt::format("config env.force / env.periodic_force: {}", error.what()));
  }
  return e;
}

}  // namespace etank::stack
