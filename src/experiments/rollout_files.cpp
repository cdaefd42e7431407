#include "experiments/rollout_files.hpp"

#include "runtime/platform.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace etank::experiments {
namespace {

// energy_spent_<port> for each of the tank's named ports, right after the tank's own energy_spent.
void insert_port_columns(std::vector<std::string>& columns, const std::vector<std::string>& port_names) {
  const auto after = std::find(columns.begin(), columns.end(), "energy_spent") + 1;
  std::vector<std::string> port_columns;
  for (const std::string& port : port_names) port_columns.push_back("energy_spent_" + port);
  columns.insert(after, port_columns.begin(), port_columns.end());
}

std::vector<std::string> episode_columns(const RolloutResult& result) {
  std::vector<std::string> columns = {
      "episode",  "seed",           "steps",      "return",    "energy_spent",           "tank_final",
      "depleted", "depletion_step", "terminated", "truncated", "max_passivity_residual", "max_mech_energy"};
  insert_port_columns(columns, result.tank_port_names);
  for (const std::string& metric : result.metric_names) columns.push_back("mean_" + metric);
  return columns;
}

std::vector<std::string> step_columns(const core::EnvSpec& spec) {
  std::vector<std::string> columns = {
      "episode", "step",         "t",           "reward",    "delta_e",
      "tank",    "energy_spent", "mech_energy", "port_work", "passivity_residual"};
  insert_port_columns(columns, spec.tank_port_names);
  for (const char* prefix : {"q_", "qdot_", "tau_"}) {
    for (std::size_t joint = 0; joint < spec.joint_count; ++joint)
      columns.push_back(prefix + std::to_string(joint));
  }
  return columns;
}

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

void write_episodes_csv(std::ostream& out, const RolloutResult& result) {
  io::CsvWriter csv(out, episode_columns(result));
  for (const EpisodeRecord& e : result.episodes) {
    csv << e.episode << std::string_view(std::to_string(e.seed)) << e.steps << e.return_sum << e.energy_spent_j;
    for (double spent : e.port_energy_spent_j) csv << spent;
    csv << e.tank_final_j << e.depleted << e.depletion_step << e.terminated << e.truncated
        << e.max_passivity_residual_j << e.max_mech_energy_j;
    for (double mean : e.metric_means) csv << mean;
    csv.end_row();
  }
}

StepsCsvSink::StepsCsvSink(std::ostream& out, const core::EnvSpec& spec) : csv_(out, step_columns(spec)) {}

void StepsCsvSink::on_step(const StepRecord& record) {
  const core::StepInfo& info = *record.info;
  csv_ << record.episode << record.step << record.t_s << record.reward << info.delta_e_j << info.tank_level_j
       << info.energy_spent_j;
  for (double spent : info.tank_port_spent_j) csv_ << spent;
  csv_ << info.mech_energy_j << info.port_work_j << info.passivity_residual_j;
  for (std::span<const double> values : {info.q, info.qdot, info.tau}) {
    for (double value : values) csv_ << value;
  }
  csv_.end_row();
}

nlohmann::json summary_json(const RolloutResult& result, const nlohmann::json& arguments) {
  const RolloutSummary s = summarize(result);
  nlohmann::json metrics = nlohmann::json::object();
  for (std::size_t m = 0; m < result.metric_names.size(); ++m) {
    metrics["mean_" + result.metric_names[m]] = finite_or_null(s.metric_means[m]);
  }
  nlohmann::json summary = {
      {"arguments", arguments},
      {"episodes", s.episodes},
      {"mean_return", s.mean_return},
      {"max_return", s.max_return},
      {"min_return", s.min_return},
      {"mean_steps", s.mean_steps},
      {"task_energy_estimate_j", s.task_energy_j},
      {"mean_energy_spent_j", s.mean_energy_spent_j},
      {"depletions", s.depletions},
      {"terminations", s.terminations},
      {"truncations", s.truncations},
      {"max_passivity_residual_j", finite_or_null(s.max_passivity_residual_j)},
      {"metrics", metrics},
      {"platform", runtime::describe_platform()},
  };
  // Only with named ports, so that the paper's single tank writes the summary it always wrote.
  if (!result.tank_port_names.empty()) {
    nlohmann::json ports = nlohmann::json::object();
    for (std::size_t p = 0; p < result.tank_port_names.size(); ++p) {
      ports[result.tank_port_names[p]] = {{"mean_energy_spent_j", s.port_mean_energy_spent_j[p]},
                                          {"max_energy_spent_j", s.port_max_energy_spent_j[p]}};
    }
    summary["tank_ports"] = ports;
  }
  return summary;
}

}  // namespace etank::experiments
