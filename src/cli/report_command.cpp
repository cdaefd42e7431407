// `etank report DIR`: (re)writes a study's figures and summaries from its files — the last stage of every
// study, and a command of its own to redraw them after the runs.
#include <fmt/format.h>

#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "experiments/budget_report.hpp"
#include "experiments/pendulum_report.hpp"
#include "experiments/pendulum_study.hpp"
#include "experiments/study_identity.hpp"
#include "experiments/sweep_report.hpp"

#include "io/error.hpp"

namespace etank::cli {
namespace {

void run(const std::string& dir) {
  const std::string kind = experiments::read_study_identity(dir).value("study", "");
  if (kind == "pendulum") {
    experiments::write_pendulum_report(experiments::pendulum_study_from_dir(dir));
  } else if (kind == "sweep") {
    experiments::write_sweep_report(dir);
  } else if (kind == "budget") {
    experiments::write_budget_report(experiments::budget_study_from_dir(dir));
  } else {
    throw UserError(
        fmt::format("{}/study.json names study '{}': not one etank reports (pendulum, sweep, budget)", dir, kind));
  }
  fmt::print("summary: {}/summary.md\n", dir);
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Write a study's figures, summary.json and summary.md from its runs");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("dir", *dir, "Study directory (of reproduce pendulum or sweep)")->required();
  cmd->callback([dir] { run(*dir); });
}

}  // namespace etank::cli
