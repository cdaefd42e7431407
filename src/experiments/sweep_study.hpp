#pragma once
// `etank sweep`: the Pendulum study's runs over a grid of settings, and the energy-budget sweep the paper
// leaves open ("how the energy budget e0 imposed in training influences the learned policy and the task
// energy e*"). Grids are any `--set` keys (several grids: their product); `--e0-scale` trains φ_e0 with
// e0 = scale × e*(φ∞), the φ∞ runs and their task energy being stages of the sweep. Like every study it is a
// plan run by a launcher, resumable from its files, reported by `etank report`.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/launcher.hpp"
#include "experiments/pendulum_profiles.hpp"
#include "experiments/study_plan.hpp"

namespace etank::experiments {

struct SweepGrid {
  std::string key;                  // a config key, e.g. sac.actor_lr
  std::vector<std::string> values;  // as they would follow `--set key=`
};

struct SweepOptions {
  StudyProfile profile;             // budgets (quick | paper | smoke) and the user's --set after them
  std::vector<std::uint64_t> seeds;
  std::vector<SweepGrid> grids;
  std::vector<double> e0_scales;    // empty: each point trains with the config's own tank settings
  std::filesystem::path config_path, out_dir;
  std::vector<std::string> command; // the etank arguments that run (and resume) this sweep
};

// One setting of the grids' product: its `--set` assignments and its directory name.
struct SweepPoint {
  std::vector<std::string> assignments;  // "key=value"
  std::string name;                      // "base" when there is no grid
};

// "KEY=V1,V2,…" (values with brackets, e.g. [64,64], stay whole); throws UserError naming the problem.
SweepGrid parse_grid(const std::string& text);
// "0.25,0.5,1": every scale a positive number, none twice; throws UserError naming the bad entry.
std::vector<double> parse_e0_scales(const std::string& text);

std::vector<SweepPoint> sweep_points(const std::vector<SweepGrid>& grids);
std::string scale_name(double scale);  // "scale_0.25"

// Run directories, by stage ("train", "task_energy", "eval") — the plan and the report agree on them.
std::filesystem::path sweep_run_dir(const SweepOptions& o, const std::string& stage, const std::string& agent,
                                    const SweepPoint& point, const std::string& scale, std::uint64_t seed);

StudyPlan sweep_plan(const SweepOptions& options);
LaunchOutcome run_sweep(const SweepOptions& options, Launcher& launcher);
SweepOptions sweep_from_dir(const std::filesystem::path& study_dir);

inline constexpr const char* kSweepAgentPlain = "run";  // a grid without --e0-scale: one agent per point

}  // namespace etank::experiments
