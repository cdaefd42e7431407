#include "experiments/budget_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "experiments/plot.hpp"
#include "experiments/run_metrics.hpp"
#include "experiments/study_files.hpp"
#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"
#include "runtime/platform.hpp"
#include "tank/energy_window.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kBoundTolerance = 1e-9;  // relative: the tank's books are exact, the window sums are not

struct RunFigures {
  std::string agent, setting;
  double scale = NAN;
  std::uint64_t seed = 0;
  double speed_m_s = NAN, outflow_power_w = NAN, joint_power_w = NAN, eval_return = NAN;
  double inference_window_j = NAN, training_window_j = NAN;
  double largest_step_outflow_j = NAN;  // the largest Δe of one agent step in inference [J]
  double p_in_w = NAN, e_max_j = NAN, lambda_per_w = NAN;  // φ_P: its budget; φ_λ: its penalty
  int depletions = 0;
  // The bound a tank refilled at P (e_max = capacity × P) puts on W seconds: φ_P's own, or for φ∞ and φ_λ the
  // bound of a tank refilled at the run's own mean power — the budget that would have allowed its mean.
  double bound_j = NAN;
};

json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw UserError("cannot read " + path.string());
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw UserError(path.string() + " is not JSON: " + e.what());
  }
}

double number_at(const json& j, const char* key, const fs::path& where) {
  if (!j.contains(key) || !j.at(key).is_number()) throw UserError(where.string() + " has no number '" + key + "'");
  return j.at(key).get<double>();
}

struct InferenceWindow {
  double max_window_j = 0.0, largest_step_j = 0.0, control_dt_s = 0.0;
};

// The largest outflow over window_s seconds of any episode of an evaluation, its largest single step's, and
// its control period.
InferenceWindow inference_window(const fs::path& eval_dir, double window_s) {
  const std::string path = (eval_dir / "steps.csv").string();
  const io::CsvTable table = io::read_csv(path);
  if (table.rows.empty()) throw UserError(path + " has no step");
  const std::size_t episode = table.column("episode"), step = table.column("step"), t = table.column("t"),
                    delta_e = table.column("delta_e");
  const double dt_s = std::stod(table.rows[0][t]) / (std::stod(table.rows[0][step]) + 1.0);
  tank::EnergyWindow window(static_cast<std::size_t>(std::max(1.0, std::round(window_s / dt_s))));
  double largest_step_j = 0.0;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    if (i > 0 && table.rows[i][episode] != table.rows[i - 1][episode]) window.reset();
    const double step_j = std::stod(table.rows[i][delta_e]);
    window.add(step_j);
    largest_step_j = std::max(largest_step_j, step_j);
  }
  return {window.max_j(), largest_step_j, dt_s};
}

double training_window(const fs::path& train_dir) {
  const std::string path = (train_dir / "progress.csv").string();
  const io::CsvTable table = io::read_csv(path);
  const std::size_t column = table.column("max_window_energy");
  std::vector<double> values;
  for (const auto& row : table.rows) values.push_back(std::stod(row[column]));
  return finite_max(values);
}

RunFigures run_figures(const BudgetStudyOptions& o, const std::string& agent, double scale, std::uint64_t seed,
                       const MeasuredGait& unconstrained) {
  RunFigures r;
  r.agent = agent;
  r.setting = std::isnan(scale) ? "" : budget_setting_name(scale);
  r.scale = scale;
  r.seed = seed;
  const fs::path eval_dir = budget_run_dir(o, "eval", agent, r.setting, seed);
  const json summary = read_json(eval_dir / "summary.json");
  const InferenceWindow inference = inference_window(eval_dir, o.profile.window_s);
  const double dt_s = inference.control_dt_s;
  r.inference_window_j = inference.max_window_j;
  r.largest_step_outflow_j = inference.largest_step_j;
  r.training_window_j = training_window(budget_run_dir(o, "train", agent, r.setting, seed));
  r.eval_return = number_at(summary, "mean_return", eval_dir / "summary.json");
  r.outflow_power_w = number_at(summary, "mean_energy_spent_j", eval_dir / "summary.json") /
                      (number_at(summary, "mean_steps", eval_dir / "summary.json") * dt_s);
  const json metrics = summary.value("metrics", json::object());
  r.speed_m_s = number_at(metrics, "mean_forward_velocity_m_s", eval_dir / "summary.json");
  r.joint_power_w = number_at(metrics, "mean_positive_power_w", eval_dir / "summary.json");
  r.depletions = summary.value("depletions", 0);
  const double refill_w = agent == kBudgetAgentTank ? scale * unconstrained.mean_outflow_power_w : r.outflow_power_w;
  if (agent == kBudgetAgentTank) {
    r.p_in_w = refill_w;
    r.e_max_j = o.profile.capacity_s * refill_w;
  }
  if (agent == kBudgetAgentPenalty)
    r.lambda_per_w = scale / unconstrained.mean_outflow_power_w;
  r.bound_j = refill_w * (o.profile.capacity_s + o.profile.window_s);
  return r;
}

