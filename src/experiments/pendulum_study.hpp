#pragma once
// The paper's Pendulum study (Sec. V-B, Fig. 6a–d): train φ∞ (tank off, energy measured), measure its task
// energy e* in inference, train φ_e0 with Extended Termination and e0 = that e*, evaluate both, and report.
// The study is a plan (study_plan.hpp) of ordinary `etank` commands writing run directories under the study
// directory; a launcher runs it (local processes, seeds in parallel, or Slurm arrays), and an interrupted or
// failed study resumes where it stopped.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/launcher.hpp"
#include "experiments/pendulum_profiles.hpp"
#include "experiments/study_plan.hpp"

namespace etank::experiments {

// The agents a study can train: φ∞, φ_e0 (Extended Termination), and optionally φ_e0 with Extended State.
inline constexpr const char* kAgentUnconstrained = "phi_inf";
inline constexpr const char* kAgentExtendedTermination = "phi_e0";
inline constexpr const char* kAgentExtendedState = "phi_e0_state";

// Inference seeds are these offsets + the training seed, so that e* and the curves never reuse training's
// episodes and a clip can replay an evaluation's first episode.
inline constexpr std::uint64_t kTaskEnergySeedOffset = 1000;
inline constexpr std::uint64_t kEvaluationSeedOffset = 2000;

struct PendulumStudyOptions {
  StudyProfile profile;
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> agents;       // always starts with phi_inf, phi_e0
  std::filesystem::path config_path;     // configs/pendulum.yaml (Table I)
  std::filesystem::path out_dir;
  std::vector<std::string> command;      // the etank arguments that run (and resume) this study
  double margin = 0.0;                   // e0 = e*(φ∞)·(1 + margin); the paper uses e0 = e*
};

// Parses "0,7,11" (throws UserError naming the bad entry) and validates agent names.
std::vector<std::uint64_t> parse_seed_list(const std::string& text);
std::vector<std::string> parse_agent_list(const std::string& text);

// The stages: train φ∞ → task energy → train φ_e0 (and φ_e0 Extended State) → evaluate → report.
StudyPlan pendulum_study_plan(const PendulumStudyOptions& options);

// Claims the study directory and runs (or resumes, or submits) every stage; the last writes figures/,
// summary.json and summary.md. Throws UserError when a stage fails (with the tail of its log), the launcher
// cannot run, or the directory holds a different study.
LaunchOutcome run_pendulum_study(const PendulumStudyOptions& options, Launcher& launcher);

// The options a study directory was made with (its study.json), e.g. to write its report again.
PendulumStudyOptions pendulum_study_from_dir(const std::filesystem::path& study_dir);

}  // namespace etank::experiments
