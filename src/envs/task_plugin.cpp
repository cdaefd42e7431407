#include "envs/task_plugin.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <exception>
#include <system_error>

#include "io/error.hpp"

namespace etank::envs {
namespace {

using AbiFunction = int (*)();
using RegisterFunction = void (*)(TaskRegistry&);

struct LibraryCloser {
  void operator()(void* handle) const {
    if (handle != nullptr) dlclose(handle);
  }
};
using LibraryHandle = std::unique_ptr<void, LibraryCloser>;

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& cause) {
  throw UserError(fmt::format("plugin '{}': {}", path.string(), cause));
}

LibraryHandle open_library(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) refuse(path, "no such file");
  if (std::filesystem::is_directory(path, error)) refuse(path, "is a directory, not a shared library");
  // A path without a slash would be searched for on the loader's path rather than opened where named.
  const std::string opened = path.has_parent_path() ? path.string() : (std::filesystem::path(".") / path).string();
  LibraryHandle handle(dlopen(opened.c_str(), RTLD_NOW | RTLD_LOCAL));
  if (!handle) {
    const char* message = dlerror();
    refuse(path, fmt::format("not a loadable shared library ({})", message != nullptr ? message : "unknown error"));
  }
  return handle;
}

template <typename Function>
Function find_entry_point(void* handle, const char* name) {
  dlerror();  // clear a stale error
  return reinterpret_cast<Function>(dlsym(handle, name));
}

}  // namespace

std::vector<std::string> load_task_plugin(const std::filesystem::path& path, TaskRegistry& registry) {
  LibraryHandle handle = open_library(path);
  const auto abi = find_entry_point<AbiFunction>(handle.get(), "etank_task_plugin_abi");
  const auto register_tasks = find_entry_point<RegisterFunction>(handle.get(), "etank_register_tasks");
  if (abi == nullptr || register_tasks == nullptr) {
    refuse(path, "not an etank task plugin (it defines no etank_register_tasks: declare its entry point with "
                 "ETANK_TASK_PLUGIN from <etank/envs/task_plugin.hpp>)");
  }
  if (abi() != kTaskPluginAbi) {
    refuse(path, fmt::format("built for etank task plugin ABI {}, this etank has ABI {}: rebuild it against "
                             "this etank",
                             abi(), kTaskPluginAbi));
  }
  TaskRegistry staged;
  try {
    register_tasks(staged);
  } catch (const std::exception& error) {
    refuse(path, fmt::format("its registration failed: {}", error.what()));
  }
  std::vector<TaskDefinition> tasks = staged.definitions();
  if (tasks.empty()) refuse(path, "registered no task");
  TaskRegistry labelled;  // the origin every message about these tasks will name
  for (TaskDefinition& task : tasks) {
    task.origin = fmt::format("plugin '{}'", path.string());
    labelled.add(std::move(task));
  }
  registry.add_all(labelled);
  handle.release();  // its factories are in the registry now: the code stays loaded for the process's life
  return labelled.names();
}

}  // namespace etank::envs
