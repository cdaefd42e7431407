#include "envs/task_registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "envs/tasks.hpp"
#include "io/error.hpp"
#include "sim/model.hpp"

namespace etank::envs {
namespace {

// Names travel through flags, YAML keys, file names and Gymnasium ids: a conservative alphabet keeps them safe
// in all of them.
bool is_valid_task_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::vector<TaskDefinition>::const_iterator find_task(const std::vector<TaskDefinition>& tasks,
                                                      const std::string& name) {
  return std::find_if(tasks.begin(), tasks.end(), [&](const TaskDefinition& task) { return task.name == name; });
}

}  // namespace

void TaskRegistry::check_addable(const TaskDefinition& task) const {
  if (!is_valid_task_name(task.name)) {
    throw UserError(fmt::format("task '{}' from {}: a task name is lower-case letters, digits and '_'", task.name,
                                task.origin));
  }
  if (!task.make) throw UserError(fmt::format("task '{}' from {}: no factory", task.name, task.origin));
  if (task.default_model.empty()) {
    throw UserError(fmt::format("task '{}' from {}: no default model (MJCF file)", task.name, task.origin));
  }
  const auto taken = find_task(tasks_, task.name);
  if (taken != tasks_.end()) {
    throw UserError(fmt::format("task '{}' from {} is already registered (by {}): task names must be unique",
                                task.name, task.origin, taken->origin));
  }
}

void TaskRegistry::add(TaskDefinition task) {
  const std::lock_guard lock(mutex_);
  check_addable(task);
  tasks_.push_back(std::move(task));
}

void TaskRegistry::add_all(const TaskRegistry& staged) {
  const std::vector<TaskDefinition> incoming = staged.definitions();
  const std::lock_guard lock(mutex_);
  // Every one checked before any is added (the staged tasks are unique among themselves: staged.add saw to it).
  for (const TaskDefinition& task : incoming) check_addable(task);
  tasks_.insert(tasks_.end(), incoming.begin(), incoming.end());
}

bool TaskRegistry::contains(const std::string& name) const {
  const std::lock_guard lock(mutex_);
  return find_task(tasks_, name) != tasks_.end();
}

std::vector<std::string> TaskRegistry::names() const {
  const std::lock_guard lock(mutex_);
  std::vector<std::string> names;
  for (const TaskDefinition& task : tasks_) names.push_back(task.name);
  return names;
}

std::vector<TaskDefinition> TaskRegistry::definitions() const {
  const std::lock_guard lock(mutex_);
  return tasks_;
}

std::unique_ptr<sim::MujocoEnv> TaskRegistry::make(const std::string& name, const sim::PhysicsOptions& physics,
                                                   const std::optional<std::filesystem::path>& model_file) const {
  TaskDefinition task;
  {
    const std::lock_guard lock(mutex_);
    const auto found = find_task(tasks_, name);
    if (found == tasks_.end()) {
      std::vector<std::string> known;
      for (const TaskDefinition& t : tasks_) known.push_back(t.name);
      throw UserError(fmt::format("unknown environment '{}' (known: {})", name, fmt::join(known, ", ")));
    }
    task = *found;  // the factory runs outside the lock: it loads a model and may register nothing
  }
  return task.make(sim::find_asset(model_file.value_or(task.default_model)), physics);
}

// Never destroyed: its factories may hold a plugin's code or Python callables, which must not be destroyed at
// exit after the plugin or the interpreter is gone.
TaskRegistry& task_registry() {
  static TaskRegistry* const registry = [] {
    auto* tasks = new TaskRegistry;
    add_builtin_tasks(*tasks);
    return tasks;
  }();
  return *registry;
}

void register_task(TaskDefinition task) { task_registry().add(std::move(task)); }

}  // namespace etank::envs
