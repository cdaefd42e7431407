// `etank plot steps`: columns of evaluate --log-steps runs over time in one figure (experiments/steps_plot),
// and each curve's largest step-to-step change printed beside it.
#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "experiments/steps_plot.hpp"
#include "io/error.hpp"

namespace etank::cli {
namespace {

struct PlotStepsOptions {
  std::vector<std::string> runs;  // LABEL=DIR
  std::vector<std::string> columns;
  int episode = 0;
  std::optional<double> t_max_s;
  std::string title;
  std::string out;
};

experiments::StepsRun parse_run(const std::string& text) {
  const auto equals = text.rfind('=');  // the last: a label may say "b = 1 J"
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    throw UserError(fmt::format("--run '{}': expected LABEL=DIR (e.g. \"hard switch=runs/hard\")", text));
  }
  return {text.substr(0, equals), text.substr(equals + 1)};
}

void run_plot_steps(const PlotStepsOptions& o) {
  experiments::StepsPlotOptions options;
  for (const std::string& run : o.runs) options.runs.push_back(parse_run(run));
  options.columns = o.columns;
  options.episode = o.episode;
  options.t_max_s = o.t_max_s;
  options.title = o.title;
  options.png = o.out;
  for (const experiments::CurveJump& jump : experiments::plot_steps(options)) {
    fmt::print("{:<24} {:<14} largest step-to-step change {:.6g} at t = {:.2f} s\n", jump.run, jump.column,
               jump.largest_step_change, jump.at_t_s);
  }
  fmt::print("figure: {}\n", o.out);
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto* plot = app.add_subcommand("plot", "Figures from etank's output files");
  plot->require_subcommand(1);
  auto* cmd = plot->add_subcommand("steps", "Columns of evaluate --log-steps runs over time, one panel per column");
  auto o = std::make_shared<PlotStepsOptions>();
  cmd->add_option("--run", o->runs, "LABEL=DIR: an evaluate --log-steps output directory (repeatable)")->required();
  cmd->add_option("--column", o->columns, "A steps.csv column, e.g. tau_0 or tank (repeatable: one panel each)")
      ->required();
  cmd->add_option("--episode", o->episode, "Which episode of each run")->capture_default_str();
  cmd->add_option("--t-max", o->t_max_s, "Only the first T seconds of the episode");
  cmd->add_option("--title", o->title, "Title above the first panel");
  cmd->add_option("--out", o->out, "The figure, FILE.png (written atomically)")->required();
  cmd->callback([o] { run_plot_steps(*o); });
}

}  // namespace etank::cli
