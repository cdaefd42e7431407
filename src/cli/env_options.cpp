#include "cli/env_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include "io/error.hpp"
#include "tank/tank_fields.hpp"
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

// A setting's flag help: its line and unit, and where its default comes from.
std::string setting_help(const auto& setting, EnvFlagSet set) {
  const std::string text = setting.unit.empty() ? std::string(setting.help)
                                                : fmt::format("{} [{}]", setting.help, setting.unit);
  return described(text, set, fmt::format("tank.{}", setting.key));
}

// One flag per setting of tank/tank_fields.hpp: numbers bound to options.tank, choices to their text (parsed by
// to_env_config, so that a bad name is a UserError naming the flag). Optional settings have no default to show.
void add_tank_setting_flags(CLI::App& command, EnvOptions& options, EnvFlagSet set) {
  tank::for_each_tank_field([&](const auto& setting) {
    using Value = typename std::remove_cvref_t<decltype(setting)>::value_type;
    const std::string flag(setting.flag);
    if constexpr (tank::is_tank_choice<Value>) {
      std::string& text = options.choice_texts[std::string(setting.key)];
      text = std::string(tank::to_string(options.tank.*setting.member));
      with_default(command.add_option(flag, text, setting_help(setting, set)), set);
    } else if constexpr (std::is_same_v<Value, double>) {
      with_default(command.add_option(flag, options.tank.*setting.member, setting_help(setting, set)), set);
    } else {
      command.add_option(flag, options.tank.*setting.member, setting_help(setting, set));
    }
  });
}

// The key a setting has in evaluate's arguments.json: its flag in snake case with its unit, e.g. tank_init_j.
std::string json_key(const auto& setting) {
  std::string key(setting.flag.substr(2));
  std::replace(key.begin(), key.end(), '-', '_');
  if (!setting.unit.empty()) key += "_" + std::string(1, static_cast<char>(std::tolower(setting.unit.front())));
  return key;
}

}  // namespace

std::string_view flag_of(std::string_view key) {
  std::string_view flag = "--tank-*";
  tank::for_each_tank_field([&](const auto& setting) {
    if (setting.key == key) flag = setting.flag;
  });
  return flag;
}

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
    add_tank_setting_flags(command, options, set);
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
  config.tank = options.tank;
  tank::for_each_tank_field([&](const auto& setting) {
    using Value = typename std::remove_cvref_t<decltype(setting)>::value_type;
    if constexpr (tank::is_tank_choice<Value>) {
      const auto text = options.choice_texts.find(setting.key);
      if (text == options.choice_texts.end()) return;  // no flags added: the options' own value
      const auto parse = [](const std::string& name) {
        Value value{};
        tank::parse_choice(name, value);
        return value;
      };
      config.tank.*setting.member = parsed_flag(std::string(setting.flag).c_str(), parse, text->second);
    }
  });
  if (options.tank_ports) config.tank_ports = parsed_flag("--tank-ports", tank::parse_tank_ports, *options.tank_ports);
  if (check == TankFlagCheck::alone) {
    try {
      tank::validate(config.tank);
    } catch (const tank::TankConfigError& error) {
      throw UserError(fmt::format("{}: {}", flag_of(error.key()), error.what()));
    }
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
      {"passivity_tol_j", options.passivity_tolerance_j},
  };
  tank::for_each_tank_field([&](const auto& setting) {
    using Value = typename std::remove_cvref_t<decltype(setting)>::value_type;
    const auto& value = options.tank.*setting.member;
    if constexpr (tank::is_tank_choice<Value>) {
      const auto text = options.choice_texts.find(setting.key);
      json[json_key(setting)] = text != options.choice_texts.end() ? text->second : std::string(tank::to_string(value));
    } else if constexpr (std::is_same_v<Value, double>) {
      json[json_key(setting)] = value;
    } else {
      json[json_key(setting)] = value ? nlohmann::json(*value) : nlohmann::json(nullptr);
    }
  });
  json["tank_ports"] = options.tank_ports ? nlohmann::json(*options.tank_ports) : nlohmann::json(nullptr);
  json["force"] = options.force ? nlohmann::json(*options.force) : nlohmann::json(nullptr);
  json["force_periodic"] = options.periodic_force ? nlohmann::json(*options.periodic_force) : nlohmann::json(nullptr);
  return json;
}

}  // namespace etank::cli
