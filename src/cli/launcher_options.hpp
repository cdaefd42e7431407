#pragma once
// The flags that choose where a study's stages run, shared by `reproduce pendulum` and `sweep`:
// --launcher local|slurm, --jobs for the local pool, --slurm-* for sbatch.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "experiments/launcher.hpp"

namespace etank::cli {

struct LauncherFlags {
  std::string launcher = "local";
  int jobs = 2;
  std::string slurm_partition, slurm_time, slurm_mem;
  int slurm_cpus_per_task = 1;
  std::vector<std::string> slurm_args;
  bool wait = false;
};

void add_launcher_options(CLI::App* command, LauncherFlags& flags);

// The launcher the flags ask for; throws UserError for an unknown one.
std::unique_ptr<experiments::Launcher> make_launcher(const LauncherFlags& flags);

// The flags again as arguments, for the command that resumes a study.
std::vector<std::string> launcher_arguments(const LauncherFlags& flags);

}  // namespace etank::cli
