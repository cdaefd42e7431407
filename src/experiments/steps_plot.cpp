#include "experiments/steps_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "experiments/plot.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"

namespace etank::experiments {
namespace {

namespace fs = std::filesystem;

// One run's episode: t and the asked columns.
struct EpisodeColumns {
  std::vector<double> t_s;
  std::vector<std::vector<double>> values;  // one per column
};

double number_at(const std::string& text, const fs::path& file, std::size_t row) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0')
    throw UserError(fmt::format("{} row {}: '{}' is not a number", file.string(), row + 2, text));
  return value;
}

EpisodeColumns read_episode(const StepsRun& run, const std::vector<std::string>& columns, int episode,
                            std::optional<double> t_max_s) {
  const fs::path file = run.dir / "steps.csv";
  if (!fs::is_regular_file(file))
    throw UserError(fmt::format("{} does not exist: run etank evaluate with --log-steps --out {}", file.string(), run.dir.string()));
  const io::CsvTable table = io::read_csv(file.string());
  const auto column = [&](const std::string& name) {
    const auto it = std::find(table.header.begin(), table.header.end(), name);
    if (it == table.header.end()) throw UserError(fmt::format("{} has no column '{}' (docs/output-files.md lists them)", file.string(), name));
    return static_cast<std::size_t>(it - table.header.begin());
  };
  const std::size_t episode_column = column("episode"), t_column = column("t");
  std::vector<std::size_t> wanted;
  for (const std::string& name : columns) wanted.push_back(column(name));
  EpisodeColumns out;
  out.values.resize(columns.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    if (number_at(row[episode_column], file, r) != episode) continue;
    const double t_s = number_at(row[t_column], file, r);
    if (t_max_s && t_s > *t_max_s) continue;
    out.t_s.push_back(t_s);
    for (std::size_t c = 0; c < wanted.size(); ++c) out.values[c].push_back(number_at(row[wanted[c]], file, r));
  }
  if (out.t_s.empty()) throw UserError(fmt::format("{} has no step of episode {}", file.string(), episode));
  return out;
}

CurveJump largest_jump(const StepsRun& run, const std::string& column, const EpisodeColumns& episode, std::size_t c) {
  CurveJump jump{run.label, column, 0.0, episode.t_s.front()};
  const std::vector<double>& x = episode.values[c];
  for (std::size_t k = 1; k < x.size(); ++k) {
    const double change = std::abs(x[k] - x[k - 1]);
    if (change > jump.largest_step_change) {
      jump.largest_step_change = change;
      jump.at_t_s = episode.t_s[k];
    }
  }
  return jump;
}

void validate(const StepsPlotOptions& options) {
  if (options.runs.empty()) throw UserError("plot steps: give at least one --run LABEL=DIR");
  if (options.columns.empty()) throw UserError("plot steps: give at least one --column NAME");
  if (options.episode < 0) throw UserError(fmt::format("--episode {}: must be >= 0", options.episode));
  if (options.t_max_s && !(*options.t_max_s > 0.0))
    throw UserError(fmt::format("--t-max {}: must be a time > 0 s", *options.t_max_s));
  if (options.png.extension() != ".png")
    throw UserError(fmt::format("--out {}: the figure is a PNG (name it FILE.png)", options.png.string()));
}

}  // namespace

std::vector<CurveJump> plot_steps(const StepsPlotOptions& options) {
  validate(options);
  std::vector<EpisodeColumns> episodes;
  for (const StepsRun& run : options.runs) episodes.push_back(read_episode(run, options.columns, options.episode, options.t_max_s));
  std::vector<PlotSpec> panels;
  std::vector<CurveJump> jumps;
  for (std::size_t c = 0; c < options.columns.size(); ++c) {
    PlotSpec panel;
    panel.title = c == 0 ? options.title : std::string();
    panel.x_label = "t [s]";
    panel.y_label = options.columns[c];
    for (std::size_t r = 0; r < options.runs.size(); ++r) {
      const std::vector<double>& y = episodes[r].values[c];
      panel.series.push_back({options.runs[r].label, episodes[r].t_s, y, y, y});  // no band: one episode
    }
    panels.push_back(std::move(panel));
  }
  for (std::size_t r = 0; r < options.runs.size(); ++r) {
    for (std::size_t c = 0; c < options.columns.size(); ++c)
      jumps.push_back(largest_jump(options.runs[r], options.columns[c], episodes[r], c));
  }
  render_stacked_plots(panels, options.png);
  return jumps;
}

}  // namespace etank::experiments
