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
#include "experiments/run_metrics.hpp"
#include "experiments/study_files.hpp"
#include "io/atomic_file.hpp"
#include "runtime/platform.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kPaperEpisodeSteps = 2500;  // the return level R1 quotes ("almost 2500")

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

AgentSummary summarize(const AgentRuns& r) {
  AgentSummary s;
  AgentFigures& f = s.figures;
  for (const auto& t : r.training) {
    f.final_return.push_back(final_mean(t.epoch_return));
    f.peak_episode_energy_j.push_back(finite_max(t.episode_energy_j));
    f.training_energy_j.push_back(sum(t.epoch_energy_j));
    s.training_depletions.push_back(sum(t.depletions));
    s.best_eval_return.push_back(finite_max(t.eval_return));
  }
  for (const auto& i : r.inference) {
    f.task_energy_j.push_back(i.task_energy_j);
    f.final_position_error.push_back(i.final_position_error);
    f.torque_total_variation_nm.push_back(i.torque_variation_nm);
    f.position_error_excess_variation.push_back(i.error_excess_variation);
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
          {"position_error_total_variation", mean(s.position_error_total_variation)},
          {"position_error_excess_variation_per_seed", f.position_error_excess_variation}};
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
