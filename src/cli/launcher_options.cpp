#include "cli/launcher_options.hpp"

#include <fmt/format.h>

#include "experiments/jobs.hpp"
#include "experiments/local_launcher.hpp"
#include "experiments/slurm_launcher.hpp"
#include "io/error.hpp"

namespace etank::cli {

void add_launcher_options(CLI::App* command, LauncherFlags& flags) {
  command->add_option("--launcher", flags.launcher, "Where the stages run: local (child processes) or slurm (sbatch)")
      ->capture_default_str();
  command->add_option("--jobs", flags.jobs, "Local launcher: tasks run in parallel processes")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  command->add_option("--slurm-partition", flags.slurm_partition, "Slurm: partition (default: the cluster's)");
  command->add_option("--slurm-time", flags.slurm_time, "Slurm: time limit per task, e.g. 02:00:00");
  command->add_option("--slurm-cpus-per-task", flags.slurm_cpus_per_task, "Slurm: CPUs (= BLAS threads) per task")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  command->add_option("--slurm-mem", flags.slurm_mem, "Slurm: memory per task, e.g. 4G");
  command->add_option("--slurm-arg", flags.slurm_args, "Slurm: any other sbatch argument (repeatable)");
  command->add_flag("--wait", flags.wait, "Slurm: wait until the study finishes and fail if a task failed");
}

std::unique_ptr<experiments::Launcher> make_launcher(const LauncherFlags& flags) {
  if (flags.launcher == "local") {
    return std::make_unique<experiments::LocalLauncher>(experiments::current_executable(), flags.jobs);
  }
  if (flags.launcher == "slurm") {
    experiments::SlurmOptions options;
    options.etank = experiments::current_executable();
    options.partition = flags.slurm_partition;
    options.time_limit = flags.slurm_time;
    options.memory = flags.slurm_mem;
    options.cpus_per_task = flags.slurm_cpus_per_task;
    options.extra_args = flags.slurm_args;
    options.wait = flags.wait;
    return std::make_unique<experiments::SlurmLauncher>(std::move(options));
  }
  throw UserError(fmt::format("--launcher {}: unknown launcher (known: local, slurm)", flags.launcher));
}

std::vector<std::string> launcher_arguments(const LauncherFlags& flags) {
  if (flags.launcher == "local") return {"--jobs", std::to_string(flags.jobs)};
  std::vector<std::string> args{"--launcher", flags.launcher};
  if (!flags.slurm_partition.empty()) args.insert(args.end(), {"--slurm-partition", flags.slurm_partition});
  if (!flags.slurm_time.empty()) args.insert(args.end(), {"--slurm-time", flags.slurm_time});
  if (!flags.slurm_mem.empty()) args.insert(args.end(), {"--slurm-mem", flags.slurm_mem});
  args.insert(args.end(), {"--slurm-cpus-per-task", std::to_string(flags.slurm_cpus_per_task)});
  for (const auto& a : flags.slurm_args) args.push_back("--slurm-arg=" + a);
  return args;
}

}  // namespace etank::cli
