#pragma once
// The files of the DoorOpening study (experiments/door_study.hpp), written into a staging directory:
//   fig5_energy.png        mean ê_k vs step with min–max bands, the four conditions (the paper's Fig. 5)
//   energy_curves.csv      step, then mean/min/max ê_k per condition [J] — the data behind the figure
//   estimate/episodes.csv  the nominal episodes e* was measured on
//   <condition>/episodes.csv
//   summary.json, summary.md
#include <array>
#include <filesystem>
#include <vector>

#include "experiments/door_study.hpp"
#include "experiments/rollout.hpp"

namespace etank::experiments {

struct DoorReportInput {
  const DoorStudyOptions& options;
  const DoorStudyResult& result;
  std::array<const RolloutResult*, 4> rollouts;                           // in DoorStudyResult::conditions order
  std::array<const std::vector<std::vector<double>>*, 4> energy_curves;  // per episode, ê_k per step [J]
  const RolloutResult& estimate;
};

// Throws UserError when a file cannot be written or gnuplot fails.
void write_door_report(const std::filesystem::path& dir, const DoorReportInput& input);

}  // namespace etank::experiments
