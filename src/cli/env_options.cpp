#include "cli/env_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <stdexcept>

#include "io/error.hpp"
#include "wrappers/force_field.hpp"
#include "wrappers/periodic_force_field.hpp"

namespace etank::cli {

void add_env_options(CLI::App& command, EnvOptions& options) {
  command
      .add_option("--env", options.env,
                  fmt::format("Environment: {}", fmt::join(stack::known_env_names(), ", ")))
      ->capture_default_str();
  command
      .add_option("--tank", options.tank_mode,
                  "Tank mode: off (measure only), inference (gate), extended_termination, extended_state")
      ->capture_default_str();
  command.add_option("--tank-init", options.tank_init_j, "Initial tank energy e0 [J]")->capture_default_str();
  command.add_option("--tank-threshold", options.tank_threshold_j, "Depletion threshold ε [J]")
      ->capture_default_str();
  command.add_option("--tank-rule", options.tank_rule, "Tank update rule: no_refill (the paper) or exact")
      ->capture_default_str();
  command.add_option("--tank-max", options.tank_max_j, "Saturation of refills e_max [J] (exact rule only)");
  command.add_option("--force", options.force,
                     "Constant external force on a body, world frame [N], from agent step STEP on: "
                     "BODY:FX,FY,FZ[@STEP]");
  command.add_option("--force-periodic", options.periodic_force,
                     "Periodic external force on a body, world frame: F(t) = (FX,FY,FZ)·sin(2π·HZ·t) [N]: "
                     "BODY:FX,FY,FZ~HZ");
  command
      .add_option("--passivity-tol", options.passivity_tolerance_j,
                  "Residual above which a step counts as a passivity violation [J]")
      ->capture_default_str();
}

stack::EnvConfig to_env_config(const EnvOptions& options) {
  stack::EnvConfig config;
  config.name = options.env;
  try {
    config.tank_mode = tank::parse_tank_mode(options.tank_mode);
  } catch (const std::invalid_argument& error) {
    throw UserError(fmt::format("--tank: {}", error.what()));
  }
  try {
    config.tank.rule = tank::parse_update_rule(options.tank_rule);
  } catch (const std::invalid_argument& error) {
    throw UserError(fmt::format("--tank-rule: {}", error.what()));
  }
  config.tank.initial_energy_j = options.tank_init_j;
  config.tank.threshold_j = options.tank_threshold_j;
  config.tank.max_energy_j = options.tank_max_j;
  try {
    tank::validate(config.tank);
  } catch (const std::invalid_argument& error) {
    throw UserError(fmt::format("--tank-init/--tank-threshold/--tank-max: {}", error.what()));
  }
  if (options.force) config.force_field = wrappers::parse_force_field(*options.force);
  if (options.periodic_force) config.periodic_force = wrappers::parse_periodic_force(*options.periodic_force);
  if (!std::isfinite(options.passivity_tolerance_j) || options.passivity_tolerance_j < 0.0) {
    throw UserError(
        fmt::format("--passivity-tol {} must be a finite energy >= 0 J", options.passivity_tolerance_j));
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
  json["force"] = options.force ? nlohmann::json(*options.force) : nlohmann::json(nullptr);
  json["force_periodic"] = options.periodic_force ? nlohmann::json(*options.periodic_force) : nlohmann::json(nullptr);
  return json;
}

}  // namespace etank::cli
