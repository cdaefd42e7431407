#include "experiments/pendulum_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <fstream>
#include <nlohmann/json.hpp>

#include "experiments/pendulum_claims.hpp"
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
constexpr int kPaperEpisodeSteps = 2500;  // the return level R1 quotes ("almost 2500")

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
  std::vector<double> epoch, epoch_return, episode_return, epoch_energy_j, episode_energy_j, depletions, eval_return;
};

TrainingCurves read_progress(const fs::path& run) {
  const std::string path = (run / "progress.csv").string();
  const auto table = io::read_csv(path);
  if (table.rows.empty()) throw UserError(path + " has no epoch");
  return {column(table, "epoch", path),          column(table, "epoch_return", path),
          column(table, "mean_episode_return", path), column(table, "epoch_energy_spent", path),
          column(table, "mean_episode_energy", path), column(table, "depletions", path),
          column(table, "eval_return", path)};
}

// The BLAS kernels a training run ran on (one per session: a run may be resumed on another machine).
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
      {"fig6a_training_return.png", "Return per epoch (one 2500-step training episode unless the tank ends it)",
       "epoch", "return per epoch", false,
       [](const AgentRuns& r, std::size_t s) { return r.training[s].epoch_return; }, true},
      {"fig6b_training_energy.png", "Energy spent per training episode (ê at the episode's end)", "epoch",
       "ê_N [J]", true, [](const AgentRuns& r, std::size_t s) { return r.training[s].episode_energy_j; }, true},
      {"fig6c_inference_position_error.png", "Position error d_k = 1 − sin β_k (inference)", "step (20 ms)", "d_k",
       false, [](const AgentRuns& r, std::size_t s) { return r.inference[s].position_error; }, false},
      {"fig6d_inference_energy.png", "Energy spent ê_k (inference)", "step (20 ms)", "ê_k [J]", false,
       [](const AgentRuns& r, std::size_t s) { return r.inference[s].energy_spent_j; }, false},
      {"training_epoch_energy.png", "Energy spent per epoch (training)", "epoch", "energy [J]", true,
       [](const AgentRuns& r, std::size_t s) { return r.training[s].epoch_energy_j; }, true},
      {"training_episode_return.png", "Mean episode return per epoch (training)", "epoch", "return per episode",
       false, [](const AgentRuns& r, std::size_t s) { return r.training[s].episode_return; }, true},
  };
  for (const auto& figure : specs) {
    PlotSpec plot{figure.title + fmt::format(" — {} profile, {} seed(s), band: min–max over seeds", o.profile.name,
                                             o.seeds.size()),
                  figure.x_label, figure.y_label, figure.log_y, {}};
    plot.integer_x = true;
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
  // Fig. 6a seed by seed: the band hides how differently seeds converge.
  PlotSpec per_seed{fmt::format("Return per epoch, every seed — {} profile", o.profile.name), "epoch", "return per epoch",
                    false, {}};
  per_seed.integer_x = true;
  for (const auto& agent : o.agents) {
    const AgentRuns& r = runs.at(agent);
    for (std::size_t s = 0; s < o.seeds.size(); ++s) {
      const auto& t = r.training[s];
      per_seed.series.push_back({fmt::format("{} seed {}", agent_label(agent), o.seeds[s]), t.epoch, t.epoch_return,
                                 t.epoch_return, t.epoch_return});
    }
  }
  render_band_plot(per_seed, figures / "fig6a_training_return_per_seed.png");
}

// The mean of the last tenth of a curve (at least its last point): a converged value, not one noisy epoch.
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

AgentSummary summarize(const AgentRuns& r) {
  AgentSummary s;
  AgentFigures& f = s.figures;
  for (const auto& t : r.training) {
    f.final_return.push_back(final_mean(t.epoch_return));
    f.peak_episode_energy_j.push_back(finite_max(t.episode_energy_j));
    double total = 0.0, count = 0.0;
    for (double e : t.epoch_energy_j) total += e;
    for (double d : t.depletions) count += d;
    f.training_energy_j.push_back(total);
    s.training_depletions.push_back(count);
    s.best_eval_return.push_back(finite_max(t.eval_return));
  }
  for (const auto& i : r.inference) {
    f.task_energy_j.push_back(i.task_energy_j);
    f.final_position_error.push_back(i.final_position_error);
    f.torque_total_variation_nm.push_back(i.torque_variation_nm);
    s.position_error_total_variation.push_back(i.error_variation);
  }
  return s;
}

