#pragma once
// Figures and summary of the Pendulum study, computed from the run directories the stages wrote.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "experiments/pendulum_claims.hpp"
#include "experiments/pendulum_study.hpp"

namespace etank::experiments {

// Per-agent numbers behind the paper's claims, per seed (the claims' inputs, and what only the summary shows).
struct AgentSummary {
  AgentFigures figures;                               // see pendulum_claims.hpp
  std::vector<double> best_eval_return;               // the best periodic evaluation of each training run
  std::vector<double> training_depletions;            // episodes ended by depletion during training
  std::vector<double> position_error_total_variation; // Σ_k |d_{k+1} − d_k| per inference episode
};

// Reads every run of the study, writes figures/*.png, summary.json and summary.md (atomically) and
// returns the summaries by agent.
std::map<std::string, AgentSummary> write_pendulum_report(const PendulumStudyOptions& options);

}  // namespace etank::experiments