bool keeps_bound(double window_j, double bound_j) { return window_j <= bound_j * (1.0 + kBoundTolerance); }

json to_json(const RunFigures& r) {
  auto number = [](double v) { return std::isnan(v) ? json(nullptr) : json(v); };
  return {{"agent", r.agent},
          {"setting", r.setting},
          {"scale", number(r.scale)},
          {"seed", r.seed},
          {"speed_m_s", r.speed_m_s},
          {"outflow_power_w", r.outflow_power_w},
          {"joint_positive_power_w", r.joint_power_w},
          {"eval_return", r.eval_return},
          {"inference_max_window_energy_j", r.inference_window_j},
          {"training_max_window_energy_j", number(r.training_window_j)},
          {"bound_j", r.bound_j},
          {"inference_excess_over_bound_j", std::max(0.0, r.inference_window_j - r.bound_j)},
          {"inference_largest_step_outflow_j", r.largest_step_outflow_j},
          {"keeps_bound_in_inference", keeps_bound(r.inference_window_j, r.bound_j)},
          {"keeps_bound_in_training", keeps_bound(r.training_window_j, r.bound_j)},
          {"p_in_w", number(r.p_in_w)},
          {"e_max_j", number(r.e_max_j)},
          {"lambda_per_w", number(r.lambda_per_w)},
          {"inference_depletions", r.depletions}};
}

struct SettingMean {
  std::string agent;
  double scale = NAN;
  double power_w = 0.0, speed_m_s = 0.0, speed_low = INFINITY, speed_high = -INFINITY;
  int seeds = 0;
};

// Mean over seeds of each setting, in the order of the profile's scales.
std::vector<SettingMean> setting_means(const std::vector<RunFigures>& runs, const std::string& agent) {
  std::vector<SettingMean> means;
  for (const auto& r : runs) {
    if (r.agent != agent) continue;
    auto it = std::find_if(means.begin(), means.end(),
                           [&](const SettingMean& m) { return m.scale == r.scale || (std::isnan(m.scale) && std::isnan(r.scale)); });
    if (it == means.end()) it = means.insert(means.end(), SettingMean{agent, r.scale});
    it->power_w += r.outflow_power_w;
    it->speed_m_s += r.speed_m_s;
    it->speed_low = std::min(it->speed_low, r.speed_m_s);
    it->speed_high = std::max(it->speed_high, r.speed_m_s);
    it->seeds += 1;
  }
  for (auto& m : means) {
    m.power_w /= m.seeds;
    m.speed_m_s /= m.seeds;
  }
  std::sort(means.begin(), means.end(), [](const SettingMean& a, const SettingMean& b) { return a.power_w < b.power_w; });
  return means;
}

BandSeries as_series(const std::string& label, const std::vector<SettingMean>& means) {
  BandSeries s{label, {}, {}, {}, {}};
  for (const auto& m : means) {
    s.x.push_back(m.power_w);
    s.mean.push_back(m.speed_m_s);
    s.low.push_back(m.speed_low);
    s.high.push_back(m.speed_high);
  }
  return s;
}

// φ_P's mean speed at mean power p, linear between its settings; none outside the powers they span.
std::optional<double> tank_speed_at(const std::vector<SettingMean>& tank, double p) {
  for (std::size_t i = 1; i < tank.size(); ++i) {
    const auto &a = tank[i - 1], &b = tank[i];
    if (p >= a.power_w && p <= b.power_w && b.power_w > a.power_w)
      return a.speed_m_s + (b.speed_m_s - a.speed_m_s) * (p - a.power_w) / (b.power_w - a.power_w);
  }
  return std::nullopt;
}

