#pragma once
// A run's periodic evaluations replayed from the checkpoints it kept (run.keep_evaluated_checkpoints), so that
// "best" can be chosen again without retraining:
//   recorded            eval_return of progress.csv, as the trainer scored it
//   replayed            the same evaluation again (same checkpoint, seeds, environment): equal to recorded bit
//                       for bit, which checks that the kept checkpoint is what was evaluated
//   own statistics      the authors' evaluation: SB3's EvalCallback without sync_envs_normalization (commented
//                       out in their trainer, mjrlenvs), so observations are normalised by the evaluation
//                       environment's own VecNormalize statistics, which only the evaluations' observations
//                       update, carried from one evaluation to the next in epoch order
// Cost: one evaluation's episodes per kept checkpoint.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "core/env.hpp"

namespace etank::rl {

struct ReplayedEvaluation {
  int epoch = 0;
  std::filesystem::path checkpoint;
  double recorded_return = 0.0;
  double replayed_return = 0.0;
  double own_statistics_return = 0.0;
};

struct EvaluationReplay {
  std::vector<ReplayedEvaluation> evaluations;  // in epoch order
  // Index into evaluations of the first highest score (EvalCallback keeps the first of equal bests).
  std::size_t best_recorded = 0, best_own_statistics = 0;
};

/// make_env(steps) builds the run's evaluation environment (cut after `steps`). \throws UserError when the
/// run has no config, no kept checkpoints, or a checkpoint whose epoch progress.csv did not evaluate.
EvaluationReplay replay_evaluations(const std::filesystem::path& run_dir,
                                    const std::function<std::unique_ptr<core::Env>(int)>& make_env);

}  // namespace etank::rl
