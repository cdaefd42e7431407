// `etank train`: trains SAC (gSDE) on an environment with the tank in any of its modes ("passivization in
// training" when the mode gates), into a run directory that can be resumed.
//   etank train --config configs/pendulum.yaml --out runs/NAME [--seed S] [--threads T] [--set k=v ...]
//               [--tank MODE --tank-init E ...] [--no-buffer-checkpoint]
//   etank train --resume runs/NAME [--threads T] [--set schedule.training_episodes=N]
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/budget_flags.hpp"
#include "cli/commands.hpp"
#include "cli/env_options.hpp"
#include "cli/validators.hpp"
#include "config/train_config.hpp"
#include "io/error.hpp"
#include "experiments/study_files.hpp"
#include "io/directory_lock.hpp"
#include "io/output_dir.hpp"
#include "rl/memory_budget.hpp"
#include "rl/run_files.hpp"
#include "rl/trainer.hpp"
#include "runtime/blas.hpp"
#include "runtime/interrupt.hpp"
#include "stack/registry.hpp"
#include "tank/tank_fields.hpp"

namespace etank::cli {
namespace fs = std::filesystem;
namespace {

struct TrainCommandOptions {
  std::string config_path, out, resume;
  std::optional<std::uint64_t> seed;
  std::optional<int> threads;
  std::vector<std::string> overrides;
  bool no_buffer_checkpoint = false;
  bool overwrite = false;
  std::string tank_init_from;     // a task-energy output directory: e0 = its recommended e0 × scale
  double tank_init_scale = 1.0;
  BudgetFlags budget;             // energy limits relative to a measured policy (cli/budget_flags.hpp)
  EnvOptions env;
};

bool given(CLI::App* command, const std::string& flag) { return command->get_option(flag)->count() > 0; }

// The flags that set something a run records in its config.yaml (all but --threads and --resume itself): the
// tank's settings' flags (tank/tank_fields.hpp) and these.
std::vector<std::string> setting_flags() {
  std::vector<std::string> flags = {"--config", "--out",   "--seed",           "--env",
                                    "--tank",   "--tank-init-from", "--tank-init-scale", "--tank-ports",
                                    "--force",  "--force-periodic", "--passivity-tol",   "--no-buffer-checkpoint",
                                    "--overwrite"};
  tank::for_each_tank_field([&](const auto& setting) { flags.emplace_back(setting.flag); });
  flags.insert(flags.end(), budget_flag_names().begin(), budget_flag_names().end());
  return flags;
}

// A resumed run continues exactly as recorded. The changes accepted are more training episodes, given as
// --set schedule.training_episodes=N, and the learner implementation, --set sac.learner=autograd|fused (the same
// maths; either reads the other's checkpoints); everything else would change the run behind its record.
config::TrainConfig resumed_config(const TrainCommandOptions& o, CLI::App* command) {
  for (const std::string& flag : setting_flags()) {
    if (given(command, flag))
      throw UserError(
          fmt::format("--resume continues {} exactly as recorded in its config.yaml: {} would change "
                      "the run; start a new run with --out to train differently (with --resume only "
                      "--threads and --set schedule.training_episodes=N are accepted)",
                      o.resume, flag));
  }
  for (const std::string& assignment : o.overrides) {
    if (!assignment.starts_with("schedule.training_episodes=") && !assignment.starts_with("sac.learner="))
      throw UserError(
          fmt::format("--resume {}: --set {} would change the recorded run; only "
                      "--set schedule.training_episodes=N (to train longer) and sac.learner=… are accepted",
                      o.resume, assignment));
  }
  const fs::path saved_path = fs::path(o.resume) / rl::kRunConfigFile;
  if (!fs::exists(saved_path) || !fs::is_directory(fs::path(o.resume) / "checkpoints"))
    throw UserError(
        fmt::format("--resume {}: not a training run directory (no config.yaml and checkpoints/)", o.resume));
  const config::TrainConfig saved = config::load_train_config(saved_path.string());
  config::TrainConfig c = config::load_train_config(saved_path.string(), o.overrides);
  if (o.threads) c.run.threads = *o.threads;
  const std::string incompatible = config::resume_incompatibility(saved, c);
  if (!incompatible.empty()) throw UserError(fmt::format("cannot resume {}: {}", o.resume, incompatible));
  if (c.schedule.training_episodes != saved.schedule.training_episodes)
    fmt::print("extending {} from {} to {} training episodes\n", o.resume, saved.schedule.training_episodes,
               c.schedule.training_episodes);
  return c;
}

// e0 from a task-energy run (how a study hands e*(φ∞) to φ_e0 without knowing it when it plans the runs).
double initial_energy_from(const TrainCommandOptions& o, CLI::App* command) {
  if (given(command, "--tank-init"))
    throw UserError("--tank-init and --tank-init-from both set e0: give one of them");
  return o.tank_init_scale * experiments::read_recommended_initial_energy(o.tank_init_from);
}

// The config file with --set, then the explicit flags on top: the whole run, environment included.
config::TrainConfig new_run_config(const TrainCommandOptions& o, CLI::App* command) {
  if (o.config_path.empty()) throw UserError("--config FILE is required (or --resume RUN_DIR)");
  if (o.out.empty()) throw UserError("--out DIR is required (the run directory to create)");
  if (given(command, "--tank-init-scale") && !given(command, "--tank-init-from"))
    throw UserError("--tank-init-scale scales the e0 of --tank-init-from DIR: give that too");
  config::TrainConfig c = config::load_train_config(o.config_path, o.overrides);
  if (o.seed) c.run.seed = *o.seed;
  if (o.threads) c.run.threads = *o.threads;
  if (o.no_buffer_checkpoint) c.run.buffer_checkpoint = false;
  if (given(command, "--env")) c.env.name = o.env.env;
  if (given(command, "--force")) c.env.force = o.env.force;
  if (given(command, "--force-periodic")) c.env.periodic_force = o.env.periodic_force;
  if (given(command, "--passivity-tol")) c.env.passivity_tolerance_j = o.env.passivity_tolerance_j;
  // The tank flags are parsed by the conversion `etank evaluate` uses, taken over, and checked with the rest
  // of the config by config::validate (so that they may rely on the file's values, e.g. its update rule).
  const stack::EnvConfig flags = to_env_config(o.env, TankFlagCheck::after_merging);
  if (given(command, "--tank")) c.tank.mode = flags.tank_mode;
  tank::for_each_tank_field([&](const auto& setting) {
    if (given(command, std::string(setting.flag))) c.tank.*setting.member = flags.tank.*setting.member;
  });
  if (given(command, "--tank-init-from")) c.tank.initial_energy_j = initial_energy_from(o, command);
  if (given(command, "--tank-ports")) c.tank.ports = flags.tank_ports;
  apply_budget_flags(o.budget, *command, c);
  config::validate(c);
  return c;
}

// --out names a directory with files: without --overwrite that is a mistake; with it, only a training run is
// replaced, so that a mistyped path cannot delete a folder that is not etank's.
void refuse_unless_replaceable(const fs::path& run_dir, bool overwrite) {
  if (!overwrite)
    throw UserError(
        fmt::format("--out {} already holds files; choose another directory, --resume it, or "
                    "--overwrite to replace the run",
                    run_dir.string()));
  if (!fs::exists(run_dir / rl::kRunConfigFile))
    throw UserError(fmt::format("--overwrite {}: not a training run directory (no {}), so it is left as it is",
                                run_dir.string(), rl::kRunConfigFile));
}

// Everything of the old run but the lock this process holds on its directory.
void remove_old_run(const fs::path& run_dir) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(run_dir, error)) {
    if (entry.path().filename() == io::kLockFile) continue;
    fs::remove_all(entry.path(), error);
    if (error) break;
  }
  if (error)
    throw UserError(fmt::format("--overwrite {}: cannot remove the old run: {}", run_dir.string(), error.message()));
}

