#include "envs/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <functional>
#include <stdexcept>

#include "envs/door.hpp"
#include "envs/pendulum.hpp"
#include "io/error.hpp"
#include "wrappers/extended_state.hpp"
#include "wrappers/extended_termination.hpp"
#include "wrappers/time_limit.hpp"

namespace etank::envs {
namespace {

using TaskFactory =
    std::function<std::unique_ptr<sim::MujocoEnv>(const std::filesystem::path&, const sim::PhysicsOptions&)>;

struct RegisteredTask {
  const char* name;
  const char* default_asset;  // MJCF, relative to the assets directory
  TaskFactory make;
};

// The one list of tasks. Add a task here: its name, its MJCF beside it in assets/, its factory.
const std::vector<RegisteredTask>& registered_tasks() {
  static const std::vector<RegisteredTask> tasks = {
      {"pendulum", kPendulumAsset, make_pendulum},
      {"door", kDoorAsset,
       [](const std::filesystem::path& mjcf, const sim::PhysicsOptions& physics) { return make_door(mjcf, physics); }},
  };
  return tasks;
}

const RegisteredTask& find_task(const std::string& name) {
  for (const RegisteredTask& task : registered_tasks()) {
    if (name == task.name) return task;
  }
  throw UserError(fmt::format("unknown environment '{}' (known: {})", name, fmt::join(known_env_names(), ", ")));
}

tank::TankConfig validated(const tank::TankConfig& config) {
  try {
    tank::validate(config);
  } catch (const std::invalid_argument& error) {
    throw UserError(fmt::format("tank configuration: {}", error.what()));
  }
  return config;
}

}  // namespace

std::vector<std::string> known_env_names() {
  std::vector<std::string> names;
  for (const RegisteredTask& task : registered_tasks()) names.emplace_back(task.name);
  return names;
}

std::unique_ptr<Env> make_env(const EnvConfig& config) {
  const RegisteredTask& task = find_task(config.name);
  sim::PhysicsOptions physics;
  physics.tank = validated(config.tank);
  physics.gate_enabled = tank::gates_torque(config.tank_mode);
  physics.passivity_tolerance_j = config.passivity_tolerance_j;
  const std::filesystem::path mjcf = sim::find_asset(config.model_file.value_or(task.default_asset));

  std::unique_ptr<sim::MujocoEnv> task_env = task.make(mjcf, physics);
  sim::MujocoEnv& physics_env = *task_env;
  const int max_steps = config.max_episode_steps.value_or(task_env->spec().max_episode_steps);
  if (max_steps < 1) throw UserError(fmt::format("episode length {} steps: must be >= 1", max_steps));
  std::unique_ptr<Env> env = std::move(task_env);
  if (config.force_field) {
    env = std::make_unique<wrappers::ForceField>(std::move(env), physics_env, *config.force_field);
  }
  if (config.periodic_force) {
    env = std::make_unique<wrappers::PeriodicForceField>(std::move(env), physics_env, *config.periodic_force);
  }
  env = std::make_unique<wrappers::TimeLimit>(std::move(env), max_steps);
  if (config.tank_mode == tank::TankMode::extended_termination) {
    env = std::make_unique<wrappers::ExtendedTermination>(std::move(env));
  } else if (config.tank_mode == tank::TankMode::extended_state) {
    env = std::make_unique<wrappers::ExtendedState>(std::move(env), config.tank.initial_energy_j);
  }
  return env;
}

EnvConfig env_config_of(const config::TrainConfig& c, int max_episode_steps) {
  EnvConfig e;
  e.name = c.env.name;
  e.tank_mode = c.tank.mode;
  e.tank.initial_energy_j = c.tank.initial_energy_j;
  e.tank.threshold_j = c.tank.threshold_j;
  e.tank.rule = c.tank.rule;
  e.tank.max_energy_j = c.tank.max_energy_j;
  e.passivity_tolerance_j = c.env.passivity_tolerance_j;
  e.max_episode_steps = max_episode_steps;
  try {
    if (c.env.force) e.force_field = wrappers::parse_force_field(*c.env.force);
    if (c.env.periodic_force) e.periodic_force = wrappers::parse_periodic_force(*c.env.periodic_force);
  } catch (const UserError& error) {
    throw UserError(fmt::format("config env.force / env.periodic_force: {}", error.what()));
  }
  return e;
}

}  // namespace etank::envs
