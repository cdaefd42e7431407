#pragma once
// Every file a study's stages and launchers write or read, by name, in one place: the plan, the per-task
// state markers beside each output, the logs, the Slurm record, and the task energy e* that links the
// task-energy stage to the φ_e0 training runs.
#include <filesystem>
#include <optional>
#include <string>

namespace etank::experiments {

std::filesystem::path plan_file(const std::filesystem::path& study_dir);        // plan.json
std::filesystem::path slurm_record_file(const std::filesystem::path& study_dir);  // slurm.json: stage → job id
std::filesystem::path task_log(const std::filesystem::path& study_dir, const std::string& task_name);

// State markers beside a task's output `<dir>/<name>`: `<dir>/.<name>.done` once it completed,
// `.failed` (holding the exit code) when its last attempt failed, `.interrupted` (holding the signal) when a
// stop signal ended it cleanly (a requeue, a preemption, Ctrl-C), `.running` (holding "host pid heartbeat_s")
// while a process works on it. A completed output is never touched again; an unfinished one is redone or
// resumed.
//
// The process that wrote `.running` touches it every heartbeat_s seconds while the task runs. A node that
// disappears takes its processes with it and writes nothing more, and its scheduler may report the task as
// running for minutes (Slurm until SlurmdTimeout): a marker whose process is gone (this host) or whose heartbeat
// stopped (any host) is what says the task is lost.
std::filesystem::path done_marker(const std::filesystem::path& output);
std::filesystem::path failed_marker(const std::filesystem::path& output);
std::filesystem::path interrupted_marker(const std::filesystem::path& output);
std::filesystem::path running_marker(const std::filesystem::path& output);

struct RunningMark {
  std::string host;
  long pid = 0;
  double heartbeat_s = 0.0;  // 0: a marker without a heartbeat (older etank)
  double age_s = 0.0;        // since the marker was last touched
};
// The heartbeat interval of tasks started now: 30 s, or ETANK_TASK_HEARTBEAT_S (tests use a short one).
double task_heartbeat_s();
void mark_running(const std::filesystem::path& output);  // this host and process
void touch_running_mark(const std::filesystem::path& output);  // the heartbeat
std::optional<RunningMark> read_running_mark(const std::filesystem::path& output);
// True when the marked process cannot be working on the task any more: it is not running (this host), or
// its heartbeat is more than three intervals old.
bool running_mark_is_stale(const RunningMark& mark);
void mark_finished(const std::filesystem::path& output, int exit_code);  // done (0) or failed, running cleared
void mark_interrupted(const std::filesystem::path& output, int signal);  // running cleared
std::optional<int> read_failed_exit_code(const std::filesystem::path& output);
std::optional<int> read_interrupting_signal(const std::filesystem::path& output);

// What `etank task-energy --out DIR` writes and the φ_e0 runs read: DIR/task_energy.json, its key for e0.
inline constexpr const char* kTaskEnergyFile = "task_energy.json";
inline constexpr const char* kRecommendedInitialEnergyKey = "recommended_initial_energy_j";

// task_energy.json's recommended e0 [J] (e* with the study's margin), as `etank task-energy --out DIR` wrote it.
double read_recommended_initial_energy(const std::filesystem::path& task_energy_dir);

// What the energy-budget study's φ_P and φ_λ runs read from φ∞'s evaluation (`etank evaluate --out DIR`,
// DIR/summary.json): its mean outflow power P∞ = mean ê per episode / (mean steps × control period) [W] and
// its mean forward speed v∞ (the task's forward_velocity_m_s metric) [m/s].
struct MeasuredGait {
  double mean_outflow_power_w = 0.0;
  double mean_forward_velocity_m_s = 0.0;
};
// Throws UserError naming the file when it is missing, is not an evaluation's summary, the task has no
// forward_velocity_m_s metric, or the power is not a finite number > 0.
MeasuredGait read_measured_gait(const std::filesystem::path& evaluation_dir, double control_dt_s);

std::string this_host();

}  // namespace etank::experiments
