// `etank study-task DIR --stage S --index I`: runs one task of a study's plan here (what each Slurm array
// task executes); a finished task is skipped, a training run resumes. Not meant to be typed by hand.
#include <fmt/format.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "experiments/jobs.hpp"
#include "experiments/study_files.hpp"
#include "experiments/study_plan.hpp"
#include "experiments/task_runner.hpp"
#include "io/error.hpp"
#include "runtime/interrupt.hpp"

namespace etank::cli {
namespace {

struct StudyTaskOptions {
  std::string dir, stage;
  int index = 0;
};

// Slurm gives each task its CPUs; the task's math uses exactly those.
int blas_threads_from_scheduler() {
  const char* cpus = std::getenv("SLURM_CPUS_PER_TASK");
  const int n = cpus ? std::atoi(cpus) : 1;
  return n > 0 ? n : 1;
}

void run(const StudyTaskOptions& o) {
  const experiments::StudyPlan plan = experiments::read_plan(o.dir);
  const experiments::StudyStage& stage = experiments::find_stage(plan, o.stage);
  if (o.index < 0 || o.index >= static_cast<int>(stage.tasks.size()))
    throw UserError(fmt::format("--index {}: stage '{}' has tasks 0 to {}", o.index, stage.name, stage.tasks.size() - 1));
  const experiments::StudyTask& task = stage.tasks[static_cast<std::size_t>(o.index)];
  const int code = experiments::run_task_here(plan, task, experiments::current_executable(), blas_threads_from_scheduler());
  if (code != 0 && runtime::interrupt_requested())  // a preemption, a requeue, the time limit's warning
    throw runtime::Interrupted(fmt::format("{} (signal {}): it stopped cleanly and resumes when the task runs again",
                                           task.name, runtime::interrupt_signal()));
  if (code != 0) {
    const auto log = experiments::task_log(plan.study_dir, task.name);
    throw UserError(fmt::format("{} exited with {}: {} (log: {})", task.name, code, experiments::log_tail(log, 2),
                                log.string()));
  }
  fmt::print("{}: done\n", task.name);
}

}  // namespace

void add_study_task_command(CLI::App& app) {
  // An empty group hides it from `etank --help`: launchers call it, users do not.
  auto* cmd = app.add_subcommand("study-task", "Run one task of a study's plan (used by the Slurm launcher)")->group("");
  auto o = std::make_shared<StudyTaskOptions>();
  cmd->add_option("dir", o->dir, "Study directory")->required();
  cmd->add_option("--stage", o->stage, "Stage name or slug")->required();
  cmd->add_option("--index", o->index, "Task index in the stage")->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace etank::cli
