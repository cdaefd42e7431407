#pragma once
// Runs command lines as child processes, at most `parallel` at a time, each with its output in a log file.
// Studies run their stages this way: every stage is an ordinary `etank` command writing ordinary files, so a
// study can be resumed, inspected or re-run stage by stage, and seeds use both cores without threads.
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace etank::experiments {

struct Job {
  std::string name;                  // for messages, e.g. "train phi_inf seed 7"
  std::vector<std::string> argv;     // argv[0] is the program path
  std::filesystem::path log_path;    // stdout and stderr of the child
  std::vector<std::string> extra_environment;  // "NAME=value" entries added to (or replacing in) ours
};

struct JobResult {
  std::string name;
  int exit_code = -1;                // 128 + signal when killed
  double wall_s = 0.0;
  bool started = false;              // false: a stop request came before its turn
};

// Called when a job finishes (in completion order), e.g. to print progress.
using JobListener = std::function<void(const JobResult&)>;

// What the parent does while its children run.
struct JobWatch {
  // The stop signal this process was asked to stop with (0 while none): no further job starts, and the
  // running ones are sent that signal once, so that they stop as cleanly as their parent (a signal sent to
  // the parent alone, by `kill PID` or Slurm's --signal=B:, would otherwise leave them running).
  std::function<int()> stop_signal;
  std::function<void()> heartbeat;   // called every heartbeat_interval while jobs run (a liveness record)
  std::chrono::milliseconds heartbeat_interval{30000};
};

// Returns one result per job, in the order given. Throws UserError if a child cannot be started.
std::vector<JobResult> run_jobs(const std::vector<Job>& jobs, int parallel, const JobListener& on_finish = {},
                                const JobWatch& watch = {});

// Path of the running executable (/proc/self/exe), so a study can call its own binary.
std::filesystem::path current_executable();

// Last lines of a log file, for error messages that point at the cause.
std::string log_tail(const std::filesystem::path& log_path, int lines);

}  // namespace etank::experiments
