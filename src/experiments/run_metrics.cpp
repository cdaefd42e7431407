#include "experiments/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "io/csv.hpp"
#include "io/error.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kFinalWindowSteps = 50;

std::vector<double> column(const io::CsvTable& table, const std::string& name, const std::string& where) {
  const std::size_t index = table.column(name);
  std::vector<double> values;
  values.reserve(table.rows.size());
  for (const auto& row : table.rows) {
    try {
      values.push_back(std::stod(row[index]));
    } catch (const std::exception&) {
      throw UserError(where + ": column " + name + " holds '" + row[index] + "', not a number");
    }
  }
  return values;
}

}  // namespace

TrainingCurves read_progress(const fs::path& run) {
  const std::string path = (run / "progress.csv").string();
  const auto table = io::read_csv(path);
  if (table.rows.empty()) throw UserError(path + " has no epoch");
  return {column(table, "epoch", path),          column(table, "epoch_return", path),
          column(table, "mean_episode_return", path), column(table, "epoch_energy_spent", path),
          column(table, "mean_episode_energy", path), column(table, "depletions", path),
          column(table, "eval_return", path)};
}

std::vector<std::string> training_kernels(const fs::path& run) {
  std::vector<std::string> kernels;
  std::ifstream in(run / "metadata.json");
  if (!in) return kernels;
  try {
    const json metadata = json::parse(in);
    for (const auto& session : metadata.at("sessions"))
      kernels.push_back(session.at("platform").at("blas").value("openblas_core", "not OpenBLAS"));
  } catch (const json::exception&) {
    throw UserError((run / "metadata.json").string() + " is not an etank run metadata file");
  }
  return kernels;
}

InferenceCurves read_inference(const fs::path& run) {
  const std::string path = (run / "steps.csv").string();
  const auto table = io::read_csv(path);
  const auto episode = column(table, "episode", path), step = column(table, "step", path);
  const auto q = column(table, "q_0", path), tau = column(table, "tau_0", path);
  const auto spent = column(table, "energy_spent", path);
  InferenceCurves curves;
  std::vector<double> counts;
  double final_error_sum = 0.0, final_error_count = 0.0, tv_tau = 0.0, tv_d = 0.0, net_d = 0.0;
  std::set<double> episodes;
  for (std::size_t i = 0; i < step.size(); ++i) {
    const auto k = static_cast<std::size_t>(step[i]);
    if (curves.position_error.size() <= k) {
      curves.position_error.resize(k + 1, 0.0);
      curves.energy_spent_j.resize(k + 1, 0.0);
      counts.resize(k + 1, 0.0);
    }
    const double d = 1.0 - std::sin(q[i]);  // β = q for the Pendulum; d_k = 1 − sin β_k
    curves.position_error[k] += d;
    curves.energy_spent_j[k] += spent[i];
    counts[k] += 1.0;
    curves.task_energy_j = std::max(curves.task_energy_j, spent[i]);
    episodes.insert(episode[i]);
    if (i > 0 && episode[i] == episode[i - 1]) {
      const double d_before = 1.0 - std::sin(q[i - 1]);
      tv_tau += std::abs(tau[i] - tau[i - 1]);
      tv_d += std::abs(d - d_before);
      net_d += d_before - d;  // telescopes to d_0 − d_N over an episode
    }
  }
  if (counts.empty()) throw UserError(path + " has no step");
  const std::size_t steps = counts.size();
  for (std::size_t k = 0; k < steps; ++k) {
    curves.position_error[k] /= counts[k];
    curves.energy_spent_j[k] /= counts[k];
    if (k + kFinalWindowSteps >= steps) {
      final_error_sum += curves.position_error[k];
      final_error_count += 1.0;
    }
  }
  curves.final_position_error = final_error_sum / final_error_count;
  curves.torque_variation_nm = tv_tau / static_cast<double>(episodes.size());
  curves.error_variation = tv_d / static_cast<double>(episodes.size());
  curves.error_excess_variation = (tv_d - net_d) / static_cast<double>(episodes.size());
  return curves;
}

double sum(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

double mean(const std::vector<double>& v) { return v.empty() ? 0.0 : sum(v) / static_cast<double>(v.size()); }

double final_mean(const std::vector<double>& curve) {
  const std::size_t window = std::max<std::size_t>(1, curve.size() / 10);
  return mean(std::vector<double>(curve.end() - static_cast<std::ptrdiff_t>(window), curve.end()));
}

double finite_max(const std::vector<double>& values) {
  double best = NAN;
  for (double v : values)
    if (std::isfinite(v)) best = std::isnan(best) ? v : std::max(best, v);
  return best;
}

}  // namespace etank::experiments
