#include "experiments/slurm_launcher.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "experiments/command_output.hpp"
#include "experiments/jobs.hpp"
#include "experiments/study_files.hpp"
#include "experiments/task_runner.hpp"
#include "io/atomic_file.hpp"
#include "io/error.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string first_line(const std::string& text) {
  const auto end = text.find('\n');
  return text.substr(0, end);
}

std::vector<std::string> partitions() {
  const CommandOutput r = run_and_capture({"sinfo", "--noheader", "--format=%P"});
  if (r.exit_code != 0) {
    throw UserError("Slurm is not reachable: sinfo failed (" + first_line(r.err.empty() ? r.out : r.err) +
                    "); is slurmctld running? (or use --launcher local)");
  }
  std::vector<std::string> names;
  std::istringstream lines(r.out);
  std::string name;
  while (lines >> name) {
    if (!name.empty() && name.back() == '*') name.pop_back();  // sinfo marks the default partition
    names.push_back(name);
  }
  return names;
}

std::string joined(const std::vector<std::string>& items, const char* separator) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

void write_slurm_record(const fs::path& study_dir, const std::map<std::string, std::string>& record) {
  io::write_file_atomic(slurm_record_file(study_dir), json(record).dump(2) + "\n");
}

}  // namespace

SlurmQueue read_slurm_queue() {
  // One line per array element (-r), this user's jobs only: array job id, array index, state.
  const CommandOutput r = run_and_capture({"squeue", "--noheader", "--me", "-r", "--format=%F|%K|%T"});
  SlurmQueue queue;
  if (r.exit_code != 0) return queue;
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) {
    const auto a = line.find('|');
    const auto b = line.find('|', a == std::string::npos ? a : a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    int index = 0;
    try {
      index = std::stoi(line.substr(a + 1, b - a - 1));
    } catch (const std::exception&) {
      index = -1;  // not an array element
    }
    const std::string state = line.substr(b + 1);
    // A job whose processes are gone but whose end its node has not confirmed (a cancelled job on a node that
    // is down stays so until the node returns): nothing runs any more, nothing to wait for or to reuse.
    if (state == "COMPLETING") continue;
    queue[line.substr(0, a)][index] = state;
  }
  return queue;
}

std::map<std::string, std::string> read_slurm_record(const fs::path& study_dir) {
  std::ifstream in(slurm_record_file(study_dir));
  if (!in) return {};
  try {
    return json::parse(in).get<std::map<std::string, std::string>>();
  } catch (const json::exception& e) {
    throw UserError(slurm_record_file(study_dir).string() + " is not a Slurm record: " + e.what());
  }
}

SlurmLauncher::SlurmLauncher(SlurmOptions options) : options_(std::move(options)) {}

void SlurmLauncher::check() const {
  for (const char* tool : {"sbatch", "squeue", "sinfo"}) {
    if (!find_on_path(tool)) {
      throw UserError(fmt::format("--launcher slurm: {} not found on PATH; install Slurm's client tools "
                                  "(Debian: slurm-client) or use --launcher local",
                                  tool));
    }
  }
  const auto known = partitions();
  if (!options_.partition.empty() && std::find(known.begin(), known.end(), options_.partition) == known.end()) {
    throw UserError(fmt::format("--slurm-partition {}: no such partition (this cluster has: {})", options_.partition,
                                known.empty() ? std::string("none") : joined(known, ", ")));
  }
}

std::string SlurmLauncher::submit(const StudyPlan& plan, const StudyStage& stage, const std::vector<int>& indices,
                                  const std::vector<std::string>& dependencies) const {
  std::vector<std::string> index_text;
  for (int i : indices) index_text.push_back(std::to_string(i));
  const std::string name = slug(stage.name);
  std::error_code ignored;
  fs::create_directories(plan.study_dir / "logs" / "slurm", ignored);
  std::vector<std::string> argv{"sbatch",
                                "--parsable",
                                "--job-name=etank-" + name,
                                "--array=" + joined(index_text, ","),
                                "--chdir=" + plan.study_dir.string(),
                                "--output=" + (plan.study_dir / "logs" / "slurm" / (name + "-%a.out")).string(),
                                fmt::format("--cpus-per-task={}", options_.cpus_per_task),
                                // A preempted or requeued task runs again and resumes (task_runner.hpp): its
                                // training run continues from its last checkpoint.
                                "--requeue",
                                // 60 s before the time limit the task (exec'ed as the batch shell) is asked
                                // to stop, and passes it on to its etank command: the run stops cleanly at its
                                // last checkpoint rather than being killed, and a resubmission resumes it.
                                "--signal=B:TERM@60",
                                // A requeued task appends to its Slurm log instead of truncating it.
                                "--open-mode=append"};
  if (!options_.partition.empty()) argv.push_back("--partition=" + options_.partition);
  if (!options_.time_limit.empty()) argv.push_back("--time=" + options_.time_limit);
  if (!options_.memory.empty()) argv.push_back("--mem=" + options_.memory);
  if (!dependencies.empty()) {
    argv.push_back("--dependency=afterok:" + joined(dependencies, ":"));
    argv.push_back("--kill-on-invalid-dep=yes");
  }
  argv.insert(argv.end(), options_.extra_args.begin(), options_.extra_args.end());
  argv.push_back("--wrap=exec " + shell_quote(options_.etank.string()) + " study-task " +
                 shell_quote(plan.study_dir.string()) + " --stage " + shell_quote(name) +
                 " --index \"$SLURM_ARRAY_TASK_ID\"");
  const CommandOutput r = run_and_capture(argv);
  const std::string id = first_line(r.out).substr(0, first_line(r.out).find(';'));
  if (r.exit_code != 0 || id.empty()) {
    throw UserError(fmt::format("sbatch refused stage '{}': {}", stage.name, first_line(r.err.empty() ? r.out : r.err)));
  }
  return id;
}

