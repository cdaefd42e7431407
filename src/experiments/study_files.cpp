#include "experiments/study_files.hpp"

#include <fmt/format.h>
#include <unistd.h>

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

std::string this_host() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

void mark_running(const fs::path& output) {
  std::error_code ignored;
  fs::create_directories(output.parent_path(), ignored);
  fs::remove(failed_marker(output), ignored);
  io::write_file_atomic(running_marker(output), fmt::format("{} {}\n", this_host(), static_cast<long>(::getpid())));
}

std::optional<RunningMark> read_running_mark(const fs::path& output) {
  std::ifstream in(running_marker(output));
  RunningMark mark;
  if (!(in >> mark.host >> mark.pid)) return std::nullopt;
  return mark;
}

void mark_finished(const fs::path& output, int exit_code) {
  std::error_code ignored;
  fs::create_directories(output.parent_path(), ignored);
  if (exit_code == 0) {
    io::write_file_atomic(done_marker(output), "");
  } else {
    io::write_file_atomic(failed_marker(output), fmt::format("{}\n", exit_code));
  }
  fs::remove(running_marker(output), ignored);
}

std::optional<int> read_failed_exit_code(const fs::path& output) {
  std::ifstream in(failed_marker(output));
  int code = 0;
  if (!(in >> code)) return std::nullopt;
  return code;
}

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

}  // namespace etank::experiments
