// `etank replay-evaluations RUN --out DIR`: a run's periodic evaluations replayed from the checkpoints it kept
// (rl/evaluation_replay.hpp), scored as the trainer did and as the authors' evaluation did (its own
// normalisation statistics), and which checkpoint each way calls best.
#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/output_dir.hpp"
#include "rl/evaluation_replay.hpp"
#include "rl/run_files.hpp"
#include "runtime/platform.hpp"
#include "stack/registry.hpp"

namespace etank::cli {
namespace {
namespace fs = std::filesystem;

struct ReplayOptions {
  std::string run;
  std::string out;
  bool overwrite = false;
};

std::string evaluations_csv(const rl::EvaluationReplay& replay) {
  std::ostringstream csv;
  csv << "epoch,recorded_return,replayed_return,own_statistics_return,checkpoint\n";
  for (const auto& e : replay.evaluations) {
    csv << fmt::format("{},{:.17g},{:.17g},{:.17g},{}\n", e.epoch, e.recorded_return, e.replayed_return,
                       e.own_statistics_return, e.checkpoint.string());
  }
  return csv.str();
}

nlohmann::json best_entry(const rl::ReplayedEvaluation& e, double score) {
  return {{"epoch", e.epoch}, {"checkpoint", e.checkpoint.string()}, {"score", score}};
}

void run_replay(const ReplayOptions& o) {
  const fs::path run(o.run);
  const config::TrainConfig config = rl::read_run_config(run);
  io::StagedOutputDir out(o.out, o.overwrite);
  const auto make_env = [&](int steps) { return stack::make_env(stack::env_config_of(config, steps)); };
  const rl::EvaluationReplay replay = rl::replay_evaluations(run, make_env);
  int mismatches = 0;
  for (const auto& e : replay.evaluations) mismatches += e.replayed_return != e.recorded_return ? 1 : 0;
  const auto& recorded = replay.evaluations[replay.best_recorded];
  const auto& own = replay.evaluations[replay.best_own_statistics];
  const nlohmann::json summary = {
      {"run", fs::absolute(run).string()},
      {"evaluations", replay.evaluations.size()},
      {"replayed_differs_from_recorded", mismatches},
      {"best_recorded", best_entry(recorded, recorded.recorded_return)},
      {"best_own_statistics", best_entry(own, own.own_statistics_return)},
      {"platform", runtime::describe_platform()},
  };
  io::write_file_atomic(out.staging() / "evaluations.csv", evaluations_csv(replay));
  io::write_file_atomic(out.staging() / "replay.json", summary.dump(2) + "\n");
  out.commit();
  fmt::print("{} evaluations of {} replayed ({} differ from progress.csv): best as recorded epoch {} ({:.3f}), "
             "best with the evaluation's own statistics epoch {} ({:.3f}) → {}\n",
             replay.evaluations.size(), o.run, mismatches, recorded.epoch, recorded.recorded_return, own.epoch,
             own.own_statistics_return, o.out);
}

}  // namespace

void add_replay_evaluations_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "replay-evaluations",
      "Replay a run's periodic evaluations from its kept checkpoints, as recorded and as the authors' "
      "evaluation normalised (its own statistics), and name each way's best checkpoint");
  auto o = std::make_shared<ReplayOptions>();
  cmd->add_option("run", o->run, "Training run directory trained with run.keep_evaluated_checkpoints: true")
      ->required();
  cmd->add_option("--out", o->out, "Results directory: evaluations.csv, replay.json")->required();
  cmd->add_flag("--overwrite", o->overwrite, "Replace an existing results directory");
  cmd->callback([o] { run_replay(*o); });
}

}  // namespace etank::cli
