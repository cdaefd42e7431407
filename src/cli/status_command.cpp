// `etank status DIR`: where a study stands (stages, tasks, failures, the resume command).
#include <fmt/format.h>

#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "experiments/study_status.hpp"

namespace etank::cli {

void add_status_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("status", "Show a study's stages and tasks: done, running, queued or failed");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("dir", *dir, "Study directory (of reproduce pendulum or sweep)")->required();
  cmd->callback([dir] { fmt::print("{}", experiments::render_study_status(*dir)); });
}

}  // namespace etank::cli
