#pragma once
// The environment flags shared by the commands that run an environment (evaluate, train, task-energy):
//   --env NAME  --tank off|inference|extended_termination|extended_state  --tank-ports NAME:DOFS[@WATTS],...
//   one --tank-* flag per setting of tank/tank_fields.hpp (--tank-init E, --tank-threshold EPS, --tank-rule,
//   --tank-max E, ...: that list names them)
//   --force BODY:FX,FY,FZ[@STEP]  --passivity-tol J
// Values are checked when converted (to_env_config), so every mistake is one UserError line naming the flag.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "stack/registry.hpp"
#include "tank/energy_tank.hpp"

namespace etank::cli {

struct EnvOptions {
  std::string env = "pendulum";
  std::string tank_mode = "off";
  // Every setting of tank/tank_fields.hpp, bound to its --tank-* flag, with TankConfig's defaults (e0: 1e12 J,
  // so that `--tank off`, and a gate without a budget, never reports a depletion that did not matter; studies
  // pass the task energy e* explicitly). The choices (rule, smooth profile) are parsed in to_env_config from
  // choice_texts, keyed by the setting's key, so that a bad name is one UserError line naming the flag.
  tank::TankConfig tank;
  std::map<std::string, std::string, std::less<>> choice_texts;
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

// The CLI flag of a tank setting's key (tank/tank_fields.hpp), e.g. "--tank-init" for "initial_energy_j".
std::string_view flag_of(std::string_view key);

nlohmann::json to_json(const EnvOptions& options);

}  // namespace etank::cli
