#include "cli/plugin_options.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "envs/task_plugin.hpp"
#include "envs/task_registry.hpp"

namespace etank::cli {
namespace {

constexpr std::string_view kFlag = "--plugin";
constexpr const char* kEnvironmentVariable = "ETANK_PLUGINS";

void add_once(std::vector<std::string>& paths, std::string path) {
  if (!path.empty() && std::find(paths.begin(), paths.end(), path) == paths.end()) paths.push_back(std::move(path));
}

}  // namespace

std::vector<std::string> requested_plugins(int argc, const char* const* argv) {
  std::vector<std::string> paths;
  if (const char* listed = std::getenv(kEnvironmentVariable); listed != nullptr) {
    std::string_view rest = listed;
    while (!rest.empty()) {
      const std::size_t colon = rest.find(':');
      add_once(paths, std::string(rest.substr(0, colon)));
      rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
    }
  }
  for (int i = 1; i < argc; ++i) {
    const std::string_view argument = argv[i];
    if (argument == "--") break;
    if (argument == kFlag && i + 1 < argc) {
      add_once(paths, argv[++i]);
    } else if (argument.starts_with(kFlag) && argument.size() > kFlag.size() && argument[kFlag.size()] == '=') {
      add_once(paths, std::string(argument.substr(kFlag.size() + 1)));
    }
  }
  return paths;
}

void load_plugins(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) envs::load_task_plugin(path, envs::task_registry());
}

void export_plugins(const std::vector<std::string>& paths) {
  if (paths.empty()) return;
  std::string listed;
  for (const std::string& path : paths) {
    // Absolute, so that a child started in another directory opens the same file.
    const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
    listed += (listed.empty() ? "" : ":") + absolute;
  }
  // main owns the process and calls this before any command runs, so nothing reads the environment meanwhile.
  setenv(kEnvironmentVariable, listed.c_str(), 1);
}

void add_plugin_option(CLI::App& app, std::vector<std::string>& paths) {
  app.add_option("--plugin", paths,
                 "Task plugin to load (a shared library whose ETANK_TASK_PLUGIN entry point registers tasks; "
                 "repeatable, also from ETANK_PLUGINS=a.so:b.so): its tasks become --env names")
      ->type_name("LIB.so");
  app.fallthrough();
}

}  // namespace etank::cli
