#pragma once
// Each subcommand of the `etank` binary lives in its own file and registers itself here.
#include <CLI/CLI.hpp>

namespace etank::cli {

void add_tank_command(CLI::App& app);       // tank_command.cpp
void add_bench_command(CLI::App& app);      // bench_command.cpp
void add_reproduce_pendulum_command(CLI::App& reproduce);  // reproduce_pendulum_command.cpp
void add_evaluate_command(CLI::App& app);   // evaluate_command.cpp

}  // namespace etank::cli