void plot_figures(const BudgetStudyOptions& o, const std::vector<RunFigures>& runs) {
  const fs::path figures = o.out_dir / "figures";
  fs::create_directories(figures);
  PlotSpec tradeoff{fmt::format("Forward speed against mean outflow power — {} profile, {} seed(s), band: min–max "
                                "over seeds", o.profile.name, o.seeds.size()),
                    "mean outflow power [W]", "forward speed [m/s]", false, {}};
  tradeoff.markers = true;
  tradeoff.series.push_back(as_series("φ_∞ (no budget)", setting_means(runs, kBudgetAgentUnconstrained)));
  tradeoff.series.push_back(as_series("φ_P (recharging tank, P_{in} = scale·P_∞)", setting_means(runs, kBudgetAgentTank)));
  tradeoff.series.push_back(as_series("φ_λ (reward − λ·power)", setting_means(runs, kBudgetAgentPenalty)));
  render_band_plot(tradeoff, figures / "speed_vs_power.png");

  // x: the refill power whose bound applies (φ_P: P_in; the others: their own mean power); y: energy.
  PlotSpec window{fmt::format("Largest energy out over W = {} s against the bound e_{{max}} + P·W (line), e_{{max}} = {} s·P",
                              o.profile.window_s, o.profile.capacity_s),
                  "refill power P [W] (φ_P: P_{in}; φ_∞, φ_λ: their mean power)", "energy over W [J]", true, {}};
  window.markers = true;
  auto points = [&](const std::string& agent, bool training, const std::string& label) {
    std::vector<RunFigures> mine;
    for (const auto& r : runs)
      if (r.agent == agent) mine.push_back(r);
    std::sort(mine.begin(), mine.end(), [](const RunFigures& a, const RunFigures& b) {
      return a.bound_j < b.bound_j;
    });
    BandSeries s{label, {}, {}, {}, {}};
    for (const auto& r : mine) {
      const double y = training ? r.training_window_j : r.inference_window_j;
      if (std::isnan(y)) continue;
      s.x.push_back(r.bound_j / (o.profile.capacity_s + o.profile.window_s));
      s.mean.push_back(y);
      s.low.push_back(y);
      s.high.push_back(y);
    }
    if (!s.x.empty()) window.series.push_back(s);
  };
  points(kBudgetAgentTank, false, "φ_P inference");
  points(kBudgetAgentTank, true, "φ_P training");
  points(kBudgetAgentPenalty, false, "φ_λ inference");
  points(kBudgetAgentPenalty, true, "φ_λ training");
  points(kBudgetAgentUnconstrained, false, "φ_∞ inference");
  double p_max = 0.0;
  for (const auto& s : window.series) p_max = std::max(p_max, *std::max_element(s.x.begin(), s.x.end()));
  const double slope = o.profile.capacity_s + o.profile.window_s;
  // The bound is a line through the origin: drawn from a tenth of the smallest power (a log axis has no 0).
  double p_min = p_max;
  for (const auto& s : window.series) p_min = std::min(p_min, *std::min_element(s.x.begin(), s.x.end()));
  const std::vector<double> xs{0.1 * p_min, p_max}, bound{slope * 0.1 * p_min, slope * p_max};
  window.series.push_back({"bound e_{max} + P·W", xs, bound, bound, bound});
  render_band_plot(window, figures / "window_energy.png");
}

std::string verdicts_markdown(const std::vector<RunFigures>& runs, const MeasuredGait& unconstrained_mean) {
  auto count = [&](const std::string& agent, bool training) {
    int kept = 0, total = 0;
    for (const auto& r : runs) {
      if (r.agent != agent) continue;
      const double y = training ? r.training_window_j : r.inference_window_j;
      if (std::isnan(y)) continue;
      total += 1;
      kept += keeps_bound(y, r.bound_j) ? 1 : 0;
    }
    return fmt::format("{} of {}", kept, total);
  };
  double largest_excess_j = 0.0, its_step_j = 0.0;
  for (const auto& r : runs) {
    if (r.agent == kBudgetAgentTank && r.inference_window_j - r.bound_j > largest_excess_j) {
      largest_excess_j = r.inference_window_j - r.bound_j;
      its_step_j = r.largest_step_outflow_j;
    }
  }
  std::string md = "## Verdicts\n\n";
  md += fmt::format("- **Who keeps the bound** (largest energy out over W ≤ e_max + P·W): φ_P {} runs in inference, "
                    "{} in training, with its own P_in. φ_λ {} in inference, {} in training, and φ∞ {} in "
                    "inference, against the bound of a tank refilled at their own mean power.\n",
                    count(kBudgetAgentTank, false), count(kBudgetAgentTank, true), count(kBudgetAgentPenalty, false),
                    count(kBudgetAgentPenalty, true), count(kBudgetAgentUnconstrained, false));
  if (largest_excess_j > 0.0)
    md += fmt::format("  φ_P's largest excess in inference: {:.2f} J, against a largest one-step outflow of {:.2f} J "
                      "in that run — the gate's overshoot in the physics step where the level crosses ε (README, the "
                      "recharging tank), which recurs with a charger: the tank's guarantee is e_max + P_in·W plus one "
                      "physics step's outflow.\n",
                      largest_excess_j, its_step_j);
  const auto tank = setting_means(runs, kBudgetAgentTank), penalty = setting_means(runs, kBudgetAgentPenalty);
  md += "- **Who runs faster at equal mean power** (φ_P's speed interpolated between its settings):";
  bool any = false;
  for (const auto& m : penalty) {
    const auto tank_speed = tank_speed_at(tank, m.power_w);
    if (!tank_speed) continue;
    any = true;
    md += fmt::format(" at {:.1f} W φ_λ (scale {}) {:.2f} m/s, φ_P {:.2f} m/s;", m.power_w, m.scale, m.speed_m_s,
                      *tank_speed);
  }
  md += any ? "\n" : " no φ_λ setting's mean power falls inside the range φ_P's settings span: not comparable here.\n";
  md += fmt::format("- **What the budget costs** (against φ∞: {:.2f} m/s at {:.1f} W, seed means):",
                    unconstrained_mean.mean_forward_velocity_m_s, unconstrained_mean.mean_outflow_power_w);
  if (!(unconstrained_mean.mean_forward_velocity_m_s > 0.0))
    return md + " φ∞ does not run forward, so a fraction of its speed means nothing here.\n\n";
  for (const auto& m : tank)
    md += fmt::format(" P_in = {}·P∞ → {:.0f} % of the speed at {:.0f} % of the power;", m.scale,
                      100.0 * m.speed_m_s / unconstrained_mean.mean_forward_velocity_m_s,
                      100.0 * m.power_w / unconstrained_mean.mean_outflow_power_w);
  return md + "\n\n";
}

