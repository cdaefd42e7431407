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

constexpr std::array<TankMode, 4> kTankModes = {TankMode::off, TankMode::inference,
                                                TankMode::extended_termination, TankMode::extended_state};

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

std::string_view to_string(TankMode mode) {
  switch (mode) {
    case TankMode::off: return "off";
    case TankMode::inference: return "inference";
    case TankMode::extended_termination: return "extended_termination";
    case TankMode::extended_state: return "extended_state";
  }
  return "?";
}

TankMode parse_tank_mode(std::string_view text) {
  for (TankMode mode : kTankModes) {
    if (text == to_string(mode)) return mode;
  }
  throw UserError(fmt::format("unknown tank mode '{}' (known: off, inference, extended_termination, "
                              "extended_state)",
                              text));
}

bool gates_torque(TankMode mode) { return mode != TankMode::off; }

std::vector<std::string> known_env_names() {
  std::vector<std::string> names;
  for (const RegisteredTask& task : registered_tasks()) names.emplace_back(task.name);
  return names;
}

std::unique_ptr<Env> make_env(const EnvConfig& config) {
  const RegisteredTask& task = find_task(config.name);
  sim::PhysicsOptions physics;
  physics.tank = validated(config.tank);
  physics.gate_enabled = gates_torque(config.tank_mode);
  physics.passivity_tolerance_j = config.passivity_tolerance_j;
  const std::filesystem::path mjcf = sim::find_asset(config.model_file.value_or(task.default_asset));

  std::unique_ptr<sim::MujocoEnv> task_env = task.make(mjcf, physics);
  sim::MujocoEnv& physics_env = *task_env;
  const int max_steps = task_env->spec().max_episode_steps;
  std::unique_ptr<Env> env = std::move(task_env);
  if (config.force_field) {
    env = std::make_unique<wrappers::ForceField>(std::move(env), physics_env, *config.force_field);
  }
  env = std::make_unique<wrappers::TimeLimit>(std::move(env), max_steps);
  if (config.tank_mode == TankMode::extended_termination) {
    env = std::make_unique<wrappers::ExtendedTermination>(std::move(env));
  } else if (config.tank_mode == TankMode::extended_state) {
    env = std::make_unique<wrappers::ExtendedState>(std::move(env), config.tank.initial_energy_j);
  }
  return env;
}

}  // namespace etank::envs
