#pragma once
// `etank status DIR`: one screen per study, from the study's own files (plan, state markers, logs) and,
// when it was submitted to Slurm, the scheduler's queue: every stage and task with its state, the failed
// tasks' last log lines, and the command that resumes the study.
#include <filesystem>
#include <string>
#include <vector>

namespace etank::experiments {

// lost: a process was working on it and is gone without leaving an outcome (killed, or its node went away),
// whatever the scheduler still says; resubmitting resumes it.
enum class TaskState { done, running, queued, failed, interrupted, lost, not_started };

struct TaskStatus {
  std::string stage, task;
  TaskState state = TaskState::not_started;
  std::string detail;  // e.g. "exit 2", "Slurm job 41_1", "pid 1234 on node-3", the running log's last line
  std::filesystem::path log;
};

std::vector<TaskStatus> study_status(const std::filesystem::path& study_dir);
std::string state_name(TaskState state);

// The screen `etank status` prints. Throws UserError when the directory is not a study.
std::string render_study_status(const std::filesystem::path& study_dir);

}  // namespace etank::experiments
