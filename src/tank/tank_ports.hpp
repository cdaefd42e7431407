#pragma once
// The named ports of a tank (tank/multi_port_tank.hpp): what each one is, how a list of them is checked, and
// the one-line text form the command line and the logs use.
//
// Text form: ports separated by commas, each NAME:DOFS with an optional per-port power limit @WATTS, e.g.
//   arm:7@50,gripper:2       the arm's 7 joints limited to 50 W, then the gripper's 2 joints without a limit
// Ports are slices of the torque vector in the order given. Names are letters, digits and '_' (they become
// column names of the logs: energy_spent_<name>).
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace etank::tank {

/// One named port of a MultiPortTank: a contiguous slice of the torque vector.
struct TankPort {
  std::string name;                     ///< non-empty, letters/digits/'_', unique within the tank
  std::size_t dofs = 1;                 ///< >= 1: this port's entries in the torque vector
  std::optional<double> power_limit_w;  ///< P_p [W], finite, > 0

  bool operator==(const TankPort&) const = default;
};

/// Checks a list of ports without building a tank. \throws std::invalid_argument naming the port and the
/// problem: no port at all, an empty name or one with other characters than letters, digits and '_', a name
/// given twice, 0 dofs, a power limit that is not a finite power > 0 W.
void validate_ports(std::span<const TankPort> ports);

/// Parses the text form above (whitespace around the parts is ignored) and validates the result.
/// \throws std::invalid_argument naming the part of the text that is wrong.
std::vector<TankPort> parse_tank_ports(std::string_view text);

/// The text form of `ports` ("" for none); parse_tank_ports reads it back to the same ports (limits are
/// written in the shortest form that reads back to the same double).
std::string to_string(std::span<const TankPort> ports);

}  // namespace etank::tank
