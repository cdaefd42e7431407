#pragma once
// The paper's Pendulum study (Sec. V-B, Fig. 6a–d): train φ∞ (tank off, energy measured), measure its task
// energy e* in inference, train φ_e0 with Extended Termination and e0 = that e*, evaluate both, and report.
// Every stage is an `etank` command run as a child process (seeds in parallel), writing ordinary run
// directories under the study directory, so an interrupted study resumes where it stopped.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/pendulum_profiles.hpp"

namespace etank::experiments {

// The agents a study can train: φ∞, φ_e0 (Extended Termination), and optionally φ_e0 with Extended State.
inline constexpr const char* kAgentUnconstrained = "phi_inf";
inline constexpr const char* kAgentExtendedTermination = "phi_e0";
inline constexpr const char* kAgentExtendedState = "phi_e0_state";

struct PendulumStudyOptions {
  StudyProfile profile;
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> agents;       // always starts with phi_inf, phi_e0
  std::filesystem::path config_path;     // configs/pendulum.yaml (Table I)
  std::filesystem::path out_dir;
  int jobs = 2;                          // parallel child processes
  double margin = 0.0;                   // e0 = e*(φ∞)·(1 + margin); the paper uses e0 = e*
};

// Parses "0,7,11" (throws UserError naming the bad entry) and validates agent names.
std::vector<std::uint64_t> parse_seed_list(const std::string& text);
std::vector<std::string> parse_agent_list(const std::string& text);

// Runs (or resumes) every stage, then writes figures/, summary.json and summary.md. Throws UserError when a
// stage fails (with the tail of its log) or the directory holds a different study.
void run_pendulum_study(const PendulumStudyOptions& options);

}  // namespace etank::experiments
