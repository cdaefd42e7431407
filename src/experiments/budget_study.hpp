#pragma once
// The energy-budget study (issue 35, the paper's future work: tasks that need continuous injection). On the
// Cheetah, which must keep injecting energy to run:
//   φ∞   trained without a budget (tank off, outflow measured), then evaluated: P∞ [W] its mean outflow
//        power, v∞ [m/s] its mean forward speed;
//   φ_P  trained with the recharging tank (Extended State: the level in the observation, the gate cuts the
//        torque when the budget is spent): P_in = scale × P∞, e_max = capacity_s × P_in, e0 = e_max;
//   φ_λ  the soft alternative: reward − λ·(outflow power), λ = scale / P∞, tank off;
// every policy evaluated (φ_P with its own tank, the others without), and the report: forward speed against
// mean power for both methods, and the largest energy out over a window W against the bound e_max + P_in·W, in
// training (progress.csv's max_window_energy) and in inference (steps.csv).
// Like every study: a plan of ordinary `etank` commands under the study directory, run by a launcher,
// resumable from its files, redrawn by `etank report`.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/budget_profiles.hpp"
#include "experiments/launcher.hpp"
#include "experiments/study_plan.hpp"

namespace etank::experiments {

inline constexpr const char* kBudgetAgentUnconstrained = "phi_inf";
inline constexpr const char* kBudgetAgentTank = "phi_P";         // one run per power scale
inline constexpr const char* kBudgetAgentPenalty = "phi_lambda";  // one run per penalty scale
inline constexpr std::uint64_t kBudgetEvaluationSeedOffset = 2000;

struct BudgetStudyOptions {
  BudgetProfile profile;
  std::vector<std::uint64_t> seeds;
  std::filesystem::path config_path;  // configs/cheetah.yaml
  std::filesystem::path out_dir;
  std::vector<std::string> command;   // the etank arguments that run (and resume) this study
};

// "scale_0.5": a setting's directory name.
std::string budget_setting_name(double scale);

// <out>/<stage>/<agent>[/<setting>]/seed_<n>; stage "train" or "eval"; setting empty for φ∞.
std::filesystem::path budget_run_dir(const BudgetStudyOptions& o, const std::string& stage, const std::string& agent,
                                     const std::string& setting, std::uint64_t seed);

// train φ∞ → evaluate φ∞ (P∞, v∞) → train φ_P, φ_λ → evaluate them → report.
StudyPlan budget_study_plan(const BudgetStudyOptions& options);

// Claims the study directory and runs (or resumes, or submits) every stage. Throws UserError for no seed, a
// missing config, a launcher that cannot run, or a directory holding a different study.
LaunchOutcome run_budget_study(const BudgetStudyOptions& options, Launcher& launcher);

// The options a study directory was made with (its study.json).
BudgetStudyOptions budget_study_from_dir(const std::filesystem::path& study_dir);

}  // namespace etank::experiments
