#include "experiments/local_launcher.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "experiments/jobs.hpp"
#include "experiments/study_files.hpp"
#include "experiments/task_runner.hpp"
#include "io/directory_lock.hpp"
#include "io/error.hpp"
#include "runtime/interrupt.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;

LocalLauncher::LocalLauncher(fs::path etank, int jobs) : etank_(std::move(etank)), jobs_(std::max(1, jobs)) {
  // Parallel seeds share the cores rather than oversubscribe them.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  blas_threads_ = std::max(1, cores / jobs_);
}

LaunchOutcome LocalLauncher::launch(const StudyPlan& plan) {
  const auto lock = lock_study(plan);
  write_plan(plan);
  for (const auto& stage : plan.stages) run_stage(plan, stage);
  return LaunchOutcome::completed;
}

void LocalLauncher::run_stage(const StudyPlan& plan, const StudyStage& stage) const {
  std::vector<Job> pending;
  std::vector<const StudyTask*> tasks;
  for (const auto& task : stage.tasks) {
    const TaskStart start = prepare_task(task);
    if (start.already_done) continue;
    pending.push_back(task_job(plan, task, start.args, etank_, blas_threads_));
    tasks.push_back(&task);
  }
  if (pending.empty()) {
    fmt::print("[{}] already done\n", stage.name);
    return;
  }
  fmt::print("[{}] {} job(s), {} in parallel\n", stage.name, pending.size(), jobs_);
  std::fflush(stdout);
  std::vector<fs::path> outputs;
  for (const auto* task : tasks) {
    mark_running(task->output);
    outputs.push_back(task->output);
  }
  const auto results = run_jobs(
      pending, jobs_,
      [](const JobResult& r) {
        const bool stopped = r.exit_code != 0 && runtime::interrupt_requested();
        fmt::print("  {} {} ({:.0f} s)\n", r.exit_code == 0 ? "done  " : stopped ? "stopped" : "FAILED", r.name,
                   r.wall_s);
        std::fflush(stdout);
      },
      task_watch(outputs));
  for (std::size_t i = 0; i < results.size(); ++i) record_outcome(tasks[i]->output, results[i]);
  if (runtime::interrupt_requested())
    throw runtime::Interrupted(fmt::format("in stage '{}': its tasks stopped cleanly and finished tasks are kept; "
                                           "resume with: {}",
                                           stage.name, study_command_line(plan)));
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i].exit_code != 0) {
      throw UserError(fmt::format("study stage '{}' failed: {} exited with {}: {} (log: {})", stage.name,
                                  results[i].name, results[i].exit_code, log_tail(pending[i].log_path, 2),
                                  pending[i].log_path.string()));
    }
  }
}

}  // namespace etank::experiments
