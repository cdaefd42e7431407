#pragma once
// The one list of a tank's settings: every member of TankConfig, described once — its key, CLI flag, unit and
// help — and walked by every surface that reads or writes a tank: the training config's YAML reader and
// writer (config/config_fields.hpp: the keys under tank:), the CLI flags (cli/env_options.cpp), the Python
// keyword arguments (python/tank_bindings.cpp, env_bindings.cpp), and the errors of validate(), whose
// TankConfigError::key() is a key of this list. The defaults are TankConfig's member initialisers (read here
// as TankConfig{}.*member), so every surface has the same ones.
//
// A new tank setting is a member of TankConfig, its rule in validate(), and one line below; the tests walk
// this list (tank_fields_test, rl_config_test, cli_help_test, Python's test_tank_fields.py), so a surface
// that misses a field fails them.
//
// Standard library only, constexpr, no allocation: a controller may walk it too (e.g. to read its own
// parameter server's keys).
#include <cstddef>
#include <optional>
#include <string_view>
#include <type_traits>

#include "tank/energy_tank.hpp"
#include "tank/gate_shaping.hpp"

namespace etank::tank {

/// One setting of TankConfig. T is the member's type: double, std::optional<double> (None/null: unset),
/// or one of the tank's enums (UpdateRule, GateProfile), written as their names.
template <class T>
struct TankField {
  using value_type = T;
  /// The YAML key under tank:, the Python keyword, and TankConfigError::key(): one name for one setting.
  std::string_view key;
  std::string_view flag;  ///< the CLI flag, e.g. "--tank-init"
  std::string_view unit;  ///< "J", "W", or "" for a choice
  std::string_view help;  ///< one line; a surface adds the default its own way
  T TankConfig::*member;

  /// The default: TankConfig's initialiser.
  T default_value() const { return TankConfig{}.*member; }
};

/// Calls visit(TankField<T>) for each setting, in the order config files list them.
template <class Visitor>
constexpr void for_each_tank_field(Visitor&& visit) {
  visit(TankField<double>{"initial_energy_j", "--tank-init", "J",
                          "Initial tank energy e0 (default: effectively unlimited, so only a budget given on purpose "
                          "cuts the torque)",
                          &TankConfig::initial_energy_j});
  visit(TankField<double>{"threshold_j", "--tank-threshold", "J", "Depletion threshold ε", &TankConfig::threshold_j});
  visit(TankField<UpdateRule>{"rule", "--tank-rule", "", "Tank update rule: no_refill (the paper) or exact",
                              &TankConfig::rule});
  visit(TankField<std::optional<double>>{"max_energy_j", "--tank-max", "J",
                                         "Capacity e_max that refills and the recharge fill the tank up to (exact rule or --tank-recharge; default: none)",
                                         &TankConfig::max_energy_j});
  visit(TankField<double>{"smooth_band_j", "--tank-smooth-band", "J",
                          "Width b of the band [ε, ε+b] over which the gate fades the torque out; 0 = the hard switch",
                          &TankConfig::smooth_band_j});
  visit(TankField<GateProfile>{"smooth_profile", "--tank-smooth-profile", "",
                               "Shape of the fade over the band: cosine or linear", &TankConfig::smooth_profile});
  visit(TankField<std::optional<double>>{"power_limit_w", "--tank-power-limit", "W",
                                         "Largest power the gate lets out of the tank, P_max (predicted per physics "
                                         "step; default: none)",
                                         &TankConfig::power_limit_w});
  visit(TankField<std::optional<double>>{"refill_stop_j", "--tank-refill-stop", "J",
                                         "Level at or above which refills are refused (exact rule only; default: "
                                         "none)",
                                         &TankConfig::refill_stop_j});
  visit(TankField<double>{"recharge_w", "--tank-recharge", "W",
                          "Recharge at P_in up to e_max (--tank-max, required with it), with either rule; 0 = off",
                          &TankConfig::recharge_w});
}

/// How many settings the list holds.
constexpr std::size_t tank_field_count() {
  std::size_t count = 0;
  for_each_tank_field([&count](const auto&) { ++count; });
  return count;
}

/// Whether T is one of the tank's choices (written as a name, parsed by parse_choice).
template <class T>
constexpr bool is_tank_choice = std::is_same_v<T, UpdateRule> || std::is_same_v<T, GateProfile>;

/// A choice's name to its value: the tank's own parsers. \throws std::invalid_argument listing the names.
inline void parse_choice(std::string_view text, UpdateRule& out) { out = parse_update_rule(text); }
inline void parse_choice(std::string_view text, GateProfile& out) { out = parse_gate_profile(text); }

}  // namespace etank::tank
