#pragma once
// Columns of `etank evaluate --log-steps` runs over time, one run per curve and one panel per column, in
// one PNG: e.g. the torque and the tank level of the same episode with the hard switch and with a smooth
// band (issue 18's figure). Also measures what the figure shows: each curve's largest change from one agent
// step to the next (the torque jump at depletion).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace etank::experiments {

struct StepsRun {
  std::string label;
  std::filesystem::path dir;  // an evaluate --log-steps output directory (its steps.csv)
};

struct StepsPlotOptions {
  std::vector<StepsRun> runs;        // at least one
  std::vector<std::string> columns;  // steps.csv columns, at least one (docs/output-files.md)
  int episode = 0;
  std::optional<double> t_max_s;     // only the steps up to this time (e.g. around a depletion)
  std::string title;
  std::filesystem::path png;
};

struct CurveJump {
  std::string run;
  std::string column;
  double largest_step_change = 0.0;  // max_k |x_{k+1} − x_k| over the episode, in the column's unit
  double at_t_s = 0.0;               // the time of x_{k+1}
};

// Reads every run's episode, draws the figure and returns the jumps (runs × columns, run-major). Throws
// UserError naming the file for a missing steps.csv or column, an episode a run does not have, or gnuplot's
// failure; nothing is written then.
std::vector<CurveJump> plot_steps(const StepsPlotOptions& options);

}  // namespace etank::experiments
