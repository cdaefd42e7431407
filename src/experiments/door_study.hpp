#pragma once
// The paper's passivization-in-inference experiment on DoorOpening (Sec. V-A, Fig. 5):
//   1. e* of the agent: the largest energy spent ê_N over `episodes` nominal episodes without the tank
//      (held-out seeds, so the evaluation below is not the sample e* was measured on);
//   2. four conditions over the same `episodes` evaluation seeds:
//        phi_inf          φ∞|∞     nominal, no tank gate
//        phi_estar        φ∞|e*    nominal, tank (inference mode) at e0 = e*·(1 + margin)
//        phi_inf_field    φ∞|∞,δ   force field, no tank gate
//        phi_estar_field  φ∞|e*,δ  force field, tank at e0
//   3. DIR/fig5_energy.png (mean ê_k vs step with min–max bands), DIR/energy_curves.csv (the data behind it),
//      DIR/<condition>/episodes.csv, DIR/summary.json and DIR/summary.md;
//   4. with a video, DIR/door_field.mp4 (or .gif): φ∞|∞,δ beside φ∞|e*,δ on the first evaluation seed
//      (experiments/paired_video.hpp), rendered after the conditions and from rollouts of their own, so the
//      files above are the same with and without it.
//
// The force field δ: a periodic vertical force on the hand, F(t) = A sin(2π f t) ẑ, held over each agent step
// (so its work is accounted exactly per substep). A constant force only shifts the arm's equilibrium, after
// which nothing moves and no more energy is spent; a periodic one keeps the agent fighting it, so without the
// tank its energy use grows without bound — the situation of the paper's Fig. 5. The default amplitude
// (20 N at 1 Hz) makes the tank at e* deplete in every perturbed episode (the paper's choice of magnitude).
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "render/frame_overlay.hpp"
#include "sim/mujoco_env.hpp"
#include "wrappers/periodic_force_field.hpp"
#include "wrappers/wrapper.hpp"

namespace etank::experiments {

struct DoorStudyVideo {
  std::string format = "mp4";              // mp4 or gif: DIR/door_field.<format>
  render::FrameSize panel_size{320, 240};  // each of the two panels
  std::optional<double> fps;               // frames per second of simulated time; the agent's 50 when unset
};

struct DoorStudyOptions {
  std::filesystem::path out_dir;
  int episodes = 100;                       // per condition, and for the e* estimate
  std::string policy = "scripted:door";     // any policy by name (experiments/policy_factory.hpp)
  std::string env = "door";                 // a Door task: door, or door_robosuite (robosuite-benchmark's agents)
  wrappers::PeriodicForce force;
  double margin = 0.0;                      // e0 = e*·(1 + margin); the paper: 0
  std::uint64_t seed = 0;                   // evaluation seeds from here; e* from seed + kEstimateSeedOffset
  double passivity_tolerance_j = 0.01;      // residuals above count as violations in the summary
  bool overwrite = false;
  std::optional<DoorStudyVideo> video;
};

inline constexpr std::uint64_t kEstimateSeedOffset = 1'000'000;

struct DoorConditionSummary {
  std::string name;
  bool tank = false;
  bool field = false;
  int episodes = 0;
  int successes = 0;                // episodes in which the hinge exceeded 0.3 rad
  double mean_max_hinge_rad = 0.0;
  double mean_energy_spent_j = 0.0; // mean ê_N
  double max_energy_spent_j = 0.0;
  int depletions = 0;
  double mean_depletion_step = -1.0;  // over the depleted episodes
  double max_passivity_residual_j = 0.0;
  long passivity_violations = 0;      // steps with r_k > tolerance
  double mean_return = 0.0;
};

struct DoorStudyResult {
  double task_energy_j = 0.0;     // e*
  double initial_energy_j = 0.0;  // e0
  double control_dt_s = 0.02;     // the agent step of the study's environment (door 20 ms, door_robosuite 50 ms)
  std::array<DoorConditionSummary, 4> conditions;
  double wall_s = 0.0;
};

// Runs the study and commits DIR atomically. Throws UserError for bad options (naming them), an unknown
// policy, or an existing non-empty DIR without overwrite.
DoorStudyResult run_door_study(const DoorStudyOptions& options);

}  // namespace etank::experiments
