#include "envs/tasks.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <functional>

#include "envs/cheetah.hpp"
#include "envs/door.hpp"
#include "envs/door_robosuite.hpp"
#include "envs/pendulum.hpp"
#include "io/error.hpp"
#include "sim/model.hpp"

namespace etank::envs {
namespace {

using TaskFactory =
    std::function<std::unique_ptr<sim::MujocoEnv>(const std::filesystem::path&, const sim::PhysicsOptions&)>;

struct RegisteredTask {
  const char* name;
  const char* default_asset;  // MJCF, relative to the assets directory
  TaskFactory make;
};

// Add a task here: its name, its MJCF beside it in assets/, its factory.
const std::vector<RegisteredTask>& registered_tasks() {
  static const std::vector<RegisteredTask> tasks = {
      {"pendulum", kPendulumAsset, make_pendulum},
      {"door", kDoorAsset,
       [](const std::filesystem::path& mjcf, const sim::PhysicsOptions& physics) { return make_door(mjcf, physics); }},
      {"cheetah", kCheetahAsset, make_cheetah},
      {"door_robosuite", kDoorRobosuiteAsset, make_door_robosuite},
  };
  return tasks;
}

}  // namespace

std::vector<std::string> task_names() {
  std::vector<std::string> names;
  for (const RegisteredTask& task : registered_tasks()) names.emplace_back(task.name);
  return names;
}

std::unique_ptr<sim::MujocoEnv> make_task(const std::string& name, const sim::PhysicsOptions& physics,
                                          const std::optional<std::filesystem::path>& model_file) {
  for (const RegisteredTask& task : registered_tasks()) {
    if (name == task.name) return task.make(sim::find_asset(model_file.value_or(task.default_asset)), physics);
  }
  throw UserError(fmt::format("unknown environment '{}' (known: {})", name, fmt::join(task_names(), ", ")));
}

}  // namespace etank::envs
