// `etank reproduce door`: the paper's passivization-in-inference experiment on DoorOpening (Fig. 5).
#include <fmt/format.h>

#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/validators.hpp"
#include "experiments/door_study.hpp"

namespace etank::cli {
namespace {

struct ReproduceDoorOptions {
  std::string out;
  int episodes = 100;
  std::string policy = "scripted:door";
  double force_magnitude_n = 20.0;
  double force_frequency_hz = 1.0;
  std::string force_body = "hand";
  double margin = 0.0;
  unsigned long long seed = 0;
  bool overwrite = false;
};

void run(const ReproduceDoorOptions& o) {
  experiments::DoorStudyOptions options;
  options.out_dir = o.out;
  options.episodes = o.episodes;
  options.policy = o.policy;
  options.force.amplitude_n = o.force_magnitude_n;
  options.force.frequency_hz = o.force_frequency_hz;
  options.force.body = o.force_body;
  options.margin = o.margin;
  options.seed = o.seed;
  options.overwrite = o.overwrite;
  const experiments::DoorStudyResult result = experiments::run_door_study(options);
  for (const auto& c : result.conditions) {
    fmt::print("{:<16} success {:>3}/{}  mean energy spent {:8.3f} J  depletions {:>3}\n", c.name, c.successes,
               c.episodes, c.mean_energy_spent_j, c.depletions);
  }
  fmt::print("figure: {}\nsummary: {}\n", (options.out_dir / "fig5_energy.png").string(),
             (options.out_dir / "summary.md").string());
}

}  // namespace

void add_reproduce_door_command(CLI::App& reproduce) {
  auto* cmd = reproduce.add_subcommand("door",
                                       "Fig. 5: a third-party agent on DoorOpening, with and without the "
                                       "tank at e*, nominal and under a force field");
  auto o = std::make_shared<ReproduceDoorOptions>();
  cmd->add_option("--out", o->out, "Results directory (must be new or empty unless --overwrite)")->required();
  cmd->add_option("--episodes", o->episodes, "Episodes for e* and per condition (the paper: 100)")
      ->capture_default_str();
  cmd->add_option("--policy", o->policy, "The agent: scripted:door, a trained run, a TorchScript file")
      ->capture_default_str();
  cmd->add_option("--force-magnitude", o->force_magnitude_n, "Amplitude A of the field A·sin(2πft)·z on the hand [N]")
      ->capture_default_str();
  cmd->add_option("--force-frequency", o->force_frequency_hz, "Frequency f of the field [Hz]")->capture_default_str();
  cmd->add_option("--force-body", o->force_body, "Body the field acts on")->capture_default_str();
  cmd->add_option("--margin", o->margin, "Tank e0 = e*·(1 + margin) (the paper: 0)")->capture_default_str();
  cmd->add_option("--seed", o->seed, "First evaluation seed (e* uses held-out seeds)")
      ->capture_default_str()
      ->check(seed_value());
  cmd->add_flag("--overwrite", o->overwrite, "Replace an existing results directory");
  cmd->callback([o] { run(*o); });
}

}  // namespace etank::cli
