#pragma once
// Task plugins: a shared library that registers tasks into the registry it is handed, so that the stock `etank`
// CLI (`--plugin lib.so`) or the Python module (`etank.load_plugin`) can run a task etank was not built with.
//
// A plugin is a small C++ library linking etank::envs (find_package(etank COMPONENTS sim)), built against the
// same etank version, with one entry point:
//
//   #include <etank/envs/task_plugin.hpp>
//   ETANK_TASK_PLUGIN(registry) {
//     registry.add({.name = "reacher", .default_model = REACHER_MJCF, .make = make_reacher});
//   }
//
// The entry point gets a staging registry: its tasks join the process's (task_registry()) only if all of them
// are new, so a refused plugin adds nothing — register into it, not through register_task() or a static
// initialiser, which would bypass that and the plugin's name in messages. See examples/custom_task/.
#include <filesystem>
#include <vector>

#include "envs/task_registry.hpp"

namespace etank::envs {

// Bumped whenever TaskRegistry, TaskDefinition or MujocoEnv change layout: a plugin built against another
// value is refused by name rather than run into undefined behaviour.
inline constexpr int kTaskPluginAbi = 1;

// Loads the plugin at `path` (dlopen, RTLD_NOW | RTLD_LOCAL; never unloaded) and adds its tasks to `registry`.
// Returns the names it added. Throws UserError, one line naming the path and the cause: no such file; not a
// loadable library (the loader's message); no etank_register_tasks entry point (not an etank task plugin);
// built for another plugin ABI; its entry point threw; it registered nothing; a name already registered.
std::vector<std::string> load_task_plugin(const std::filesystem::path& path, TaskRegistry& registry);

}  // namespace etank::envs

// The plugin's entry points, C linkage so the loader finds them by name.
#define ETANK_TASK_PLUGIN(registry_name)                                                       \
  extern "C" int etank_task_plugin_abi() { return ::etank::envs::kTaskPluginAbi; }             \
  extern "C" void etank_register_tasks(::etank::envs::TaskRegistry& registry_name)
