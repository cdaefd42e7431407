#pragma once
// Each subcommand of the `etank` binary lives in its own file and registers itself here.
#include <CLI/CLI.hpp>

namespace etank::cli {

void add_tank_command(CLI::App& app);       // tank_command.cpp
void add_bench_command(CLI::App& app);      // bench_command.cpp
void add_reproduce_pendulum_command(CLI::App& reproduce);  // reproduce_pendulum_command.cpp
void add_reproduce_door_command(CLI::App& reproduce);      // reproduce_door_command.cpp
void add_reproduce_budget_command(CLI::App& reproduce);    // reproduce_budget_command.cpp
void add_task_energy_command(CLI::App& app);  // task_energy_command.cpp
void add_evaluate_command(CLI::App& app);   // evaluate_command.cpp
void add_film_command(CLI::App& app);       // film_command.cpp
void add_plot_command(CLI::App& app);       // plot_command.cpp

void add_status_command(CLI::App& app);     // status_command.cpp
void add_report_command(CLI::App& app);     // report_command.cpp
void add_sweep_command(CLI::App& app);      // sweep_command.cpp
void add_study_task_command(CLI::App& app); // study_task_command.cpp (hidden: what Slurm tasks run)

void add_train_command(CLI::App& app);      // train_command.cpp (built when etank_rl exists)
void add_bench_learner_command(CLI::App& bench);  // bench_learner_command.cpp (built when etank_rl exists)
void add_replay_evaluations_command(CLI::App& app);  // replay_evaluations_command.cpp (built when etank_rl exists)

}  // namespace etank::cli
