#pragma once
// The files of a training run directory and their schemas, in one place (readers and writers use these):
//   config.yaml    the resolved configuration (config::to_yaml): the whole run, what --resume continues
//   progress.csv   one row per epoch (schedule.steps_per_epoch() env steps), columns kProgressColumns
//   metadata.json  {"sessions": [...]}: one entry per invocation (start time, epoch it started from, the platform:
//                  etank commit, BLAS library and kernel, thread counts), since a run may be resumed elsewhere
//   checkpoints/latest, checkpoints/best   rl/checkpoint.hpp; best = highest periodic evaluation score
//   checkpoints/evaluated/epoch_N          every evaluated epoch's learner (run.keep_evaluated_checkpoints)
//   policy.pt      the deterministic actor of the run's policy (evaluation.policy: best or last) as TorchScript
#include <filesystem>
#include <string>
#include <vector>

#include "config/train_config.hpp"

namespace etank::rl {

inline constexpr const char* kRunConfigFile = "config.yaml";
inline constexpr const char* kProgressFile = "progress.csv";
inline constexpr const char* kMetadataFile = "metadata.json";
inline constexpr const char* kPolicyFile = "policy.pt";

// progress.csv, one row per epoch. Energies in joules; returns are sums of rewards; NaN where nothing was measured
// (e.g. eval_return in an epoch without evaluation, losses before the first update).
//   epoch, env_steps, grad_steps        counters at the epoch's end
//   wall_s, steps_per_s                 wall time since the run started (excluding pauses), epoch speed
//   epoch_return                        rewards of the epoch's env steps (the paper's Fig. 6a "return")
//   episodes                            training episodes that ended in the epoch
//   mean_episode_return                 their mean return
//   epoch_energy_spent                  energy that left the tank during the epoch's steps [J]
//   epoch_energy_spent_<port>           the same through each named port of the tank (tank.ports; none for the
//                                       paper's single tank), after the columns above; under no_refill they
//                                       add up to epoch_energy_spent
//   mean_episode_energy, max_episode_energy   ê at the end of the episodes that ended in the epoch [J] (Fig. 6b)
//   depletions                          episodes whose tank was depleted in the epoch
//   alpha, actor_loss, critic_loss      means over the epoch's updates
//   eval_return                         mean deterministic return of the evaluation after this epoch
//   eval_success                        fraction of its episodes with the task's "success" metric > 0 at any
//                                       step (NaN: no evaluation, or a task without that metric)
//   max_window_energy                   the most energy the tank let out over any run.energy_window_s seconds
//                                       of a training episode, windows ending in the epoch [J] (NaN: off)
struct EpochRow {
  int epoch = 0;
  long long env_steps = 0, grad_steps = 0;
  double wall_s = 0.0, steps_per_s = 0.0;
  double epoch_return = 0.0;
  int episodes = 0;
  double mean_episode_return = 0.0;
  double epoch_energy_spent_j = 0.0;
  double mean_episode_energy_j = 0.0, max_episode_energy_j = 0.0;
  int depletions = 0;
  double alpha = 0.0, actor_loss = 0.0, critic_loss = 0.0;
  double eval_return = 0.0;
  double eval_success = 0.0;
  double max_window_energy_j = 0.0;
  std::vector<double> port_energy_spent_j;  // one per port, in the tank's port order
};
// The header for a tank with these named ports (none: the paper's tank).
std::vector<std::string> progress_columns(const std::vector<std::string>& port_names = {});
std::string progress_row_text(const EpochRow& row);  // one CSV line without the newline

// The first keep_epochs rows of an existing progress.csv (a resumed run drops rows after its checkpoint).
std::vector<std::string> read_progress_rows(const std::filesystem::path& run_dir, int keep_epochs);
void write_progress(const std::filesystem::path& run_dir, const std::vector<std::string>& rows,
                    const std::vector<std::string>& port_names);

void write_run_config(const std::filesystem::path& run_dir, const config::TrainConfig& config);
// Throws UserError when the run directory has no readable config.yaml.
config::TrainConfig read_run_config(const std::filesystem::path& run_dir);

// Appends this invocation to metadata.json (atomically): time, starting epoch, the platform.
void record_session(const std::filesystem::path& run_dir, int starting_epoch);

// The checkpoint a run's users load: checkpoints/best or checkpoints/latest as evaluation.policy says. Throws
// UserError when that checkpoint does not exist yet, naming the other one.
// checkpoints/evaluated/epoch_N (N zero-padded to 5 digits, so that names sort as epochs do).
std::filesystem::path evaluated_checkpoint_dir(const std::filesystem::path& run_dir, int epoch);

std::filesystem::path run_policy_checkpoint(const std::filesystem::path& run_dir, const config::TrainConfig& config);

}  // namespace etank::rl
