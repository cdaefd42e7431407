// etank: energy-aware reinforcement learning with virtual energy tanks.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/plugin_options.hpp"
#include "io/error.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/process.hpp"

#ifndef ETANK_VERSION
#define ETANK_VERSION "unknown"
#endif

namespace {

// Stop signals are requests from the first instant: this runs from the executable's preinit array, before the
// shared libraries' static initialisers (libtorch's alone take most of a second), which would otherwise leave
// a signal in that time its default action. It touches only constant-initialised state.
void install_handlers_before_static_initialisers(int, char**, char**) {
  etank::runtime::install_interrupt_handlers();
}
[[gnu::section(".preinit_array"), gnu::used]] void (*const install_handlers_first)(int, char**, char**) =
    install_handlers_before_static_initialisers;

}  // namespace

int main(int argc, char** argv) {
  try {
    etank::runtime::initialize_process();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "etank: internal error: %s\n", error.what());
    return 3;
  }
  // Before the command line is parsed: the plugins' tasks must be --env names for the commands' help and checks.
  const std::vector<std::string> plugins = etank::cli::requested_plugins(argc, argv);
  try {
    etank::cli::load_plugins(plugins);
    etank::cli::export_plugins(plugins);
  } catch (const etank::UserError& error) {
    std::fprintf(stderr, "etank: error: %s\n", error.what());
    return 2;
  }
  CLI::App app{"etank — virtual energy tanks for passive reinforcement learning in robotics"};
  app.set_version_flag("--version", std::string("etank ") + ETANK_VERSION);
  app.require_subcommand(1);
  std::vector<std::string> parsed_plugins;  // loaded above; declared so the parser accepts and documents the flag
  etank::cli::add_plugin_option(app, parsed_plugins);
  etank::cli::add_tank_command(app);
  etank::cli::add_bench_command(app);
  etank::cli::add_task_energy_command(app);
  etank::cli::add_evaluate_command(app);
  etank::cli::add_film_command(app);
  etank::cli::add_plot_command(app);
#ifdef ETANK_HAVE_RL
  etank::cli::add_train_command(app);
  etank::cli::add_replay_evaluations_command(app);
#endif
  auto* reproduce = app.add_subcommand("reproduce", "Reproduce the paper's experiments end to end");
  reproduce->require_subcommand(1);
  etank::cli::add_reproduce_pendulum_command(*reproduce);
  etank::cli::add_reproduce_door_command(*reproduce);
  etank::cli::add_reproduce_budget_command(*reproduce);
  etank::cli::add_sweep_command(app);
  etank::cli::add_status_command(app);
  etank::cli::add_report_command(app);
  etank::cli::add_study_task_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& request) {
    return app.exit(request);
  } catch (const CLI::CallForAllHelp& request) {
    return app.exit(request);
  } catch (const CLI::CallForVersion& request) {
    return app.exit(request);
  } catch (const CLI::ParseError& error) {
    // CLI11's own report spans two lines (message + "Run with --help"); every etank error is one line.
    std::fprintf(stderr, "etank: error: %s (see --help)\n", error.what());
    return 2;
  } catch (const etank::runtime::Interrupted& error) {
    std::fprintf(stderr, "etank: %s\n", error.what());
    return 128 + etank::runtime::interrupt_signal();
  } catch (const etank::UserError& error) {
    std::fprintf(stderr, "etank: error: %s\n", error.what());
    return 2;
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "etank: error: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "etank: internal error: %s\n", error.what());
    return 3;
  }
  return 0;
}