std::string runs_markdown(const std::vector<RunFigures>& runs) {
  std::string md =
      "| agent | setting | seed | speed [m/s] | mean power [W] | joint +power [W] | P_in [W] | λ [1/W] | max ê over W, "
      "inference [J] | training [J] | bound [J] | depletions |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto cell = [](double v, const char* format) { return std::isnan(v) ? std::string("–") : fmt::format(fmt::runtime(format), v); };
  for (const auto& r : runs) {
    md += fmt::format("| {} | {} | {} | {:.3f} | {:.2f} | {:.2f} | {} | {} | {:.2f} | {} | {:.2f} | {} |\n", r.agent,
                      r.setting.empty() ? "–" : r.setting, r.seed, r.speed_m_s, r.outflow_power_w, r.joint_power_w,
                      cell(r.p_in_w, "{:.2f}"), cell(r.lambda_per_w, "{:.3g}"), r.inference_window_j,
                      cell(r.training_window_j, "{:.2f}"), r.bound_j, r.depletions);
  }
  return md;
}

}  // namespace

void write_budget_report(const BudgetStudyOptions& o) {
  std::vector<RunFigures> runs;
  MeasuredGait mean_unconstrained;
  for (auto seed : o.seeds) {
    const fs::path measured_dir = budget_run_dir(o, "eval", kBudgetAgentUnconstrained, "", seed);
    const double dt_s = inference_window(measured_dir, o.profile.window_s).control_dt_s;
    const MeasuredGait gait = read_measured_gait(measured_dir, dt_s);
    mean_unconstrained.mean_outflow_power_w += gait.mean_outflow_power_w / static_cast<double>(o.seeds.size());
    mean_unconstrained.mean_forward_velocity_m_s += gait.mean_forward_velocity_m_s / static_cast<double>(o.seeds.size());
    runs.push_back(run_figures(o, kBudgetAgentUnconstrained, NAN, seed, gait));
    for (double scale : o.profile.power_scales) runs.push_back(run_figures(o, kBudgetAgentTank, scale, seed, gait));
    for (double scale : o.profile.penalty_scales) runs.push_back(run_figures(o, kBudgetAgentPenalty, scale, seed, gait));
  }
  plot_figures(o, runs);
  json rows = json::array();
  for (const auto& r : runs) rows.push_back(to_json(r));
  const json summary = {{"profile", o.profile.name},
                        {"seeds", o.seeds},
                        {"window_s", o.profile.window_s},
                        {"capacity_s", o.profile.capacity_s},
                        {"runs", rows},
                        {"platform", runtime::describe_platform()}};
  io::write_file_atomic(o.out_dir / "summary.json", summary.dump(2) + "\n");
  std::string md = fmt::format("# Energy-budget study on the Cheetah ({} profile, seeds {})\n\n", o.profile.name,
                               json(o.seeds).dump());
  md += fmt::format("W = {} s, e_max = {} s × P_in, every episode starting full. Power: the tank's booked outflow "
                    "per second (Δe / T), measured with the tank off for φ∞ and φ_λ.\n\n",
                    o.profile.window_s, o.profile.capacity_s);
  md += verdicts_markdown(runs, mean_unconstrained) + runs_markdown(runs);
  md += "\nFigures: figures/speed_vs_power.png, figures/window_energy.png\n";
  io::write_file_atomic(o.out_dir / "summary.md", md);
}

}  // namespace etank::experiments
