#pragma once
// The energy-budget study's report (`etank report DIR`, the study's last stage): per run its forward speed,
// mean outflow power, and the largest energy the tank let out over any window of W seconds of an episode, in
// inference (steps.csv) and in training (progress.csv's max_window_energy), beside the bound e_max + P_in·W;
// figures/speed_vs_power.png (the trade-off curve of both methods and φ∞), figures/window_energy.png (who
// keeps the bound), summary.json and summary.md with the verdicts stated plainly. Reads only the study's files.
#include <filesystem>

#include "experiments/budget_study.hpp"

namespace etank::experiments {

// Throws UserError naming the file of a missing or malformed run.
void write_budget_report(const BudgetStudyOptions& options);

}  // namespace etank::experiments
