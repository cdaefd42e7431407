#include "rl/run_files.hpp"

#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"
#include "runtime/platform.hpp"

namespace etank::rl {
namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> progress_columns(const std::vector<std::string>& port_names) {
  std::vector<std::string> columns = {
      "epoch",          "env_steps",           "grad_steps", "wall_s",         "steps_per_s",
      "epoch_return",   "episodes",            "mean_episode_return",          "epoch_energy_spent",
      "mean_episode_energy", "max_episode_energy", "depletions", "alpha",      "actor_loss",
      "critic_loss",    "eval_return",         "eval_success",  "max_window_energy"};
  for (const auto& port : port_names) columns.push_back("epoch_energy_spent_" + port);
  return columns;
}

std::string progress_row_text(const EpochRow& r) {
  std::ostringstream out;
  // The header's port names do not matter here, only their number (end_row checks the field count).
  io::CsvWriter row(out, progress_columns(std::vector<std::string>(r.port_energy_spent_j.size())));
  out.str("");  // the header CsvWriter printed is not part of a row
  row << r.epoch << r.env_steps << r.grad_steps << r.wall_s << r.steps_per_s << r.epoch_return << r.episodes
      << r.mean_episode_return << r.epoch_energy_spent_j << r.mean_episode_energy_j << r.max_episode_energy_j
      << r.depletions << r.alpha << r.actor_loss << r.critic_loss << r.eval_return
      << r.eval_success << r.max_window_energy_j;
  for (double spent_j : r.port_energy_spent_j) row << spent_j;
  std::string text = out.str();
  row.end_row();
  return text;
}

std::vector<std::string> read_progress_rows(const fs::path& run_dir, int keep_epochs) {
  std::vector<std::string> rows;
  std::ifstream in(run_dir / kProgressFile);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line) && static_cast<int>(rows.size()) < keep_epochs) rows.push_back(line);
  return rows;
}

void write_progress(const fs::path& run_dir, const std::vector<std::string>& rows,
                    const std::vector<std::string>& port_names) {
  std::ostringstream out;
  io::CsvWriter header(out, progress_columns(port_names));  // prints the header line
  for (const auto& row : rows) out << row << '\n';
  io::write_file_atomic(run_dir / kProgressFile, out.str());
}

void write_run_config(const fs::path& run_dir, const config::TrainConfig& config) {
  io::write_file_atomic(run_dir / kRunConfigFile, config::to_yaml(config));
}

config::TrainConfig read_run_config(const fs::path& run_dir) {
  const fs::path path = run_dir / kRunConfigFile;
  if (!fs::exists(path))
    throw UserError(fmt::format("{}: no {} (not a training run directory)", run_dir.string(), kRunConfigFile));
  return config::load_train_config(path.string());
}

namespace {

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace

void record_session(const fs::path& run_dir, int starting_epoch) {
  const fs::path path = run_dir / kMetadataFile;
  json metadata = {{"sessions", json::array()}};
  if (fs::exists(path)) {
    bool valid = false;
    try {
      metadata = json::parse(std::ifstream(path));
      valid = metadata.is_object() && metadata.contains("sessions") && metadata["sessions"].is_array();
    } catch (const json::exception&) {
    }
    if (!valid)
      throw UserError(fmt::format("{}: not an etank run metadata file (expected {{\"sessions\": [...]}})", path.string()));
  }
  metadata["sessions"].push_back(
      {{"started_utc", utc_now()}, {"starting_epoch", starting_epoch}, {"platform", runtime::describe_platform()}});
  io::write_file_atomic(path, metadata.dump(2) + "\n");
}

fs::path run_policy_checkpoint(const fs::path& run_dir, const config::TrainConfig& config) {
  const bool best = config.evaluation.policy == config::RunPolicy::best;
  const fs::path chosen = run_dir / "checkpoints" / (best ? "best" : "latest");
  if (!fs::exists(chosen)) {  // a directory without its manifest is for load_checkpoint to name
    throw UserError(fmt::format(
        "{}: the run's policy is its {} checkpoint (evaluation.policy = {}), which does not exist yet{}; name "
        "{}/checkpoints/{} to use the other one",
        run_dir.string(), best ? "best" : "latest", config::to_string(config.evaluation.policy),
        best ? fmt::format(" (evaluations run every {} epochs)", config.evaluation.every_episodes) : "",
        run_dir.string(), best ? "latest" : "best"));
  }
  return chosen;
}

std::filesystem::path evaluated_checkpoint_dir(const std::filesystem::path& run_dir, int epoch) {
  return run_dir / "checkpoints" / "evaluated" / fmt::format("epoch_{:05d}", epoch);
}

}  // namespace etank::rl
