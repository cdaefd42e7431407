#pragma once
// How any launcher starts, and records, one task of a plan: a completed task is skipped, a training run
// with checkpoints resumes, anything else unfinished is removed and started afresh; the outcome is left in
// the task's state markers (study_files.hpp). Launchers differ only in where and when tasks run.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "experiments/jobs.hpp"
#include "experiments/study_plan.hpp"
#include "io/directory_lock.hpp"

namespace etank::experiments {

// One launcher at a time per study directory (io/directory_lock.hpp): the local launcher holds it while the
// study runs, the Slurm launcher while it submits. Refused with the holder's PID; a stale lock is taken over
// and said so.
std::unique_ptr<io::DirectoryLock> lock_study(const StudyPlan& plan);

struct TaskStart {
  bool already_done = false;
  std::vector<std::string> args;  // etank arguments to run (fresh or resume)
};

// Decides fresh/resume/skip and removes an unfinished output that cannot be resumed.
TaskStart prepare_task(const StudyTask& task);

// The child process for a prepared task: `etank` + args, its log in the study's logs/, BLAS threads set.
Job task_job(const StudyPlan& plan, const StudyTask& task, const std::vector<std::string>& args,
             const std::filesystem::path& etank, int blas_threads);

// What a launcher's process does while its tasks run: forwards its stop request to them and keeps their
// running markers' heartbeat (study_files.hpp).
JobWatch task_watch(std::vector<std::filesystem::path> outputs);

// Leaves a run task's outcome in its markers: done, failed, or interrupted when this process was asked to stop
// (then the task stopped cleanly and resumes later); a task that never started has its running mark cleared.
void record_outcome(const std::filesystem::path& output, const JobResult& result);

// Runs one task here and now (what a Slurm array task does): prepare, mark running, run, mark the result.
// Returns the task's exit code (0 when it was already done).
int run_task_here(const StudyPlan& plan, const StudyTask& task, const std::filesystem::path& etank,
                  int blas_threads);

}  // namespace etank::experiments
