// `etank train`: trains SAC (gSDE) on an environment with the tank in any of its modes ("passivization in
// training" when the mode gates), into a run directory that can be resumed.
//   etank train --config configs/pendulum.yaml --out runs/NAME [--seed S] [--threads T] [--set k=v ...]
//               [--tank MODE --tank-init E ...] [--no-buffer-checkpoint]
//   etank train --resume runs/NAME [--threads T] [--set schedule.epochs=N]
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/env_options.hpp"
#include "config/train_config.hpp"
#include "envs/registry.hpp"
#include "io/error.hpp"
#include "io/output_dir.hpp"
#include "rl/threads.hpp"
#include "rl/trainer.hpp"

namespace etank::cli {
namespace fs = std::filesystem;
namespace {

struct TrainCommandOptions {
  std::string config_path, out, resume;
  std::optional<std::uint64_t> seed;
  std::optional<int> threads;
  std::vector<std::string> overrides;
  bool no_buffer_checkpoint = false;
  EnvOptions env;
};

bool given(CLI::App* command, const std::string& flag) { return command->get_option(flag)->count() > 0; }

// The config file (or the resumed run's config) with --set, then the explicit flags on top.
config::TrainConfig resolve_config(const TrainCommandOptions& o, CLI::App* command) {
  config::TrainConfig c;
  if (!o.resume.empty()) {
    const fs::path saved_path = fs::path(o.resume) / "config.yaml";
    if (!fs::exists(saved_path) || !fs::is_directory(fs::path(o.resume) / "checkpoints"))
      throw UserError(fmt::format("--resume {}: not a training run directory (no config.yaml and checkpoints/)", o.resume));
    const config::TrainConfig saved = config::load_train_config(saved_path.string());
    c = o.config_path.empty() ? config::load_train_config(saved_path.string(), o.overrides)
                              : config::load_train_config(o.config_path, o.overrides);
    if (!o.seed) c.run.seed = saved.run.seed;
    if (!given(command, "--tank")) c.tank = saved.tank;
    const std::string incompatible = config::resume_incompatibility(saved, c);
    if (!incompatible.empty()) throw UserError(fmt::format("cannot resume {}: {}", o.resume, incompatible));
  } else {
    if (o.config_path.empty()) throw UserError("--config FILE is required (or --resume RUN_DIR)");
    if (o.out.empty()) throw UserError("--out DIR is required (the run directory to create)");
    c = config::load_train_config(o.config_path, o.overrides);
  }
  if (o.seed) c.run.seed = *o.seed;
  if (o.threads) c.run.threads = *o.threads;
  if (o.no_buffer_checkpoint) c.run.buffer_checkpoint = false;
  if (given(command, "--env")) c.env.name = o.env.env;
  if (given(command, "--tank")) c.tank.mode = o.env.tank_mode;
  if (given(command, "--tank-init")) c.tank.initial_energy_j = o.env.tank_init_j;
  if (given(command, "--tank-threshold")) c.tank.threshold_j = o.env.tank_threshold_j;
  if (given(command, "--tank-rule")) c.tank.rule = o.env.tank_rule;
  config::validate(c);
  return c;
}

envs::EnvConfig env_config_for(const config::TrainConfig& c, const EnvOptions& flags) {
  EnvOptions options = flags;  // --force, --tank-max, --passivity-tol come from the flags only
  options.env = c.env.name;
  options.tank_mode = c.tank.mode;
  options.tank_init_j = c.tank.initial_energy_j;
  options.tank_threshold_j = c.tank.threshold_j;
  options.tank_rule = c.tank.rule;
  return to_env_config(options);
}

void run_train(const TrainCommandOptions& o, CLI::App* command) {
  if (!o.resume.empty() && !o.out.empty() && fs::path(o.out) != fs::path(o.resume))
    throw UserError("--out and --resume name different directories; --resume continues in place");
  if (o.threads && (*o.threads < 0 || *o.threads > 256))
    throw UserError(fmt::format("--threads {} must be in [0, 256] (0: as OPENBLAS_NUM_THREADS)", *o.threads));
  const config::TrainConfig config = resolve_config(o, command);
  const envs::EnvConfig env_config = env_config_for(config, o.env);
  envs::make_env(env_config);  // refuse a bad environment before anything is written

  const bool resume = !o.resume.empty();
  const fs::path run_dir = resume ? fs::path(o.resume) : fs::path(o.out);
  if (!resume) {
    if (io::directory_has_entries(run_dir))
      throw UserError(fmt::format("--out {} already holds files; choose another directory or --resume it", o.out));
    std::error_code error;
    fs::create_directories(run_dir / "checkpoints", error);
    if (error) throw UserError(fmt::format("--out {}: cannot create the run directory: {}", o.out, error.message()));
  }
  rl::set_math_threads(config.run.threads);
  rl::TrainOptions options;
  options.run_dir = run_dir;
  options.resume = resume;
  options.make_env = [env_config] { return envs::make_env(env_config); };
  options.log = &std::cout;
  options.progress_bar = ::isatty(::fileno(stdout)) != 0;
  const rl::TrainSummary summary = rl::train(config, options);
  fmt::print("trained {} epochs ({} env steps, {} gradient steps) into {}\n", summary.epochs_done, summary.env_steps,
             summary.grad_steps, run_dir.string());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto options = std::make_shared<TrainCommandOptions>();
  CLI::App* train = app.add_subcommand("train", "Train SAC with gSDE (Table I presets in configs/)");
  train->add_option("--config", options->config_path, "YAML config (configs/pendulum.yaml, configs/door.yaml)");
  train->add_option("--out", options->out, "Run directory to create");
  train->add_option("--resume", options->resume, "Continue the run in this directory from its latest checkpoint");
  train->add_option("--seed", options->seed, "Random seed (overrides run.seed)");
  train->add_option("--threads", options->threads, "Cores for the math (OpenBLAS threads; torch's pool stays at 1)");
  train->add_option("--set", options->overrides, "Override a config value: section.key=value (repeatable)");
  train->add_flag("--no-buffer-checkpoint", options->no_buffer_checkpoint,
                  "Do not save the replay buffer with the latest checkpoint");
  add_env_options(*train, options->env);
  train->callback([options, train] { run_train(*options, train); });
}

}  // namespace etank::cli
