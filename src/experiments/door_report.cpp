#include "experiments/door_report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "experiments/plot.hpp"
#include "experiments/rollout_files.hpp"
#include "runtime/platform.hpp"
#include "io/atomic_file.hpp"
#include "io/csv.hpp"

namespace etank::experiments {
namespace {

// The paper's notation (Table II) for the figure legend.
const char* paper_label(const DoorConditionSummary& c) {
  if (c.tank) return c.field ? "φ∞|e*,δ (field, tank at e*)" : "φ∞|e* (tank at e*)";
  return c.field ? "φ∞|∞,δ (field, no tank)" : "φ∞|∞ (no tank)";
}

std::vector<BandSeries> energy_bands(const DoorReportInput& input) {
  std::vector<BandSeries> bands;
  for (std::size_t c = 0; c < input.result.conditions.size(); ++c) {
    const auto& curves = *input.energy_curves[c];
    std::size_t steps = curves.front().size();
    for (const auto& curve : curves) steps = std::min(steps, curve.size());
    std::vector<double> x(steps);
    for (std::size_t k = 0; k < steps; ++k) x[k] = static_cast<double>(k + 1);
    bands.push_back(summarize_runs(paper_label(input.result.conditions[c]), x, curves, Band::min_max));
  }
  // A condition whose curve equals an earlier one's is drawn under it: say so in its legend entry (at e* the
  // nominal agent never depletes, so φ∞|e* is φ∞|∞ exactly).
  for (std::size_t c = 1; c < bands.size(); ++c) {
    for (std::size_t earlier = 0; earlier < c; ++earlier) {
      if (bands[c].mean == bands[earlier].mean && bands[c].low == bands[earlier].low &&
          bands[c].high == bands[earlier].high) {
        bands[c].label += " — identical to " + bands[earlier].label.substr(0, bands[earlier].label.find(' '));
        break;
      }
    }
  }
  return bands;
}

void write_energy_curves(const std::filesystem::path& path, const DoorReportInput& input,
                         const std::vector<BandSeries>& bands) {
  std::vector<std::string> columns = {"step"};
  for (const DoorConditionSummary& c : input.result.conditions) {
    for (const char* part : {"_mean", "_min", "_max"}) columns.push_back(c.name + part);
  }
  std::ostringstream text;
  io::CsvWriter csv(text, columns);
  for (std::size_t k = 0; k < bands.front().x.size(); ++k) {
    csv << static_cast<int>(bands.front().x[k]);
    for (const BandSeries& band : bands) {
      const std::size_t i = std::min(k, band.x.size() - 1);
      csv << band.mean[i] << band.low[i] << band.high[i];
    }
    csv.end_row();
  }
  io::write_file_atomic(path, text.str());
}

void write_episodes(const std::filesystem::path& dir, const RolloutResult& rollout) {
  std::filesystem::create_directories(dir);
  std::ostringstream text;
  write_episodes_csv(text, rollout);
  io::write_file_atomic(dir / "episodes.csv", text.str());
}

nlohmann::json condition_json(const DoorConditionSummary& c) {
  return {{"name", c.name},
          {"tank", c.tank},
          {"force_field", c.field},
          {"episodes", c.episodes},
          {"successes", c.successes},
          {"success_rate", static_cast<double>(c.successes) / c.episodes},
          {"mean_max_hinge_rad", c.mean_max_hinge_rad},
          {"mean_energy_spent_j", c.mean_energy_spent_j},
          {"max_energy_spent_j", c.max_energy_spent_j},
          {"depletions", c.depletions},
          {"mean_depletion_step", c.mean_depletion_step},
          {"max_passivity_residual_j", c.max_passivity_residual_j},
          {"passivity_violations", c.passivity_violations},
          {"mean_return", c.mean_return}};
}

nlohmann::json summary(const DoorReportInput& input) {
  const DoorStudyOptions& o = input.options;
  nlohmann::json conditions = nlohmann::json::array();
  for (const DoorConditionSummary& c : input.result.conditions) conditions.push_back(condition_json(c));
  return {{"arguments",
           {{"episodes", o.episodes},
            {"env", o.env},
            {"policy", o.policy},
            {"seed", o.seed},
            {"estimate_seed", o.seed + kEstimateSeedOffset},
            {"margin", o.margin},
            {"force_body", o.force.body},
            {"force_direction", o.force.direction},
            {"force_amplitude_n", o.force.amplitude_n},
            {"force_frequency_hz", o.force.frequency_hz},
            {"passivity_tolerance_j", o.passivity_tolerance_j}}},
          {"platform", runtime::describe_platform()},
          {"task_energy_j", input.result.task_energy_j},
          {"initial_energy_j", input.result.initial_energy_j},
          {"conditions", conditions},
          {"wall_s", input.result.wall_s}};
}

// The paper's notation uses '|', the markdown table separator.
std::string markdown_cell(const std::string& text) {
  std::string escaped;
  for (char ch : text) {
    if (ch == '|') escaped += '\\';
    escaped += ch;
  }
  return escaped;
}

std::string summary_markdown(const DoorReportInput& input) {
  const DoorStudyOptions& o = input.options;
  std::string md = "# DoorOpening: passivization in inference (Fig. 5)\n\n";
  md += fmt::format("Policy `{}` on `{}`; e* = **{:.3f} J** (max ê_N over {} nominal episodes without the tank, "
                    "seeds from {}); tank e0 = {:.3f} J (margin {}).\n",
                    o.policy, o.env, input.result.task_energy_j, o.episodes, o.seed + kEstimateSeedOffset,
                    input.result.initial_energy_j, o.margin);
  md += fmt::format("Force field δ: {:.1f} N · sin(2π · {} Hz · t) along ({}, {}, {}) on `{}`. {} episodes per "
                    "condition, seeds from {}. Wall time {:.1f} s.\n\n",
                    o.force.amplitude_n, o.force.frequency_hz, o.force.direction[0], o.force.direction[1],
                    o.force.direction[2], o.force.body, o.episodes, o.seed, input.result.wall_s);
  md += "| condition | tank | field | success | mean ê_N [J] | max ê_N [J] | depletions | mean depletion step | "
        "max residual [J] | steps with r > tol |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const DoorConditionSummary& c : input.result.conditions) {
    md += fmt::format("| {} | {} | {} | {}/{} | {:.3f} | {:.3f} | {} | {} | {:.2e} | {} |\n", markdown_cell(paper_label(c)),
                      c.tank ? "e*" : "off", c.field ? "yes" : "no", c.successes, c.episodes, c.mean_energy_spent_j,
                      c.max_energy_spent_j, c.depletions,
                      c.mean_depletion_step < 0 ? std::string("—") : fmt::format("{:.1f}", c.mean_depletion_step),
                      c.max_passivity_residual_j, c.passivity_violations);
  }
  md += "\nWithout the gate the tank still keeps the books from e0 = e*: there, 'depletions' counts the episodes "
        "whose energy exceeded e* (the step at which a tank at e* would have run dry).\n";
  md += fmt::format("\nSuccess: hinge > 0.3 rad at some step. Residual tolerance {} J: MuJoCo's soft contacts "
                    "store energy in penetration that E does not count, and release it in impacts (the limp arm "
                    "falling after depletion), so single steps can show small positive residuals.\n\n"
                    "![energy](fig5_energy.png)\n",
                    o.passivity_tolerance_j);
  return md;
}

}  // namespace

void write_door_report(const std::filesystem::path& dir, const DoorReportInput& input) {
  const std::vector<BandSeries> bands = energy_bands(input);
  write_energy_curves(dir / "energy_curves.csv", input, bands);
  PlotSpec plot;
  plot.title = fmt::format("DoorOpening: mean energy spent ({} episodes, bands min-max)", input.options.episodes);
  plot.x_label = fmt::format("step k ({:g} ms)", 1000.0 * input.result.control_dt_s);
  plot.y_label = "energy spent ê_k [J]";
  plot.series = bands;
  plot.integer_x = true;
  plot.reference_lines.push_back({fmt::format("e* = {:.2f} J (tank's initial energy)", input.result.initial_energy_j),
                                  input.result.initial_energy_j});
  render_band_plot(plot, dir / "fig5_energy.png");

  write_episodes(dir / "estimate", input.estimate);
  for (std::size_t c = 0; c < input.rollouts.size(); ++c) {
    write_episodes(dir / input.result.conditions[c].name, *input.rollouts[c]);
  }
  io::write_file_atomic(dir / "summary.json", summary(input).dump(2) + "\n");
  io::write_file_atomic(dir / "summary.md", summary_markdown(input));
}

}  // namespace etank::experiments
