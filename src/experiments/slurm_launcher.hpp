#pragma once
// Runs a plan on a Slurm cluster: each stage becomes one job array (a task per seed or setting) submitted
// with sbatch, chained to the stages it waits for with --dependency=afterok and --kill-on-invalid-dep=yes, so
// that a failure cancels what depends on it. Each array task runs `etank study-task DIR --stage S --index I`,
// which starts, resumes or skips its task exactly as the local launcher does (task_runner.hpp). Submitting
// again resumes: complete stages are skipped, stages still queued or running are reused, not resubmitted.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "experiments/launcher.hpp"

namespace etank::experiments {

struct SlurmOptions {
  std::filesystem::path etank;           // the etank executable the tasks run (visible on the nodes)
  std::string partition;                 // --partition (empty: the cluster's default)
  std::string time_limit;                // --time, e.g. "02:00:00" (empty: the partition's default)
  std::string memory;                    // --mem, e.g. "4G" (empty: the partition's default)
  int cpus_per_task = 1;                 // --cpus-per-task: each task's BLAS threads
  std::vector<std::string> extra_args;   // passed to sbatch as they are (--slurm-arg)
  bool wait = false;                     // wait for the study to finish (poll squeue) and report failures
  double poll_interval_s = 2.0;
};

// A task's state as the scheduler reports it: job array id → array index → state ("PENDING", "RUNNING", …).
using SlurmQueue = std::map<std::string, std::map<int, std::string>>;

// This user's jobs in the queue (squeue); empty when squeue is not there or fails.
SlurmQueue read_slurm_queue();

// The job array ids recorded per stage slug in the study's slurm.json (empty when none was submitted).
std::map<std::string, std::string> read_slurm_record(const std::filesystem::path& study_dir);

class SlurmLauncher final : public Launcher {
 public:
  explicit SlurmLauncher(SlurmOptions options);
  void check() const override;
  LaunchOutcome launch(const StudyPlan& plan) override;

 private:
  std::string submit(const StudyPlan& plan, const StudyStage& stage, const std::vector<int>& indices,
                     const std::vector<std::string>& dependencies) const;
  void wait_for(const StudyPlan& plan, const std::map<std::string, std::string>& jobs) const;
  SlurmOptions options_;
};

}  // namespace etank::experiments