// One writer per run directory (io/directory_lock.hpp): a second train or resume on it is refused with the
// first one's PID; a lock left by a process that died is taken over, and said so.
std::unique_ptr<io::DirectoryLock> lock_run_directory(const fs::path& run_dir, bool resume) {
  auto lock = std::make_unique<io::DirectoryLock>(
      run_dir, fmt::format("etank train {} {}", resume ? "--resume" : "--out", run_dir.string()));
  if (lock->stale_owner()) fmt::print(stderr, "etank: {}\n", lock->takeover_note());
  return lock;
}

// The run directory made (a new run) or found (a resumed one), and locked for this process.
std::unique_ptr<io::DirectoryLock> claim_run_directory(const fs::path& run_dir, bool resume, bool overwrite) {
  if (resume) return lock_run_directory(run_dir, true);
  const bool replacing = io::directory_has_entries(run_dir);
  if (replacing) refuse_unless_replaceable(run_dir, overwrite);
  std::error_code error;
  fs::create_directories(run_dir, error);
  if (error) throw UserError(fmt::format("--out {}: cannot create the run directory: {}", run_dir.string(), error.message()));
  auto lock = lock_run_directory(run_dir, false);
  if (replacing) remove_old_run(run_dir);
  fs::create_directories(run_dir / "checkpoints", error);
  if (error) throw UserError(fmt::format("--out {}: cannot create the run directory: {}", run_dir.string(), error.message()));
  return lock;
}

