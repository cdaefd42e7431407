// `etank evaluate`: runs a policy in an environment for N episodes, with the tank in any of its modes, and
// writes episodes.csv, summary.json (and steps.csv with --log-steps) into a directory that appears complete
// or not at all.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/env_options.hpp"
#include "cli/validators.hpp"
#include "experiments/policy_factory.hpp"
#include "experiments/rollout.hpp"
#include "experiments/rollout_files.hpp"
#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/output_dir.hpp"
#include "runtime/interrupt.hpp"
#include "stack/registry.hpp"
#include "tank/tank_mode.hpp"

namespace etank::cli {
namespace {

struct EvaluateOptions {
  EnvOptions env;
  std::string policy = "zero";
  int episodes = 10;
  std::uint64_t seed = 0;
  std::string out;
  bool log_steps = false;
  bool overwrite = false;
};

nlohmann::json arguments_json(const EvaluateOptions& o) {
  nlohmann::json json = to_json(o.env);
  json["policy"] = o.policy;
  json["episodes"] = o.episodes;
  json["seed"] = o.seed;
  json["out"] = o.out;
  json["log_steps"] = o.log_steps;
  return json;
}

// A one-line bar redrawn in place on a terminal; one plain line per episode otherwise (logs, pipes).
// With the tank off its level is e0 minus what was spent, a meaningless figure near the default 1e12 J: the
// line then shows the energy spent only.
std::function<void(const experiments::EpisodeRecord&, int)> progress_reporter(bool tank_gates) {
  const bool terminal = ::isatty(::fileno(stdout)) != 0;
  return [terminal, tank_gates](const experiments::EpisodeRecord& e, int total) {
    const int done = e.episode + 1;
    if (terminal) {
      const int width = 30;
      const int filled = done * width / total;
      fmt::print("\r[{}{}] {}/{} episodes", std::string(filled, '#'), std::string(width - filled, ' '), done, total);
      if (done == total) fmt::print("\n");
    } else {
      const std::string tank = tank_gates
                                   ? fmt::format(", tank {:.4f} J{}", e.tank_final_j, e.depleted ? " (depleted)" : "")
                                   : std::string();
      fmt::print("episode {}/{}: return {:.4f}, steps {}, energy spent {:.4f} J{}\n", done, total, e.return_sum,
                 e.steps, e.energy_spent_j, tank);
    }
    std::fflush(stdout);
  };
}

void run_evaluate(const EvaluateOptions& o) {
  if (o.episodes < 1) throw UserError(fmt::format("--episodes {} must be at least 1", o.episodes));
  // Everything that can be refused is checked before the output directory is touched.
  const stack::EnvConfig config = to_env_config(o.env);
  std::unique_ptr<core::Env> env = stack::make_env(config);
  std::unique_ptr<core::Policy> policy = experiments::make_policy(o.policy, env->spec(), o.seed);
  io::StagedOutputDir out(o.out, o.overwrite);

  std::optional<std::ofstream> steps_file;
  std::optional<experiments::StepsCsvSink> steps_sink;
  if (o.log_steps) {
    steps_file.emplace(out.staging() / "steps.csv");
    if (!*steps_file) throw UserError(fmt::format("cannot write {}", (out.staging() / "steps.csv").string()));
    steps_sink.emplace(*steps_file, env->spec());
  }
  experiments::RolloutOptions rollout;
  rollout.episodes = o.episodes;
  rollout.seed = o.seed;
  rollout.policy_name = o.policy;
  rollout.step_sink = steps_sink ? &*steps_sink : nullptr;
  rollout.on_episode_done = progress_reporter(tank::gates_torque(config.tank_mode));
  rollout.stop_requested = runtime::interrupt_requested;  // Ctrl-C: the staged output directory is discarded
  const experiments::RolloutResult result = experiments::run_rollout(*env, *policy, rollout);

  if (steps_file) {
    steps_file->close();
    if (!*steps_file) throw UserError(fmt::format("cannot write {}", (out.staging() / "steps.csv").string()));
  }
  std::ostringstream episodes_csv;
  experiments::write_episodes_csv(episodes_csv, result);
  io::write_file_atomic(out.staging() / "episodes.csv", episodes_csv.str());
  const nlohmann::json summary = experiments::summary_json(result, arguments_json(o));
  io::write_file_atomic(out.staging() / "summary.json", summary.dump(2) + "\n");
  out.commit();

  // The largest ê_N is a task energy e* only when nothing was gated; with the gate it is bounded by e0 (plus at
  // most one interval's energy: the gate acts at the start of an interval).
  const double max_spent_j = summary["task_energy_estimate_j"].get<double>();
  const std::string energy = tank::gates_torque(config.tank_mode)
                                 ? fmt::format("max energy spent {:.4f} J (gated: not a task energy), {} depleted",
                                               max_spent_j, summary["depletions"].get<int>())
                                 : fmt::format("task energy e* (max energy spent) {:.4f} J", max_spent_j);
  fmt::print("{} episodes of '{}' on {} (tank {}): mean return {:.4f}, {}, max passivity residual {:.3g} J → {}\n",
             o.episodes, o.policy, o.env.env, o.env.tank_mode, summary["mean_return"].get<double>(), energy,
             experiments::summarize(result).max_passivity_residual_j, o.out);
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("evaluate", "Run a policy for N episodes and log every joule");
  auto o = std::make_shared<EvaluateOptions>();
  add_env_options(*cmd, o->env, EnvFlagSet::evaluate);
  cmd->add_option("--policy", o->policy,
                  "zero | random | constant:V[,V...] | sine:AMPLITUDE,FREQ_HZ | scripted:door | a training run "
                  "directory (its deterministic SAC actor) | torchscript:FILE.pt")
      ->capture_default_str();
  cmd->add_option("--episodes", o->episodes, "Number of episodes")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Base seed (episode i uses a seed derived from it)")
      ->capture_default_str()
      ->check(seed_value());
  cmd->add_option("--out", o->out, "Results directory (written atomically)")->required();
  cmd->add_flag("--log-steps", o->log_steps, "Also write steps.csv, one row per agent step");
  cmd->add_flag("--overwrite", o->overwrite, "Replace an existing results directory");
  cmd->callback([o] { run_evaluate(*o); });
}

}  // namespace etank::cli
