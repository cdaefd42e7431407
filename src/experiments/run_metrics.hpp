#pragma once
// What a study reads back from one run directory: a training run's progress.csv (curves per epoch) and
// BLAS kernels, and an evaluation's steps.csv (per-step curves and the per-episode figures the paper's
// claims use), with the small statistics every report shares.
#include <filesystem>
#include <string>
#include <vector>

namespace etank::experiments {

struct TrainingCurves {
  std::vector<double> epoch, epoch_return, episode_return, epoch_energy_j, episode_energy_j, depletions, eval_return;
};

// progress.csv of a training run; throws UserError naming the file and column when it is not one.
TrainingCurves read_progress(const std::filesystem::path& run);

// The BLAS kernels a training run ran on (one per session: a run may be resumed on another machine).
std::vector<std::string> training_kernels(const std::filesystem::path& run);

// Per-step curves of one evaluation, averaged over its episodes, plus per-episode statistics.
struct InferenceCurves {
  std::vector<double> position_error, energy_spent_j;
  double task_energy_j = 0.0;        // e*: the largest ê_N of the episodes [J]
  double final_position_error = 0.0; // d over the last 50 steps
  double torque_variation_nm = 0.0, error_variation = 0.0;  // total variation per episode
  // TV(d) − (d_0 − d_N) per episode: how far d moves beyond a monotone approach to its final value
  // (overshoot, oscillation). 0 for a trajectory that only ever closes in; the swing-up's own 2 is not in it.
  double error_excess_variation = 0.0;
};

// steps.csv of a Pendulum evaluation (etank evaluate --log-steps).
InferenceCurves read_inference(const std::filesystem::path& run);

double sum(const std::vector<double>& v);
double mean(const std::vector<double>& v);
// The mean of the last tenth of a curve (at least its last point): a converged value, not one noisy epoch.
double final_mean(const std::vector<double>& curve);
double finite_max(const std::vector<double>& values);  // NaN when none is finite

}  // namespace etank::experiments
