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
// `.failed` (holding the exit code) when its last attempt failed, `.running` (holding "host pid") while a
// process works on it. A completed output is never touched again; an unfinished one is redone or resumed.
std::filesystem::path done_marker(const std::filesystem::path& output);
std::filesystem::path failed_marker(const std::filesystem::path& output);
std::filesystem::path running_marker(const std::filesystem::path& output);

struct RunningMark {
  std::string host;
  long pid = 0;
};
void mark_running(const std::filesystem::path& output);  // this host and process
std::optional<RunningMark> read_running_mark(const std::filesystem::path& output);
void mark_finished(const std::filesystem::path& output, int exit_code);  // done (0) or failed, running cleared
std::optional<int> read_failed_exit_code(const std::filesystem::path& output);

// What `etank task-energy --out DIR` writes and the φ_e0 runs read: DIR/task_energy.json, its key for e0.
inline constexpr const char* kTaskEnergyFile = "task_energy.json";
inline constexpr const char* kRecommendedInitialEnergyKey = "recommended_initial_energy_j";

// task_energy.json's recommended e0 [J] (e* with the study's margin), as `etank task-energy --out DIR` wrote it.
double read_recommended_initial_energy(const std::filesystem::path& task_energy_dir);

std::string this_host();

}  // namespace etank::experiments
