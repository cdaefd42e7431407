#pragma once
// A launcher runs a study's plan. The study describes its jobs and their dependencies (study_plan.hpp);
// where they run is the launcher's business: the local process pool (local_launcher.hpp) or Slurm job
// arrays chained by dependencies (slurm_launcher.hpp). A third engine is one new file behind this interface.
#include "experiments/study_plan.hpp"

namespace etank::experiments {

enum class LaunchOutcome {
  completed,  // every stage ran here and finished (the local pool)
  submitted,  // handed to a scheduler: `etank status` follows it
};

class Launcher {
 public:
  virtual ~Launcher() = default;
  // Checks that the launcher can run at all (e.g. Slurm reachable, partition known) before a study writes
  // anything: throws UserError with the one-line reason.
  virtual void check() const = 0;
  // Runs (or submits) every stage that is not complete yet. Throws UserError when a stage fails or cannot be
  // submitted, naming the task and its log.
  virtual LaunchOutcome launch(const StudyPlan& plan) = 0;
};

}  // namespace etank::experiments
