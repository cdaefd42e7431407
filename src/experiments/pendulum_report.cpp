#include "experiments/pendulum_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <fstream>
#include <nlohmann/json.hpp>

#include "experiments/plot.hpp"
#include "io/atomic_file.hpp"
#include "runtime/platform.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

double read_recommended_initial_energy(const fs::path& task_energy_dir) {
  const fs::path path = task_energy_dir / "task_energy.json";
  std::ifstream in(path);
  if (!in) throw UserError("cannot read " + path.string() + " (did the task-energy stage run?)");
  try {
    const json j = json::parse(in);
    return j.at("recommended_initial_energy_j").get<double>();
  } catch (const json::exception& e) {
    throw UserError(path.string() + ": " + e.what());
  }
}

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

struct TrainingCurves {
  std::vector<double> epoch, epoch_return, episode_return, energy_j, depletions;
};

TrainingCurves read_progress(const fs::path& run) {
  const std::string path = (run / "progress.csv").string();
  const auto table = io::read_csv(path);
  if (table.rows.empty()) throw UserError(path + " has no epoch");
  return {column(table, "epoch", path), column(table, "epoch_return", path),
          column(table, "mean_episode_return", path), column(table, "epoch_energy_spent", path),
          column(table, "depletions", path)};
}

// Per-step curves of one evaluation, averaged over its episodes, plus per-episode statistics.
struct InferenceCurves {
  std::vector<double> position_error, energy_spent_j;
  double task_energy_j = 0.0;
  double final_position_error = 0.0, torque_variation_nm = 0.0, error_variation = 0.0;
};

InferenceCurves read_inference(const fs::path& run) {
  const std::string path = (run / "steps.csv").string();
  const auto table = io::read_csv(path);
  const auto episode = column(table, "episode", path), step = column(table, "step", path);
  const auto q = column(table, "q_0", path), tau = column(table, "tau_0", path);
  const auto spent = column(table, "energy_spent", path);
  InferenceCurves curves;
  std::vector<double> counts;
  double final_error_sum = 0.0, final_error_count = 0.0, tv_tau = 0.0, tv_d = 0.0;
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
      tv_tau += std::abs(tau[i] - tau[i - 1]);
      tv_d += std::abs(d - (1.0 - std::sin(q[i - 1])));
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
  return curves;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

std::vector<double> indices(std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<double>(i);
  return x;
}

std::string agent_label(const std::string& agent) {
  if (agent == kAgentUnconstrained) return "φ_∞";
  if (agent == kAgentExtendedTermination) return "φ_{e0} (Extended Termination)";
  return "φ_{e0} (Extended State)";
}

struct AgentRuns {
  std::vector<TrainingCurves> training;
  std::vector<InferenceCurves> inference;
};

void plot_figures(const PendulumStudyOptions& o, const std::map<std::string, AgentRuns>& runs) {
  const fs::path figures = o.out_dir / "figures";
  fs::create_directories(figures);
  struct Figure {
    std::string file, title, x_label, y_label;
    bool log_y;
    std::function<std::vector<double>(const AgentRuns&, std::size_t)> curve;
    bool training;
  };
  const std::vector<Figure> specs = {
      {"fig6a_training_return.png", "Return per epoch (training)", "epoch", "return per epoch", false,
       [](const AgentRuns& r, std::size_t s) { return r.training[s].epoch_return; }, true},
      {"fig6b_training_energy.png", "Energy spent per epoch (training)", "epoch", "energy [J]", true,
       [](const AgentRuns& r, std::size_t s) { return r.training[s].energy_j; }, true},
      {"fig6c_inference_position_error.png", "Position error d_k = 1 − sin β_k (inference)", "step", "d_k", false,
       [](const AgentRuns& r, std::size_t s) { return r.inference[s].position_error; }, false},
      {"fig6d_inference_energy.png", "Energy spent ê_k (inference)", "step", "ê_k [J]", false,
       [](const AgentRuns& r, std::size_t s) { return r.inference[s].energy_spent_j; }, false},
      {"training_episode_return.png", "Mean episode return per epoch (training)", "epoch", "return per episode",
       false, [](const AgentRuns& r, std::size_t s) { return r.training[s].episode_return; }, true},
  };
  for (const auto& figure : specs) {
    PlotSpec plot{figure.title + fmt::format(" — {} profile, {} seed(s), band: min–max over seeds", o.profile.name,
                                             o.seeds.size()),
                  figure.x_label, figure.y_label, figure.log_y, {}};
    for (const auto& agent : o.agents) {
      const AgentRuns& r = runs.at(agent);
      std::vector<std::vector<double>> curves;
      for (std::size_t s = 0; s < o.seeds.size(); ++s) curves.push_back(figure.curve(r, s));
      std::vector<double> x = figure.training ? r.training[0].epoch : indices(curves[0].size());
      if (figure.log_y) {
        for (auto& c : curves) {
          for (double& v : c) v = std::max(v, 1e-6);  // a log axis cannot show zero energy
        }
      }
      plot.series.push_back(summarize_runs(agent_label(agent), x, curves, Band::min_max));
    }
    render_band_plot(plot, figures / figure.file);
  }
}

AgentSummary summarize(const AgentRuns& r) {
  AgentSummary s;
  std::vector<double> final_return, final_episode, energy, depletions, error, tv_tau, tv_d;
  for (const auto& t : r.training) {
    final_return.push_back(t.epoch_return.back());
    final_episode.push_back(t.episode_return.back());
    double total = 0.0, count = 0.0;
    for (double e : t.energy_j) total += e;
    for (double d : t.depletions) count += d;
    energy.push_back(total);
    depletions.push_back(count);
  }
  for (const auto& i : r.inference) {
    s.task_energy_j.push_back(i.task_energy_j);
    error.push_back(i.final_position_error);
    tv_tau.push_back(i.torque_variation_nm);
    tv_d.push_back(i.error_variation);
  }
  s.final_epoch_return = mean(final_return);
  s.final_episode_return = mean(final_episode);
  s.training_energy_j = mean(energy);
  s.training_depletions = mean(depletions);
  s.final_position_error = mean(error);
  s.torque_total_variation_nm = mean(tv_tau);
  s.position_error_total_variation = mean(tv_d);
  return s;
}

json to_json(const AgentSummary& s) {
  return {{"final_epoch_return", s.final_epoch_return},
          {"final_episode_return", s.final_episode_return},
          {"training_energy_j", s.training_energy_j},
          {"training_depletions", s.training_depletions},
          {"task_energy_j_per_seed", s.task_energy_j},
          {"final_position_error", s.final_position_error},
          {"torque_total_variation_nm", s.torque_total_variation_nm},
          {"position_error_total_variation", s.position_error_total_variation}};
}

std::string markdown(const PendulumStudyOptions& o, const std::map<std::string, AgentSummary>& a,
                     const json& claims) {
  std::string md = fmt::format("# Pendulum study ({} profile, seeds {})\n\n", o.profile.name,
                               nlohmann::json(o.seeds).dump());
  md += "| agent | final epoch return | final episode return | training energy [J] | training depletions | "
        "e* mean [J] | final d | TV(τ) [N·m] | TV(d) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& agent : o.agents) {
    const auto& s = a.at(agent);
    md += fmt::format("| {} | {:.1f} | {:.1f} | {:.2f} | {:.1f} | {:.3f} | {:.4f} | {:.2f} | {:.3f} |\n", agent,
                      s.final_epoch_return, s.final_episode_return, s.training_energy_j, s.training_depletions,
                      mean(s.task_energy_j), s.final_position_error, s.torque_total_variation_nm,
                      s.position_error_total_variation);
  }
  md += fmt::format(
      "\n- return ratio φ_e0/φ∞ (final epoch): {:.3f}\n- training energy ratio φ∞/φ_e0: {:.2f}\n"
      "- task energy ratio e*(φ_e0)/e*(φ∞) per seed: {}\n",
      claims["return_ratio"].get<double>(), claims["training_energy_ratio"].get<double>(),
      claims["task_energy_ratio_per_seed"].dump());
  md += "\nFigures: figures/fig6a_training_return.png, fig6b_training_energy.png, "
        "fig6c_inference_position_error.png, fig6d_inference_energy.png, training_episode_return.png\n";
  return md;
}

}  // namespace

