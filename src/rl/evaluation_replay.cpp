#include "rl/evaluation_replay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "io/csv.hpp"
#include "io/error.hpp"
#include "io/seeds.hpp"
#include "rl/agent.hpp"
#include "rl/checkpoint.hpp"
#include "rl/divergence_guard.hpp"
#include "rl/policy_evaluation.hpp"
#include "rl/run_files.hpp"

namespace etank::rl {
namespace fs = std::filesystem;
namespace {

// eval_return of every evaluated epoch of progress.csv.
std::map<int, double> recorded_evaluations(const fs::path& run_dir) {
  const io::CsvTable table = io::read_csv((run_dir / kProgressFile).string());
  const std::size_t epoch = table.column("epoch"), score = table.column("eval_return");
  std::map<int, double> recorded;
  for (const auto& row : table.rows) {
    const double value = std::stod(row[score]);
    if (std::isfinite(value)) recorded[std::stoi(row[epoch])] = value;
  }
  return recorded;
}

// checkpoints/evaluated/epoch_N, sorted by N.
std::vector<std::pair<int, fs::path>> kept_checkpoints(const fs::path& run_dir) {
  std::vector<std::pair<int, fs::path>> kept;
  const fs::path dir = evaluated_checkpoint_dir(run_dir, 0).parent_path();
  if (!fs::is_directory(dir)) {
    throw UserError(fmt::format("run {}: no {} (train with run.keep_evaluated_checkpoints: true to keep them)",
                                run_dir.string(), dir.string()));
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("epoch_", 0) != 0 || !fs::exists(entry.path() / "manifest.json")) continue;
    kept.emplace_back(std::stoi(name.substr(6)), entry.path());
  }
  std::sort(kept.begin(), kept.end());
  if (kept.empty()) throw UserError(fmt::format("run {}: {} holds no checkpoint", run_dir.string(), dir.string()));
  return kept;
}

std::size_t first_best(const std::vector<ReplayedEvaluation>& evaluations, double ReplayedEvaluation::*score) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < evaluations.size(); ++i)
    if (evaluations[i].*score > evaluations[best].*score) best = i;
  return best;
}

}  // namespace

EvaluationReplay replay_evaluations(const fs::path& run_dir,
                                    const std::function<std::unique_ptr<core::Env>(int)>& make_env) {
  const config::TrainConfig config = read_run_config(run_dir);
  const std::map<int, double> recorded = recorded_evaluations(run_dir);
  auto env = make_env(config.evaluation.episode_steps);
  const DivergenceGuard guard(run_dir / "checkpoints", 0);
  RunningMeanStd own_statistics(env->spec().observation_size);
  EvaluationReplay replay;
  for (const auto& [epoch, checkpoint] : kept_checkpoints(run_dir)) {
    const auto found = recorded.find(epoch);
    if (found == recorded.end()) {
      throw UserError(fmt::format("run {}: checkpoint {} has no evaluation in {}", run_dir.string(),
                                  checkpoint.string(), kProgressFile));
    }
    SacAgent agent(config, env->spec().observation_size, env->spec().action_size, io::derive_seed(config.run.seed, 0));
    load_checkpoint(checkpoint, agent, nullptr);
    // The trainer's evaluation after epoch N (rl/trainer.cpp): these seeds, these episodes.
    const EvaluationPlan plan{config.evaluation.episodes, config.evaluation.episode_steps,
                              periodic_evaluation_seed(config.run.seed, epoch), epoch};
    ReplayedEvaluation evaluation{epoch, checkpoint, found->second, 0.0, 0.0};
    evaluation.replayed_return = deterministic_evaluation(agent, *env, plan, guard).mean_return;
    evaluation.own_statistics_return =
        deterministic_evaluation_with_own_statistics(agent, *env, plan, guard, own_statistics).mean_return;
    replay.evaluations.push_back(evaluation);
  }
  replay.best_recorded = first_best(replay.evaluations, &ReplayedEvaluation::recorded_return);
  replay.best_own_statistics = first_best(replay.evaluations, &ReplayedEvaluation::own_statistics_return);
  return replay;
}

}  // namespace etank::rl
