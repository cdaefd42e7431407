// `etank task-energy`: Sec. IV-A's procedure. Run a policy without the tank gate for N episodes, take
// e* = max over episodes of ê_N (eq:taskenergy), and recommend e0 = e*·(1 + margin), "slightly above e*".
#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/env_options.hpp"
#include "cli/validators.hpp"
#include "experiments/policy_factory.hpp"
#include "experiments/rollout.hpp"
#include "experiments/rollout_files.hpp"
#include "experiments/study_files.hpp"
#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/output_dir.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/platform.hpp"
#include "stack/registry.hpp"
#include "tank/task_energy.hpp"

namespace etank::cli {
namespace {

struct TaskEnergyOptions {
  EnvOptions env;
  std::string policy;
  int episodes = 100;
  std::uint64_t seed = 0;
  double margin = 0.05;
  std::string out;
  bool overwrite = false;
};

// Without the gate the level is irrelevant, but a budget no episode can exhaust keeps `depleted` honest.
constexpr double kUnreachableBudgetJ = 1e12;

void run_task_energy(TaskEnergyOptions o) {
  if (o.env.tank_mode != "off") {
    throw UserError("task-energy measures the policy without the tank gate (Sec. IV-A): --tank must be off, not " +
                    o.env.tank_mode);
  }
  if (o.episodes < 1) throw UserError(fmt::format("--episodes {} must be at least 1", o.episodes));
  if (!(o.margin >= 0.0)) throw UserError(fmt::format("--margin {} must be >= 0", o.margin));
  o.env.tank.initial_energy_j = kUnreachableBudgetJ;
  auto env = stack::make_env(to_env_config(o.env));
  auto policy = experiments::make_policy(o.policy, env->spec(), o.seed);
  io::StagedOutputDir out(o.out, o.overwrite);

  experiments::RolloutOptions rollout;
  rollout.episodes = o.episodes;
  rollout.stop_requested = runtime::interrupt_requested;
  rollout.seed = o.seed;
  rollout.policy_name = o.policy;
  rollout.on_episode_done = [](const experiments::EpisodeRecord& e, int total) {
    if ((e.episode + 1) % 10 == 0 || e.episode + 1 == total) {
      fmt::print("episode {}/{}: energy spent {:.6f} J\n", e.episode + 1, total, e.energy_spent_j);
      std::fflush(stdout);
    }
  };
  const auto result = experiments::run_rollout(*env, *policy, rollout);

  tank::TaskEnergyEstimator estimator;
  for (const auto& e : result.episodes) estimator.add_episode(e.energy_spent_j);
  const double e_star = estimator.task_energy_j();
  nlohmann::json report = {
      {"env", o.env.env},
      {"policy", o.policy},
      {"episodes", o.episodes},
      {"seed", o.seed},
      {"margin", o.margin},
      {"task_energy_j", e_star},
      {"mean_j", estimator.mean_j()},
      {"p95_j", estimator.p95_j()},
      {experiments::kRecommendedInitialEnergyKey, tank::initial_energy_above(e_star, o.margin)},
      {"platform", runtime::describe_platform()},
  };
  // With named ports (--tank-ports): each port's own e*, the most energy it let out in one episode. The ports'
  // maxima may fall in different episodes, so they add up to at least e*, not to it.
  nlohmann::json port_task_energy = nlohmann::json::object();
  for (std::size_t p = 0; p < result.tank_port_names.size(); ++p) {
    double most_j = 0.0;
    for (const auto& e : result.episodes) most_j = std::max(most_j, e.port_energy_spent_j[p]);
    port_task_energy[result.tank_port_names[p]] = most_j;
  }
  report["port_task_energy_j"] = port_task_energy;
  std::ostringstream episodes_csv;
  experiments::write_episodes_csv(episodes_csv, result);
  io::write_file_atomic(out.staging() / "episodes.csv", episodes_csv.str());
  io::write_file_atomic(out.staging() / experiments::kTaskEnergyFile, report.dump(2) + "\n");
  out.commit();
  fmt::print(
      "task energy of '{}' on {} over {} episodes: e* = {:.6f} J (mean {:.6f}, p95 {:.6f}); "
      "recommended e0 = {:.6f} J → {}\n",
      o.policy, o.env.env, o.episodes, e_star, estimator.mean_j(), estimator.p95_j(),
      report[experiments::kRecommendedInitialEnergyKey].get<double>(), o.out);
}

}  // namespace

void add_task_energy_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("task-energy", "Estimate the task energy e* of a policy (Sec. IV-A)");
  auto o = std::make_shared<TaskEnergyOptions>();
  add_env_options(*cmd, o->env, EnvFlagSet::task_energy);
  cmd->add_option("--policy", o->policy,
                  "Policy to measure: any kind etank evaluate takes (a training run directory, "
                  "torchscript:FILE.pt, scripted:door, ...)")
      ->required();
  cmd->add_option("--episodes", o->episodes, "Episodes without the tank gate (the paper: 100)")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Base seed")->capture_default_str()->check(seed_value());
  cmd->add_option("--margin", o->margin, "Relative margin: recommended e0 = e*·(1 + margin)")->capture_default_str();
  cmd->add_option("--out", o->out, "Results directory: task_energy.json, episodes.csv")->required();
  cmd->add_flag("--overwrite", o->overwrite, "Replace an existing results directory");
  cmd->callback([o] { run_task_energy(*o); });
}

}  // namespace etank::cli
