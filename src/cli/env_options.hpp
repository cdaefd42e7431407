#pragma once
// The environment flags shared by the commands that run an environment (evaluate, train, task-energy):
//   --env NAME  --tank off|inference|extended_termination|extended_state  --tank-init E  --tank-threshold EPS
//   --tank-rule no_refill|exact  --tank-max E  --tank-smooth-band B  --tank-smooth-profile cosine|linear
//   --tank-power-limit P  --tank-refill-stop E  --tank-ports NAME:DOFS[@WATTS],...
//   --force BODY:FX,FY,FZ[@STEP]  --passivity-tol J
// Values are checked when converted (to_env_config), so every mistake is one UserError line naming the flag.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "stack/registry.hpp"

namespace etank::cli {

struct EnvOptions {
  std::string env = "pendulum";
  std::string tank_mode = "off";
  // Effectively unlimited unless given, so that `--tank off` (and a gate without a budget) never reports a
  // depletion that did not matter; studies pass the task energy e* explicitly.
  double tank_init_j = 1e12;
  double tank_threshold_j = 0.0;
  std::string tank_rule = "no_refill";
  std::optional<double> tank_max_j;
  double tank_smooth_band_j = 0.0;
  std::string tank_smooth_profile = "cosine";
  std::optional<double> tank_power_limit_w;
  std::optional<double> tank_refill_stop_j;
  std::optional<std::string> tank_ports;  // tank/tank_ports.hpp's text form, e.g. arm:7@50,gripper:2
  std::optional<std::string> force;
  std::optional<std::string> periodic_force;
  double passivity_tolerance_j = 1e-6;
};

// Which environment flags a command takes and how its help states their defaults.
enum class EnvFlagSet {
  evaluate,     // every flag; the defaults below apply
  train,        // every flag; the config file decides what a flag does not give
  task_energy,  // no tank settings: e* is measured with the tank off and an unreachable budget
};

void add_env_options(CLI::App& command, EnvOptions& options, EnvFlagSet set);

// Throws UserError naming the flag and its value.
// Whether the tank flags are checked on their own (evaluate, task-energy: the flags are the whole tank) or
// only once merged into a config file's tank (train: `--tank-refill-stop` is valid when the file says
// `rule: exact`, so its check belongs to the merged config's validation).
enum class TankFlagCheck { alone, after_merging };

stack::EnvConfig to_env_config(const EnvOptions& options, TankFlagCheck check = TankFlagCheck::alone);

nlohmann::json to_json(const EnvOptions& options);

}  // namespace etank::cli