json to_json(const AgentSummary& s) {
  const AgentFigures& f = s.figures;
  return {{"final_return", mean(f.final_return)},
          {"final_return_per_seed", f.final_return},
          {"best_eval_return_per_seed", s.best_eval_return},
          {"training_energy_j", mean(f.training_energy_j)},
          {"training_energy_j_per_seed", f.training_energy_j},
          {"peak_episode_energy_j_per_seed", f.peak_episode_energy_j},
          {"training_depletions_per_seed", s.training_depletions},
          {"task_energy_j", mean(f.task_energy_j)},
          {"task_energy_j_per_seed", f.task_energy_j},
          {"final_position_error", mean(f.final_position_error)},
          {"final_position_error_per_seed", f.final_position_error},
          {"torque_total_variation_nm", mean(f.torque_total_variation_nm)},
          {"torque_total_variation_nm_per_seed", f.torque_total_variation_nm},
          {"position_error_total_variation", mean(s.position_error_total_variation)}};
}

std::string markdown(const PendulumStudyOptions& o, const std::map<std::string, AgentSummary>& a,
                     const std::vector<Claim>& claims) {
  std::string md = fmt::format("# Pendulum study ({} profile, seeds {})\n\n", o.profile.name,
                               nlohmann::json(o.seeds).dump());
  if (!o.profile.overrides.empty()) {
    md += "Training config: " + o.config_path.filename().string() + " with `--set` ";
    for (const auto& override_text : o.profile.overrides) md += "`" + override_text + "` ";
    md += "\n\n";
  }
  md += "| agent | final return (last tenth) | best evaluation | training energy [J] | peak ê per training "
        "episode [J] | training depletions | e* [J] | final d | TV(τ) [N·m] | TV(d) |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& agent : o.agents) {
    const AgentSummary& s = a.at(agent);
    const AgentFigures& f = s.figures;
    md += fmt::format("| {} | {:.1f} | {:.1f} | {:.1f} | {:.2f} | {:.1f} | {:.3f} | {:.4f} | {:.2f} | {:.3f} |\n", agent,
                      mean(f.final_return), mean(s.best_eval_return), mean(f.training_energy_j),
                      mean(f.peak_episode_energy_j), mean(s.training_depletions), mean(f.task_energy_j),
                      mean(f.final_position_error), mean(f.torque_total_variation_nm),
                      mean(s.position_error_total_variation));
  }
  md += "\n## The paper's claims\n\n" + claims_markdown(claims);
  md += "\nFigures: figures/fig6a_training_return.png (per seed: fig6a_training_return_per_seed.png), "
        "fig6b_training_energy.png, fig6c_inference_position_error.png, fig6d_inference_energy.png, "
        "training_epoch_energy.png, training_episode_return.png\n";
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
  const AgentFigures& inf = summaries.at(kAgentUnconstrained).figures;
  const AgentFigures& e0 = summaries.at(kAgentExtendedTermination).figures;
  std::vector<double> e0_used;
  json kernels = json::object();
  for (auto seed : o.seeds) {
    e0_used.push_back(read_recommended_initial_energy(o.out_dir / "task_energy" / kAgentUnconstrained /
                                                      fmt::format("seed_{}", seed)));
    for (const auto& agent : o.agents) {
      const fs::path run = o.out_dir / "train" / agent / fmt::format("seed_{}", seed);
      kernels[agent][fmt::format("seed_{}", seed)] = training_kernels(run);
    }
  }
  const std::vector<Claim> claims = pendulum_claims(inf, e0, kPaperEpisodeSteps);
  const json ratios = {{"final_return_e0_over_inf", mean(e0.final_return) / mean(inf.final_return)},
                       {"training_energy_inf_over_e0", mean(inf.training_energy_j) / mean(e0.training_energy_j)},
                       {"peak_episode_energy_inf_over_e0", mean(inf.peak_episode_energy_j) / mean(e0.peak_episode_energy_j)}};
  const json summary = {{"profile", o.profile.name},
                        {"overrides", o.profile.overrides},
                        {"seeds", o.seeds},
                        {"agents", agents},
                        {"claims", to_json(claims)},
                        {"ratios", ratios},
                        {"training_e0_j_per_seed", e0_used},
                        {"training_blas_kernels", kernels},
                        {"platform", runtime::describe_platform()}};
  io::write_file_atomic(o.out_dir / "summary.json", summary.dump(2) + "\n");
  io::write_file_atomic(o.out_dir / "summary.md", markdown(o, summaries, claims));
  return summaries;
}

}  // namespace etank::experiments
