#include "cli/env_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <stdexcept>

#include "io/error.hpp"
#include "tank/tank_ports.hpp"
#include "wrappers/force_field.hpp"
#include "wrappers/periodic_force_field.hpp"

namespace etank::cli {

namespace {

// `train` takes every setting from its config file unless a flag is given, so its help must not show the
// struct's defaults as if they applied; the other commands use them.
CLI::Option* with_default(CLI::Option* option, EnvFlagSet set) {
  return set == EnvFlagSet::train ? option : option->capture_default_str();
}

std::string described(const std::string& text, EnvFlagSet set, const std::string& config_key,
                      const std::string& default_text = "") {
  if (set == EnvFlagSet::train) return fmt::format("{} (default: the config's {})", text, config_key);
  return default_text.empty() ? text : fmt::format("{} (default: {})", text, default_text);
}

}  // namespace

void add_env_options(CLI::App& command, EnvOptions& options, EnvFlagSet set) {
  with_default(command.add_option("--env", options.env,
                                  described(fmt::format("Environment: {}", fmt::join(stack::known_env_names(), ", ")),
                                            set, "env.name")),
               set);
  if (set == EnvFlagSet::task_energy) {
    // e* is measured without the gate (Sec. IV-A): the only mode, shown so that nobody looks for another.
    command.add_option("--tank", options.tank_mode, "Tank mode: off only (e* is measured without the gate)")
        ->capture_default_str();
  } else {
    with_default(command.add_option("--tank", options.tank_mode,
                                    described("Tank mode: off (measure only), inference (gate), "
                                              "extended_termination, extended_state",
                                              set, "tank.mode")),
                 set);
    with_default(command.add_option("--tank-init", options.tank_init_j,
                                    described("Initial tank energy e0 [J]", set, "tank.initial_energy_j")),
                 set);
    with_default(command.add_option("--tank-threshold", options.tank_threshold_j,
                                    described("Depletion threshold ε [J]", set, "tank.threshold_j")),
                 set);
    with_default(command.add_option("--tank-rule", options.tank_rule,
                                    described("Tank update rule: no_refill (the paper) or exact", set, "tank.rule")),
                 set);
    command.add_option(
        "--tank-max", options.tank_max_j,
        described("Saturation of refills e_max [J] (exact rule only; default: none)", set, "tank.max_energy_j"));
    with_default(command.add_option("--tank-smooth-band", options.tank_smooth_band_j,
                                    described("Width b of the band [ε, ε+b] over which the gate fades the torque "
                                              "out [J]; 0 = the hard switch",
                                              set, "tank.smooth_band_j")),
                 set);
    with_default(command.add_option("--tank-smooth-profile", options.tank_smooth_profile,
                                    described("Shape of the fade over the band: cosine or linear", set,
                                              "tank.smooth_profile")),
                 set);
    command.add_option("--tank-power-limit", options.tank_power_limit_w,
                       described("Largest power the gate lets out of the tank, P_max [W] (predicted per physics "
                                 "step; default: none)",
                                 set, "tank.power_limit_w"));
    command.add_option("--tank-refill-stop", options.tank_refill_stop_j,
                       described("Level at or above which refills are refused [J] (exact rule only; default: none)",
                                 set, "tank.refill_stop_j"));
  }
  // task-energy too: each port's share of e* (energy_spent_NAME per episode, port_task_energy_j).
  command.add_option("--tank-ports", options.tank_ports,
                     described("Named ports sharing the tank's level, each with its own books (energy_spent_NAME "
                               "in the logs) and optional power limit [W]: NAME:DOFS[@WATTS],... naming the "
                               "environment's joint groups in order (door: arm:7,gripper:2; pendulum: hinge:1; "
                               "cheetah: back:3,front:3), e.g. arm:7@50,gripper:2",
                               set, "tank.ports", "none, one tank over every joint"));
  command.add_option("--force", options.force,
                     described("Constant external force on a body, world frame [N], from agent step STEP on: "
                               "BODY:FX,FY,FZ[@STEP]",
                               set, "env.force", "none"));
  command.add_option("--force-periodic", options.periodic_force,
                     described("Periodic external force on a body, world frame: F(t) = (FX,FY,FZ)·sin(2π·HZ·t) "
                               "[N]: BODY:FX,FY,FZ~HZ",
                               set, "env.periodic_force", "none"));
  with_default(command.add_option("--passivity-tol", options.passivity_tolerance_j,
                                  described("Residual above which a step counts as a passivity violation [J]", set,
                                            "env.passivity_tolerance_j")),
               set);
}

// A flag's text parsed by the tank's own parser; its std::invalid_argument becomes one line naming the flag.
template <typename Parse>
auto parsed_flag(const char* flag, Parse parse, const std::string& text) {
  try {
    return parse(text);
  } catch (const std::invalid_argument& error) {
    throw UserError(fmt::format("{}: {}", flag, error.what()));
  }
}

stack::EnvConfig to_env_config(const EnvOptions& options, TankFlagCheck check) {
  stack::EnvConfig config;
  config.name = options.env;
  config.tank_mode = parsed_flag("--tank", core::parse_tank_mode, options.tank_mode);
  config.tank.rule = parsed_flag("--tank-rule", tank::parse_update_rule, options.tank_rule);
  config.tank.initial_energy_j = options.tank_init_j;
  config.tank.threshold_j = options.tank_threshold_j;
  config.tank.max_energy_j = options.tank_max_j;
  config.tank.smooth_profile =
      parsed_flag("--tank-smooth-profile", tank::parse_gate_profile, options.tank_smooth_profile);
  config.tank.smooth_band_j = options.tank_smooth_band_j;
  config.tank.power_limit_w = options.tank_power_limit_w;
  config.tank.refill_stop_j = options.tank_refill_stop_j;
  if (options.tank_ports) config.tank_ports = parsed_flag("--tank-ports", tank::parse_tank_ports, *options.tank_ports);
  try {
    if (check == TankFlagCheck::alone) tank::validate(config.tank);
  } catch (const std::invalid_argument& error) {
    throw UserError(fmt::format(
        "--tank-init/--tank-threshold/--tank-max/--tank-smooth-band/--tank-power-limit/--tank-refill-stop: {}",
        error.what()));
  }
  if (options.force) config.force_field = wrappers::parse_force_field(*options.force);
  if (options.periodic_force) config.periodic_force = wrappers::parse_periodic_force(*options.periodic_force);
  if (!std::isfinite(options.passivity_tolerance_j) || options.passivity_tolerance_j < 0.0) {
    throw UserError(fmt::format("--passivity-tol {} must be a finite energy >= 0 J", options.passivity_tolerance_j));
  }
  config.passivity_tolerance_j = options.passivity_tolerance_j;
  return config;
}

nlohmann::json to_json(const EnvOptions& options) {
  nlohmann::json json = {
      {"env", options.env},
      {"tank", options.tank_mode},
      {"tank_init_j", options.tank_init_j},
      {"tank_threshold_j", options.tank_threshold_j},
      {"tank_rule", options.tank_rule},
      {"passivity_tol_j", options.passivity_tolerance_j},
  };
  json["tank_max_j"] = options.tank_max_j ? nlohmann::json(*options.tank_max_j) : nlohmann::json(nullptr);
  json["tank_smooth_band_j"] = options.tank_smooth_band_j;
  json["tank_smooth_profile"] = options.tank_smooth_profile;
  json["tank_power_limit_w"] =
      options.tank_power_limit_w ? nlohmann::json(*options.tank_power_limit_w) : nlohmann::json(nullptr);
  json["tank_refill_stop_j"] =
      options.tank_refill_stop_j ? nlohmann::json(*options.tank_refill_stop_j) : nlohmann::json(nullptr);
  json["tank_ports"] = options.tank_ports ? nlohmann::json(*options.tank_ports) : nlohmann::json(nullptr);
  json["force"] = options.force ? nlohmann::json(*options.force) : nlohmann::json(nullptr);
  json["force_periodic"] = options.periodic_force ? nlohmann::json(*options.periodic_force) : nlohmann::json(nullptr);
  return json;
}

}  // namespace etank::cli