std::map<std::string, AgentSummary> write_pendulum_report(const PendulumStudyOptions& o) {
  std::map<std::string, AgentRuns> runs;
  for (const auto& agent : o.agents) {
    for (auto seed : o.seeds) {
      runs[agent].training.push_back(read_progress(o.out_dir / "train" / agent / fmt::format("seed_{}", seed)));
      runs[agent].inference.push_back(read_inference(o.out_dir / "eval" / agent / fmt::format("seed_{}", seed)));
    }
  }
  plot_figures(o, runs);
  std::map<std::string, AgentSummary> summaries;
  json agents;
  for (const auto& agent : o.agents) {
    summaries[agent] = summarize(runs[agent]);
    agents[agent] = to_json(summaries[agent]);
  }
  const auto& inf = summaries.at(kAgentUnconstrained);
  const auto& e0 = summaries.at(kAgentExtendedTermination);
  std::vector<double> task_ratio;
  for (std::size_t s = 0; s < o.seeds.size(); ++s) task_ratio.push_back(e0.task_energy_j[s] / inf.task_energy_j[s]);
  std::vector<double> e0_used;
  for (auto seed : o.seeds) {
    e0_used.push_back(read_recommended_initial_energy(o.out_dir / "task_energy" / kAgentUnconstrained /
                                                      fmt::format("seed_{}", seed)));
  }
  const json claims = {{"return_ratio", e0.final_epoch_return / inf.final_epoch_return},
                       {"training_energy_ratio", inf.training_energy_j / e0.training_energy_j},
                       {"task_energy_ratio_per_seed", task_ratio},
                       {"training_e0_j_per_seed", e0_used}};
  const json summary = {{"profile", o.profile.name}, {"seeds", o.seeds},         {"agents", agents},
                       {"claims", claims},         {"platform", runtime::describe_platform()}};
  io::write_file_atomic(o.out_dir / "summary.json", summary.dump(2) + "\n");
  io::write_file_atomic(o.out_dir / "summary.md", markdown(o, summaries, claims));
  return summaries;
}

}  // namespace etank::experiments