namespace {

// Pending tasks of a stage that Slurm reports as running but whose process is gone or has stopped its
// heartbeat (study_files.hpp): the node went away and Slurm has not noticed yet.
std::vector<std::string> lost_tasks(const StudyStage& stage, const std::vector<int>& pending,
                                    const std::map<int, std::string>& job) {
  std::vector<std::string> lost;
  for (int i : pending) {
    const auto state = job.find(i);
    if (state == job.end() || state->second != "RUNNING") continue;
    const auto mark = read_running_mark(stage.tasks[static_cast<std::size_t>(i)].output);
    if (mark && running_mark_is_stale(*mark)) lost.push_back(stage.tasks[static_cast<std::size_t>(i)].name);
  }
  return lost;
}

void cancel_job(const std::string& id) {
  const CommandOutput r = run_and_capture({"scancel", id});
  if (r.exit_code != 0) throw UserError(fmt::format("scancel {} failed: {}", id, first_line(r.err.empty() ? r.out : r.err)));
}

}  // namespace

LaunchOutcome SlurmLauncher::launch(const StudyPlan& plan) {
  const auto lock = lock_study(plan);
  write_plan(plan);
  auto record = read_slurm_record(plan.study_dir);
  const SlurmQueue queue = read_slurm_queue();
  std::map<std::string, std::string> active;  // stage slug → its job in this launch (queued or running)
  std::set<std::string> replaced;             // stages whose queued job this launch cancelled and replaced
  for (const auto& stage : plan.stages) {
    const std::string name = slug(stage.name);
    std::vector<int> pending;
    for (std::size_t i = 0; i < stage.tasks.size(); ++i) {
      if (!fs::exists(done_marker(stage.tasks[i].output))) pending.push_back(static_cast<int>(i));
    }
    if (pending.empty()) {
      fmt::print("[{}] already done\n", stage.name);
      continue;
    }
    if (record.count(name) && queue.count(record[name])) {
      const auto lost = lost_tasks(stage, pending, queue.at(record[name]));
      const bool waits_for_replaced =
          std::any_of(stage.after.begin(), stage.after.end(), [&](const auto& before) { return replaced.count(slug(before)) > 0; });
      if (lost.empty() && !waits_for_replaced) {
        fmt::print("[{}] already queued or running as job {}\n", stage.name, record[name]);
        active[name] = record[name];
        continue;
      }
      // Its healthy running tasks stop cleanly at the cancel's SIGTERM and resume in the new job.
      cancel_job(record[name]);
      replaced.insert(name);
      fmt::print("[{}] cancelled job {}: {}\n", stage.name, record[name],
                 lost.empty() ? std::string("it waited for a stage submitted again")
                              : fmt::format("lost {} (no heartbeat: its node is gone?)", joined(lost, ", ")));
    }
    std::vector<std::string> dependencies;
    for (const auto& before : stage.after) {
      if (active.count(slug(before))) dependencies.push_back(active[slug(before)]);
    }
    const std::string id = submit(plan, stage, pending, dependencies);
    record[name] = active[name] = id;
    write_slurm_record(plan.study_dir, record);
    fmt::print("[{}] submitted job {}: {} task(s){}\n", stage.name, id, pending.size(),
               dependencies.empty() ? "" : ", after job " + joined(dependencies, ", "));
    std::fflush(stdout);
  }
  if (!options_.wait) {
    fmt::print("follow it with: etank status {}\n", plan.study_dir.string());
    return LaunchOutcome::submitted;
  }
  wait_for(plan, active);
  return LaunchOutcome::completed;
}

void SlurmLauncher::wait_for(const StudyPlan& plan, const std::map<std::string, std::string>& jobs) const {
  const auto pause = std::chrono::duration<double>(options_.poll_interval_s);
  for (;;) {
    const SlurmQueue queue = read_slurm_queue();
    bool any_left = false;
    for (const auto& [stage, id] : jobs) any_left |= queue.count(id) > 0;
    if (!any_left) break;
    std::this_thread::sleep_for(pause);
  }
  for (const auto& stage : plan.stages) {
    for (const auto& task : stage.tasks) {
      if (fs::exists(done_marker(task.output))) continue;
      const fs::path log = task_log(plan.study_dir, task.name);
      const auto code = read_failed_exit_code(task.output);
      throw UserError(code ? fmt::format("study stage '{}' failed: {} exited with {}: {} (log: {})", stage.name,
                                         task.name, *code, log_tail(log, 2), log.string())
                           : fmt::format("study stage '{}' did not finish: {} never completed (cancelled?); "
                                         "see etank status {}",
                                         stage.name, task.name, plan.study_dir.string()));
    }
  }
}

}  // namespace etank::experiments
