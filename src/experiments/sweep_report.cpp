#include "experiments/sweep_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <system_error>

#include "experiments/pendulum_study.hpp"
#include "experiments/plot.hpp"
#include "experiments/run_metrics.hpp"
#include "experiments/study_files.hpp"
#include "experiments/sweep_study.hpp"
#include "io/atomic_file.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One agent at one setting, per seed.
struct Figures {
  std::vector<double> e0_j, final_return, task_energy_j, final_position_error, torque_variation_nm, depletions,
      training_energy_j;
};

void add_run(Figures& f, const fs::path& train_dir, const fs::path& eval_dir) {
  const TrainingCurves t = read_progress(train_dir);
  const InferenceCurves i = read_inference(eval_dir);
  f.final_return.push_back(final_mean(t.epoch_return));
  f.training_energy_j.push_back(sum(t.epoch_energy_j));
  f.depletions.push_back(sum(t.depletions));
  f.task_energy_j.push_back(i.task_energy_j);
  f.final_position_error.push_back(i.final_position_error);
  f.torque_variation_nm.push_back(i.torque_variation_nm);
}

Figures read_figures(const SweepOptions& o, const std::string& agent, const SweepPoint& point, double scale) {
  Figures f;
  const std::string scale_dir = scale > 0.0 ? scale_name(scale) : "";
  for (auto seed : o.seeds) {
    add_run(f, sweep_run_dir(o, "train", agent, point, scale_dir, seed), sweep_run_dir(o, "eval", agent, point, scale_dir, seed));
    if (scale > 0.0) {
      f.e0_j.push_back(scale *
                       read_recommended_initial_energy(sweep_run_dir(o, "task_energy", kAgentUnconstrained, point, "", seed)));
    }
  }
  return f;
}

json to_json(const Figures& f) {
  json j;
  const std::pair<const char*, const std::vector<double>*> fields[] = {
      {"e0_j", &f.e0_j},
      {"final_return", &f.final_return},
      {"task_energy_j", &f.task_energy_j},
      {"final_position_error", &f.final_position_error},
      {"torque_total_variation_nm", &f.torque_variation_nm},
      {"training_depletions", &f.depletions},
      {"training_energy_j", &f.training_energy_j}};
  for (const auto& [name, values] : fields) {
    if (values->empty()) continue;
    j[name] = mean(*values);
    j[std::string(name) + "_per_seed"] = *values;
  }
  return j;
}

std::string range(const std::vector<double>& v, const char* format) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return fmt::format(fmt::runtime(std::string(format) + " ({}–{})"), mean(v), fmt::format(fmt::runtime(format), *lo),
                     fmt::format(fmt::runtime(format), *hi));
}

std::string table_row(const std::string& point, const std::string& setting, const Figures& f) {
  return fmt::format("| {} | {} | {} | {} | {} | {} | {:.0f} | {:.0f} |\n", point, setting, range(f.final_return, "{:.0f}"),
                     range(f.task_energy_j, "{:.2f}"), range(f.final_position_error, "{:.3f}"),
                     range(f.torque_variation_nm, "{:.1f}"), mean(f.depletions), mean(f.training_energy_j));
}

BandSeries band(const std::string& label, const std::vector<double>& scales, const std::vector<Figures>& at_scale,
                std::vector<double> Figures::*field) {
  BandSeries s{label, scales, {}, {}, {}};
  for (const auto& f : at_scale) {
    const auto& v = f.*field;
    s.mean.push_back(mean(v));
    s.low.push_back(*std::min_element(v.begin(), v.end()));
    s.high.push_back(*std::max_element(v.begin(), v.end()));
  }
  return s;
}

}  // namespace

void write_sweep_report(const fs::path& study_dir) {
  const SweepOptions o = sweep_from_dir(study_dir);
  const auto points = sweep_points(o.grids);
  std::vector<double> scales = o.e0_scales;
  std::sort(scales.begin(), scales.end());
  json summary{{"profile", o.profile.name}, {"seeds", o.seeds}, {"e0_scales", scales}, {"points", json::array()}};
  std::string md = fmt::format("# Sweep ({} profile, seeds {})\n\n", o.profile.name, json(o.seeds).dump());
  md += "Mean over seeds (min–max). Return: mean epoch return over the last tenth of training. e*, d, torque "
        "variation: in inference with the tank off.\n\n";
  md += "| setting | agent | final return | e* [J] | final d | torque TV [N·m] | depletions | training energy [J] |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  PlotSpec returns{"Final training return against the energy budget — min–max over seeds", "e0 / e*(φ∞)",
                   "final return", false, {}, false, {}};
  PlotSpec energies{"Task energy e*(φ_e0) against the energy budget — min–max over seeds", "e0 / e*(φ∞)",
                    "e* [J]", false, {}, false, {}};
  for (const auto& point : points) {
    json entry{{"name", point.name}, {"assignments", point.assignments}};
    if (scales.empty()) {
      const Figures f = read_figures(o, kSweepAgentPlain, point, 0.0);
      entry["run"] = to_json(f);
      md += table_row(point.name, "run", f);
    } else {
      const Figures inf = read_figures(o, kAgentUnconstrained, point, 0.0);
      entry["phi_inf"] = to_json(inf);
      md += table_row(point.name, "φ∞", inf);
      std::vector<Figures> at_scale;
      json per_scale = json::array();
      for (double scale : scales) {
        at_scale.push_back(read_figures(o, kAgentExtendedTermination, point, scale));
        json j = to_json(at_scale.back());
        j["scale"] = scale;
        per_scale.push_back(j);
        md += table_row(point.name, fmt::format("φ_e0, e0 = {}·e*", scale), at_scale.back());
      }
      entry["phi_e0"] = per_scale;
      const std::string label = points.size() == 1 ? std::string("φ_e0") : "φ_e0 " + point.name;
      returns.series.push_back(band(label, scales, at_scale, &Figures::final_return));
      energies.series.push_back(band(label, scales, at_scale, &Figures::task_energy_j));
      returns.reference_lines.push_back({"φ∞ " + (points.size() == 1 ? std::string() : point.name), mean(inf.final_return)});
      energies.reference_lines.push_back({"e*(φ∞) " + (points.size() == 1 ? std::string() : point.name), mean(inf.task_energy_j)});
    }
    summary["points"].push_back(entry);
  }
  if (!scales.empty()) {
    std::error_code ignored;
    fs::create_directories(study_dir / "figures", ignored);
    render_band_plot(returns, study_dir / "figures" / "sweep_return_vs_e0.png");
    render_band_plot(energies, study_dir / "figures" / "sweep_task_energy_vs_e0.png");
    md += "\n![return against e0](figures/sweep_return_vs_e0.png)\n![e* against e0](figures/sweep_task_energy_vs_e0.png)\n";
  }
  io::write_file_atomic(study_dir / "summary.json", summary.dump(2) + "\n");
  io::write_file_atomic(study_dir / "summary.md", md);
}

}  // namespace etank::experiments
