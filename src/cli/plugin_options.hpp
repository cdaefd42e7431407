#pragma once
// Task plugins for the stock CLI (envs/task_plugin.hpp): `etank --plugin lib.so evaluate --env my_task …`, the
// flag repeatable and accepted before or after the subcommand, and ETANK_PLUGINS (paths separated by ':') for
// environments that outlive one command line. They are loaded before the command line is parsed, so that
// --env's help and checks know their tasks; main then exports the set in ETANK_PLUGINS, so the etank processes a
// study starts (local jobs, Slurm tasks) load the same plugins.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace etank::cli {

// The plugin paths of ETANK_PLUGINS and of every `--plugin PATH` / `--plugin=PATH` in argv (up to a "--"), each
// once, in that order.
std::vector<std::string> requested_plugins(int argc, const char* const* argv);

// Loads each into the process's task registry. Throws UserError naming the plugin and the cause (missing, not a
// plugin, a task name registered twice, ...); on a throw, the plugins before it stay loaded and the process is
// expected to exit.
void load_plugins(const std::vector<std::string>& paths);

// ETANK_PLUGINS = the paths, for the processes this one starts.
void export_plugins(const std::vector<std::string>& paths);

// Declares --plugin on the top-level app (loaded already: the flag is for --help and the parser) and lets every
// subcommand pass it up, so it is accepted after the subcommand too.
void add_plugin_option(CLI::App& app, std::vector<std::string>& paths);

}  // namespace etank::cli
