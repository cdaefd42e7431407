#include "experiments/study_status.hpp"

#include <fmt/format.h>
#include <map>

#include "experiments/command_output.hpp"
#include "experiments/jobs.hpp"
#include "experiments/slurm_launcher.hpp"
#include "experiments/study_files.hpp"
#include "experiments/study_plan.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;

std::string state_name(TaskState state) {
  switch (state) {
    case TaskState::done: return "done";
    case TaskState::running: return "running";
    case TaskState::queued: return "queued";
    case TaskState::failed: return "failed";
    case TaskState::interrupted: return "interrupted";
    case TaskState::lost: return "lost";
    case TaskState::not_started: return "not started";
  }
  return "?";
}

namespace {

std::string lost_detail(const RunningMark& mark) {
  return fmt::format("pid {} on {} is gone (last heartbeat {:.0f} s ago) without a result", mark.pid, mark.host,
                     mark.age_s);
}

TaskStatus status_of(const StudyStage& stage, std::size_t index, const StudyPlan& plan, const std::string& job_id,
                     const SlurmQueue& queue) {
  const StudyTask& task = stage.tasks[index];
  TaskStatus s{stage.name, task.name, TaskState::not_started, "", task_log(plan.study_dir, task.name)};
  if (fs::exists(done_marker(task.output))) {
    s.state = TaskState::done;
    return s;
  }
  const auto job = job_id.empty() ? queue.end() : queue.find(job_id);
  const auto mark = read_running_mark(task.output);
  const bool mark_stale = mark && running_mark_is_stale(*mark);
  if (job != queue.end() && job->second.count(static_cast<int>(index))) {
    const std::string& slurm_state = job->second.at(static_cast<int>(index));
    const bool running = slurm_state == "RUNNING";
    s.state = running ? TaskState::running : TaskState::queued;
    s.detail = fmt::format("Slurm job {}_{} {}", job_id, index, slurm_state);
    if (running && mark_stale) {  // Slurm has not noticed yet that the node is gone
      s.state = TaskState::lost;
      s.detail += ", but " + lost_detail(*mark);
    }
  } else if (job != queue.end()) {
    s.state = TaskState::queued;  // the array's pending elements may be listed as one line
    s.detail = fmt::format("Slurm job {}", job_id);
  } else if (const auto code = read_failed_exit_code(task.output)) {
    s.state = TaskState::failed;
    s.detail = fmt::format("exit {}", *code);
  } else if (const auto signal = read_interrupting_signal(task.output)) {
    s.state = TaskState::interrupted;
    s.detail = fmt::format("stopped by signal {}; its run keeps its last checkpoint", *signal);
  } else if (mark) {
    s.state = mark_stale ? TaskState::lost : TaskState::running;
    s.detail = mark_stale ? lost_detail(*mark) : fmt::format("pid {} on {}", mark->pid, mark->host);
  }
  if (s.state == TaskState::running) {
    const std::string last = log_tail(s.log, 1);
    if (!last.empty()) s.detail += ": " + last;
  }
  return s;
}

}  // namespace

std::vector<TaskStatus> study_status(const fs::path& study_dir) {
  const StudyPlan plan = read_plan(study_dir);
  const auto record = read_slurm_record(study_dir);
  const SlurmQueue queue = record.empty() ? SlurmQueue{} : read_slurm_queue();
  std::vector<TaskStatus> all;
  for (const auto& stage : plan.stages) {
    const auto job = record.find(slug(stage.name));
    const std::string job_id = job == record.end() ? "" : job->second;
    for (std::size_t i = 0; i < stage.tasks.size(); ++i) all.push_back(status_of(stage, i, plan, job_id, queue));
  }
  return all;
}

std::string render_study_status(const fs::path& study_dir) {
  const StudyPlan plan = read_plan(study_dir);
  const auto tasks = study_status(study_dir);
  std::map<TaskState, int> counts;
  for (const auto& t : tasks) ++counts[t.state];
  std::string screen = fmt::format("study {}: {} of {} tasks done", plan.study_dir.string(), counts[TaskState::done],
                                   tasks.size());
  for (TaskState s : {TaskState::running, TaskState::queued, TaskState::failed, TaskState::interrupted, TaskState::lost}) {
    if (counts[s] > 0) screen += fmt::format(", {} {}", counts[s], state_name(s));
  }
  screen += "\n";
  std::string stage;
  for (const auto& t : tasks) {
    if (t.stage != stage) screen += fmt::format("[{}]\n", stage = t.stage);
    screen += fmt::format("  {:<32} {:<11} {}\n", t.task, state_name(t.state), t.detail);
  }
  for (const auto& t : tasks) {
    if (t.state != TaskState::failed) continue;
    screen += fmt::format("failed: {} ({}); last lines of {}:\n", t.task, t.detail, t.log.string());
    const std::string tail = log_tail(t.log, 3);
    screen += "  " + (tail.empty() ? std::string("(empty log)") : tail) + "\n";
  }
  if (counts[TaskState::done] != static_cast<int>(tasks.size())) {
    screen += "resume with: " + study_command_line(plan) + "\n";
  }
  return screen;
}

}  // namespace etank::experiments
