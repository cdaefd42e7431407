#pragma once
// Runs a plan on this machine: stage after stage, each stage's tasks as child processes, at most `jobs` at
// a time, the cores shared out as BLAS threads. The study waits for it; a failed task stops the study with
// its log's tail and the finished tasks stay finished.
#include <filesystem>

#include "experiments/launcher.hpp"

namespace etank::experiments {

class LocalLauncher final : public Launcher {
 public:
  LocalLauncher(std::filesystem::path etank, int jobs);
  void check() const override {}
  LaunchOutcome launch(const StudyPlan& plan) override;

 private:
  void run_stage(const StudyPlan& plan, const StudyStage& stage) const;
  std::filesystem::path etank_;
  int jobs_;
  int blas_threads_;
};

}  // namespace etank::experiments
