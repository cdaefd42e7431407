#pragma once
// The built-in tasks, each a name, its MJCF beside it in assets/ and its factory, and the process registry's
// shorthands. A task is the bottom of an environment stack (MujocoEnv: physics, tank, gate, monitor);
// stack/registry.hpp composes the wrappers on top. Tasks from outside: envs/task_registry.hpp.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "envs/task_registry.hpp"
#include "sim/mujoco_env.hpp"

namespace etank::envs {

// Adds pendulum, door, cheetah and door_robosuite (origin "built-in") to `registry`.
void add_builtin_tasks(TaskRegistry& registry);

// task_registry().names(): the built-in tasks and every one registered since.
std::vector<std::string> task_names();

// task_registry().make(...): builds the task `name` on its own MJCF, or on `model_file` (relative to the assets
// directory, or absolute) when given. Throws UserError for an unknown name (listing the known ones) or a missing
// or malformed model.
std::unique_ptr<sim::MujocoEnv> make_task(const std::string& name, const sim::PhysicsOptions& physics,
                                          const std::optional<std::filesystem::path>& model_file = std::nullopt);

}  // namespace etank::envs
