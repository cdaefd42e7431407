#include "experiments/task_runner.hpp"

#include <system_error>

#include "experiments/study_files.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;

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

int run_task_here(const StudyPlan& plan, const StudyTask& task, const fs::path& etank, int blas_threads) {
  const TaskStart start = prepare_task(task);
  if (start.already_done) return 0;
  mark_running(task.output);
  const auto results = run_jobs({task_job(plan, task, start.args, etank, blas_threads)}, 1);
  const int exit_code = results.front().exit_code;
  mark_finished(task.output, exit_code);
  return exit_code;
}

}  // namespace etank::experiments