void run_train(const TrainCommandOptions& o, CLI::App* command) {
  if (!o.resume.empty() && !o.out.empty() && fs::path(o.out) != fs::path(o.resume))
    throw UserError("--out and --resume name different directories; --resume continues in place");
  if (o.threads && (*o.threads < 0 || *o.threads > 256))
    throw UserError(fmt::format("--threads {} must be in [0, 256] (0: as OPENBLAS_NUM_THREADS)", *o.threads));
  const bool resume = !o.resume.empty();
  const config::TrainConfig config = resume ? resumed_config(o, command) : new_run_config(o, command);
  // Refuse a bad environment, and a replay buffer that cannot fit in memory, before anything is written.
  const auto env = stack::make_env(stack::env_config_of(config, config.schedule.training_episode_steps));
  rl::check_training_memory(config, env->spec().observation_size, env->spec().action_size);

  const fs::path run_dir = resume ? fs::path(o.resume) : fs::path(o.out);
  const auto lock = claim_run_directory(run_dir, resume, o.overwrite);
  if (config.run.threads > 0) runtime::set_blas_threads(config.run.threads);
  rl::TrainOptions options;
  options.run_dir = run_dir;
  options.resume = resume;
  options.make_env = [config](int max_episode_steps) {
    return stack::make_env(stack::env_config_of(config, max_episode_steps));
  };
  options.log = &std::cout;
  options.stop_requested = runtime::interrupt_requested;
  options.progress_bar = ::isatty(::fileno(stdout)) != 0;
  const rl::TrainSummary summary = rl::train(config, options);
  if (summary.already_complete) {
    fmt::print(
        "{} is already complete ({} of {} training episodes); nothing to do (to train longer: --resume {} "
        "--set schedule.training_episodes=N)\n",
        run_dir.string(), summary.epochs_done, summary.epochs_total, run_dir.string());
    return;
  }
  if (summary.interrupted) {
    const std::string kept =
        summary.last_checkpoint_epoch > 0
            ? fmt::format("the last checkpoint ({}, epoch {}) is kept", (run_dir / "checkpoints" / "latest").string(),
                          summary.last_checkpoint_epoch)
            : std::string("no checkpoint had been written yet, so resuming starts the run over");
    throw runtime::Interrupted(fmt::format("in epoch {} of {} ({} env steps); {}; resume with: etank train --resume {}",
                                           summary.epochs_done + 1, summary.epochs_total, summary.env_steps, kept,
                                           run_dir.string()));
  }
  fmt::print("trained {} of {} epochs ({} env steps, {} gradient steps) into {}\n", summary.epochs_done,
             summary.epochs_total, summary.env_steps, summary.grad_steps, run_dir.string());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto options = std::make_shared<TrainCommandOptions>();
  CLI::App* train = app.add_subcommand("train", "Train SAC with gSDE (Table I presets in configs/)");
  train->add_option("--config", options->config_path,
                    "YAML config (configs/pendulum.yaml, configs/door.yaml, configs/cheetah.yaml)");
  train->add_option("--out", options->out, "Run directory to create");
  train->add_option("--resume", options->resume, "Continue the run in this directory from its latest checkpoint");
  train->add_option("--seed", options->seed, "Random seed (overrides run.seed)")->check(seed_value());
  train->add_option("--threads", options->threads,
                    "Cores for the math: OpenBLAS threads, 0 = OPENBLAS_NUM_THREADS or all cores (default: "
                    "the config's run.threads; torch's pool stays at 1)");
  train->add_option("--set", options->overrides, "Override a config value: section.key=value (repeatable)");
  train->add_flag("--overwrite", options->overwrite, "Replace an existing training run in --out (nothing else)");
  train->add_flag("--no-buffer-checkpoint", options->no_buffer_checkpoint,
                  "Do not save the replay buffer with the latest checkpoint");
  add_env_options(*train, options->env, EnvFlagSet::train);
  train->add_option("--tank-init-from", options->tank_init_from,
                    "e0 = the recommended e0 in DIR/task_energy.json (written by etank task-energy --out DIR)");
  train->add_option("--tank-init-scale", options->tank_init_scale, "Multiplies the e0 of --tank-init-from")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  add_budget_flags(*train, options->budget);
  train->callback([options, train] { run_train(*options, train); });
}

}  // namespace etank::cli
