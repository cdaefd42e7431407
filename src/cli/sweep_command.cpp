// `etank sweep`: the Pendulum study's runs over a grid of settings and/or energy budgets e0 = scale × e*(φ∞).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/launcher_options.hpp"
#include "experiments/pendulum_study.hpp"
#include "experiments/sweep_study.hpp"

namespace etank::cli {
namespace {

struct SweepCommandOptions {
  std::string profile = "quick";
  std::string seeds, config, out, e0_scales;
  std::vector<std::string> grids, overrides;
  LauncherFlags launch;
};

std::vector<std::string> resume_command(const SweepCommandOptions& c, const experiments::SweepOptions& o) {
  std::vector<std::string> args{"sweep", "--profile", c.profile, "--seeds", c.seeds.empty() ? o.profile.default_seeds : c.seeds,
                                "--config", std::filesystem::absolute(o.config_path).string(), "--out",
                                std::filesystem::absolute(o.out_dir).string()};
  for (const auto& g : c.grids) args.insert(args.end(), {"--grid", g});
  if (!c.e0_scales.empty()) args.insert(args.end(), {"--e0-scale", c.e0_scales});
  for (const auto& s : c.overrides) args.insert(args.end(), {"--set", s});
  const auto launch = launcher_arguments(c.launch);
  args.insert(args.end(), launch.begin(), launch.end());
  return args;
}

void run(const SweepCommandOptions& c) {
  experiments::SweepOptions o;
  o.profile = experiments::pendulum_profile(c.profile);
  o.profile.overrides.insert(o.profile.overrides.end(), c.overrides.begin(), c.overrides.end());
  o.seeds = experiments::parse_seed_list(c.seeds.empty() ? o.profile.default_seeds : c.seeds);
  for (const auto& g : c.grids) o.grids.push_back(experiments::parse_grid(g));
  if (!c.e0_scales.empty()) o.e0_scales = experiments::parse_e0_scales(c.e0_scales);
  o.config_path = c.config;
  o.out_dir = c.out;
  o.command = resume_command(c, o);
  auto launcher = make_launcher(c.launch);
  if (experiments::run_sweep(o, *launcher) == experiments::LaunchOutcome::submitted) return;
  fmt::print("summary: {}\n", (o.out_dir / "summary.md").string());
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "Train and evaluate over a grid of settings and/or energy budgets e0 = scale × e*(φ∞) (Pendulum)");
  auto c = std::make_shared<SweepCommandOptions>();
  cmd->add_option("--config", c->config, "Training config (e.g. configs/pendulum.yaml)")->required();
  cmd->add_option("--out", c->out, "Sweep directory (re-running resumes it)")->required();
  cmd->add_option("--profile", c->profile, "Budgets: quick, paper or smoke (as reproduce pendulum)")->capture_default_str();
  cmd->add_option("--seeds", c->seeds, "Comma-separated seeds (default: the profile's)");
  cmd->add_option("--grid", c->grids,
                  "KEY=V1,V2,…: any --set key over these values (repeatable: the grids' product)");
  cmd->add_option("--e0-scale", c->e0_scales,
                  "S1,S2,…: train φ_e0 with e0 = S × e*(φ∞) of φ∞ runs trained in the sweep (each S > 0)");
  cmd->add_option("--set", c->overrides, "Override a training config value for every run: section.key=value");
  add_launcher_options(cmd, c->launch);
  cmd->callback([c] { run(*c); });
}

}  // namespace etank::cli
