#include "experiments/study_files.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "experiments/study_plan.hpp"
#include "io/atomic_file.hpp"
#include "io/error.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path plan_file(const fs::path& study_dir) { return study_dir / "plan.json"; }
fs::path slurm_record_file(const fs::path& study_dir) { return study_dir / "slurm.json"; }
fs::path task_log(const fs::path& study_dir, const std::string& task_name) {
  return study_dir / "logs" / (slug(task_name) + ".log");
}

namespace {
fs::path marker(const fs::path& output, const char* kind) {
  return output.parent_path() / fmt::format(".{}.{}", output.filename().string(), kind);
}
}  // namespace

fs::path done_marker(const fs::path& output) { return marker(output, "done"); }
fs::path failed_marker(const fs::path& output) { return marker(output, "failed"); }
fs::path running_marker(const fs::path& output) { return marker(output, "running"); }
fs::path interrupted_marker(const fs::path& output) { return marker(output, "interrupted"); }

std::string this_host() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

double task_heartbeat_s() {
  const char* text = std::getenv("ETANK_TASK_HEARTBEAT_S");
  const double seconds = text ? std::atof(text) : 0.0;
  return seconds > 0.0 ? seconds : 30.0;
}

void mark_running(const fs::path& output) {
  std::error_code ignored;
  fs::create_directories(output.parent_path(), ignored);
  fs::remove(failed_marker(output), ignored);
  fs::remove(interrupted_marker(output), ignored);
  io::write_file_atomic(running_marker(output),
                        fmt::format("{} {} {}\n", this_host(), static_cast<long>(::getpid()), task_heartbeat_s()));
}

void touch_running_mark(const fs::path& output) {
  std::error_code ignored;  // a missed heartbeat is not worth stopping the task for
  fs::last_write_time(running_marker(output), fs::file_time_type::clock::now(), ignored);
}

std::optional<RunningMark> read_running_mark(const fs::path& output) {
  std::ifstream in(running_marker(output));
  RunningMark mark;
  if (!(in >> mark.host >> mark.pid)) return std::nullopt;
  if (!(in >> mark.heartbeat_s)) mark.heartbeat_s = 0.0;
  std::error_code error;
  const auto touched = fs::last_write_time(running_marker(output), error);
  if (!error) mark.age_s = std::chrono::duration<double>(fs::file_time_type::clock::now() - touched).count();
  return mark;
}

bool running_mark_is_stale(const RunningMark& mark) {
  if (mark.host == this_host() && ::kill(static_cast<pid_t>(mark.pid), 0) != 0 && errno != EPERM) return true;
  return mark.heartbeat_s > 0.0 && mark.age_s > 3.0 * mark.heartbeat_s;
}

void mark_finished(const fs::path& output, int exit_code) {
  std::error_code ignored;
  fs::create_directories(output.parent_path(), ignored);
  if (exit_code == 0) {
    io::write_file_atomic(done_marker(output), "");
  } else {
    io::write_file_atomic(failed_marker(output), fmt::format("{}\n", exit_code));
  }
  fs::remove(interrupted_marker(output), ignored);
  fs::remove(running_marker(output), ignored);
}

void mark_interrupted(const fs::path& output, int signal) {
  std::error_code ignored;
  io::write_file_atomic(interrupted_marker(output), fmt::format("{}\n", signal));
  fs::remove(running_marker(output), ignored);
}

namespace {
std::optional<int> read_number(const fs::path& path) {
  std::ifstream in(path);
  int value = 0;
  if (!(in >> value)) return std::nullopt;
  return value;
}
}  // namespace

std::optional<int> read_failed_exit_code(const fs::path& output) { return read_number(failed_marker(output)); }
std::optional<int> read_interrupting_signal(const fs::path& output) { return read_number(interrupted_marker(output)); }

double read_recommended_initial_energy(const fs::path& task_energy_dir) {
  const fs::path path = task_energy_dir / kTaskEnergyFile;
  std::ifstream in(path);
  if (!in) throw UserError("cannot read " + path.string() + " (did the task-energy stage run?)");
  try {
    const json j = json::parse(in);
    return j.at(kRecommendedInitialEnergyKey).get<double>();
  } catch (const json::exception& e) {
    throw UserError(path.string() + ": " + e.what());
  }
}

MeasuredGait read_measured_gait(const fs::path& evaluation_dir, double control_dt_s) {
  const fs::path path = evaluation_dir / "summary.json";
  std::ifstream in(path);
  if (!in) throw UserError("cannot read " + path.string() + " (did φ∞'s evaluation run?)");
  MeasuredGait gait;
  try {
    const json j = json::parse(in);
    const double energy_j = j.at("mean_energy_spent_j").get<double>(), steps = j.at("mean_steps").get<double>();
    gait.mean_outflow_power_w = energy_j / (steps * control_dt_s);
    const json& metrics = j.at("metrics");
    if (!metrics.contains("mean_forward_velocity_m_s"))
      throw UserError(path.string() + ": the task has no forward_velocity_m_s metric to measure a speed with");
    gait.mean_forward_velocity_m_s = metrics.at("mean_forward_velocity_m_s").get<double>();
  } catch (const json::exception& e) {
    throw UserError(path.string() + " is not an evaluation's summary: " + e.what());
  }
  if (!(std::isfinite(gait.mean_outflow_power_w) && gait.mean_outflow_power_w > 0.0))
    throw UserError(fmt::format("{}: φ∞'s mean outflow power is {} W; a budget relative to it needs a power > 0",
                                path.string(), gait.mean_outflow_power_w));
  return gait;
}

}  // namespace etank::experiments
