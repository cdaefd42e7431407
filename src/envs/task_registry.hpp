#pragma once
// The tasks an etank process can build, by name: the built-in ones (pendulum, door, cheetah, door_robosuite) and
// any that a program, a plugin (envs/task_plugin.hpp) or the Python module adds with register_task.
//
//   envs::register_task({.name = "reacher", .default_model = "/abs/reacher.xml", .make = make_reacher});
//   auto env = envs::task_registry().make("reacher", physics);   // or stack::make_env({.name = "reacher"})
//
// A task is a sim::MujocoEnv subclass (see sim/mujoco_env.hpp for what it must say: spec, reset, observe,
// reward, metrics) and a factory building it on an MJCF file.
//
// Why one registry per process rather than one per caller: an environment is built by name wherever a
// configuration names it — the CLI's --env, a run's saved config.yaml when `train --resume` rebuilds it, a
// study's rollout, Python's make() — so the name → factory table must be reachable from all of them without
// threading it through every layer, as MuJoCo's own plugin table (mjp_registerPlugin) is. It is envs/'s only
// mutable state and is thread-safe: a mutex guards the table, a factory is copied out under it and runs outside
// it. Tasks are only added, never removed (a plugin's code stays loaded for the process's life). A TaskRegistry
// object of one's own (tests, a plugin's staging table) is independent of the process's.
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sim/mujoco_env.hpp"

namespace etank::envs {

// Builds the task on an MJCF file (already resolved: it exists) with the stack's physics options.
using TaskFactory =
    std::function<std::unique_ptr<sim::MujocoEnv>(const std::filesystem::path& mjcf, const sim::PhysicsOptions&)>;

struct TaskDefinition {
  std::string name;                     // [a-z0-9_]+, unique in a registry; also the TaskSpec's name
  std::filesystem::path default_model;  // MJCF: relative to the assets directory (sim::find_asset), or absolute
  TaskFactory make;
  std::string origin = "the program";  // who added it, for messages: "built-in", "plugin '/path/lib.so'", ...
};

class TaskRegistry {
 public:
  // Throws UserError naming the task and both origins when the name is taken, or naming what is wrong with
  // the definition (a name outside [a-z0-9_]+, no factory, no model).
  void add(TaskDefinition task);
  // Adds every task of `staged` or none: a clash with any of them throws before the first is added.
  void add_all(const TaskRegistry& staged);

  bool contains(const std::string& name) const;
  std::vector<std::string> names() const;  // in the order added
  std::vector<TaskDefinition> definitions() const;

  // Builds `name` on its default model, or on `model_file` (relative to the assets directory, or absolute).
  // Throws UserError for an unknown name (listing the known ones) or a missing or malformed model, and
  // whatever the task's factory throws.
  std::unique_ptr<sim::MujocoEnv> make(const std::string& name, const sim::PhysicsOptions& physics,
                                       const std::optional<std::filesystem::path>& model_file = std::nullopt) const;

 private:
  void check_addable(const TaskDefinition& task) const;  // callers hold mutex_

  mutable std::mutex mutex_;
  std::vector<TaskDefinition> tasks_;
};

// The process's registry, holding the built-in tasks from its first use.
TaskRegistry& task_registry();

// task_registry().add(task): the public registration.
void register_task(TaskDefinition task);

}  // namespace etank::envs
