#include "experiments/task_runner.hpp"

#include <fmt/format.h>

#include <chrono>
#include <system_error>

#include "experiments/study_files.hpp"
#include "runtime/interrupt.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;

std::unique_ptr<io::DirectoryLock> lock_study(const StudyPlan& plan) {
  auto lock = std::make_unique<io::DirectoryLock>(plan.study_dir, study_command_line(plan));
  if (lock->stale_owner()) fmt::print(stderr, "etank: {}\n", lock->takeover_note());
  return lock;
}

TaskStart prepare_task(const StudyTask& task) {
  if (fs::exists(done_marker(task.output))) return {true, {}};
  if (!task.resume_args.empty() && fs::exists(task.output / "checkpoints")) return {false, task.resume_args};
  // Unfinished and not resumable (or killed before its first checkpoint): start over from nothing.
  std::error_code ignored;
  fs::remove_all(task.output, ignored);
  return {false, task.args};
}

Job task_job(const StudyPlan& plan, const StudyTask& task, const std::vector<std::string>& args,
             const fs::path& etank, int blas_threads) {
  std::vector<std::string> argv{etank.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return Job{task.name, std::move(argv), task_log(plan.study_dir, task.name),
             {"OPENBLAS_NUM_THREADS=" + std::to_string(blas_threads < 1 ? 1 : blas_threads)}};
}

JobWatch task_watch(std::vector<fs::path> outputs) {
  JobWatch watch;
  watch.stop_signal = runtime::interrupt_signal;
  watch.heartbeat = [outputs = std::move(outputs)] {
    for (const auto& output : outputs) touch_running_mark(output);
  };
  watch.heartbeat_interval = std::chrono::milliseconds(static_cast<long>(task_heartbeat_s() * 1000.0));
  return watch;
}

void record_outcome(const fs::path& output, const JobResult& result) {
  if (!result.started) {
    std::error_code ignored;
    fs::remove(running_marker(output), ignored);
  } else if (result.exit_code != 0 && runtime::interrupt_requested()) {
    mark_interrupted(output, runtime::interrupt_signal());
  } else {
    mark_finished(output, result.exit_code);
  }
}

int run_task_here(const StudyPlan& plan, const StudyTask& task, const fs::path& etank, int blas_threads) {
  const TaskStart start = prepare_task(task);
  if (start.already_done) return 0;
  mark_running(task.output);
  const auto results = run_jobs({task_job(plan, task, start.args, etank, blas_threads)}, 1, {}, task_watch({task.output}));
  record_outcome(task.output, results.front());
  return results.front().exit_code;
}

}  // namespace etank::experiments
