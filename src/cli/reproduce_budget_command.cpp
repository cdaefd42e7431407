// `etank reproduce budget`: the energy-budget study on the Cheetah (issue 35) in one command — φ∞, the
// recharging tank φ_P and the power penalty φ_λ, trained and evaluated, then the trade-off and the bound.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/launcher_options.hpp"
#include "experiments/budget_study.hpp"
#include "experiments/pendulum_study.hpp"
#include "io/install_location.hpp"

namespace etank::cli {
namespace {

struct ReproduceBudgetOptions {
  std::string profile = "quick";
  std::string seeds;  // default: the profile's
  std::string config;
  std::string out;
  std::vector<std::string> overrides;  // appended to the profile's own, recorded in study.json
  LauncherFlags launch;
};

std::filesystem::path default_config() {
  if (const char* dir = std::getenv("ETANK_CONFIGS")) return std::filesystem::path(dir) / "cheetah.yaml";
  if (auto installed = io::data_directory_near_program(ETANK_INSTALLED_CONFIGS_FROM_BIN)) return *installed / "cheetah.yaml";
  return std::filesystem::path(ETANK_CONFIG_DIR) / "cheetah.yaml";
}

std::vector<std::string> resume_command(const ReproduceBudgetOptions& o, const experiments::BudgetStudyOptions& b) {
  std::vector<std::string> args{"reproduce", "budget", "--profile", o.profile, "--seeds",
                                o.seeds.empty() ? b.profile.default_seeds : o.seeds, "--config",
                                std::filesystem::absolute(b.config_path).string(), "--out",
                                std::filesystem::absolute(b.out_dir).string()};
  for (const auto& s : o.overrides) args.insert(args.end(), {"--set", s});
  const auto launch = launcher_arguments(o.launch);
  args.insert(args.end(), launch.begin(), launch.end());
  return args;
}

void run(const ReproduceBudgetOptions& o) {
  experiments::BudgetStudyOptions options;
  options.profile = experiments::budget_profile(o.profile);
  options.profile.overrides.insert(options.profile.overrides.end(), o.overrides.begin(), o.overrides.end());
  options.seeds = experiments::parse_seed_list(o.seeds.empty() ? options.profile.default_seeds : o.seeds);
  options.config_path = o.config.empty() ? default_config() : std::filesystem::path(o.config);
  options.out_dir = o.out;
  options.command = resume_command(o, options);
  auto launcher = make_launcher(o.launch);
  if (experiments::run_budget_study(options, *launcher) == experiments::LaunchOutcome::submitted) return;
  fmt::print("figures: {}\nsummary: {}\n", (options.out_dir / "figures").string(),
             (options.out_dir / "summary.md").string());
}

}  // namespace

void add_reproduce_budget_command(CLI::App& reproduce) {
  auto* cmd = reproduce.add_subcommand(
      "budget", "Energy budgets on the Cheetah: φ∞, the recharging tank φ_P and the power penalty φ_λ compared");
  auto o = std::make_shared<ReproduceBudgetOptions>();
  cmd->add_option("--profile", o->profile,
                  "quick (about a core-hour), full (1M steps per run: hours each, for --launcher slurm) or smoke")
      ->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "Comma-separated seeds (default: the profile's, two)");
  cmd->add_option("--config", o->config, "Training config (default: configs/cheetah.yaml)");
  cmd->add_option("--out", o->out, "Study directory (re-running resumes it)")->required();
  cmd->add_option("--set", o->overrides,
                  "Override a training config value for every run, after the profile's: section.key=value "
                  "(repeatable; recorded in study.json, so a resumed study must repeat it)");
  add_launcher_options(cmd, o->launch);
  cmd->callback([o] { run(*o); });
}

}  // namespace etank::cli
