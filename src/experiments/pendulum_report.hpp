#pragma once
// Figures and summary of the Pendulum study, computed from the run directories the stages wrote.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "experiments/pendulum_study.hpp"

namespace etank::experiments {

// The e0 a task-energy run recommends (task_energy.json); throws UserError if missing or malformed.
double read_recommended_initial_energy(const std::filesystem::path& task_energy_dir);

// Per-agent numbers behind the paper's claims (means over seeds unless a name says otherwise).
struct AgentSummary {
  double final_epoch_return = 0.0;           // return of the last training epoch (2500 steps in Table I)
  double final_episode_return = 0.0;         // mean episode return in the last training epoch
  double training_energy_j = 0.0;            // energy that left the tank over the whole training
  double training_depletions = 0.0;          // episodes ended by depletion during training
  std::vector<double> task_energy_j;         // per seed: max ê_N over the inference episodes (e*)
  double final_position_error = 0.0;         // d = 1 − sin β averaged over the last 50 inference steps
  double torque_total_variation_nm = 0.0;    // Σ_k |τ_{k+1} − τ_k| per inference episode
  double position_error_total_variation = 0.0;  // Σ_k |d_{k+1} − d_k| per inference episode
};

// Reads every run of the study, writes figures/*.png, summary.json and summary.md (atomically) and
// returns the summaries by agent.
std::map<std::string, AgentSummary> write_pendulum_report(const PendulumStudyOptions& options);

}  // namespace etank::experiments
