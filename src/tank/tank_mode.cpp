#include "tank/tank_mode.hpp"

#include <stdexcept>
#include <string>

namespace etank::tank {

std::string_view to_string(TankMode mode) {
  switch (mode) {
    case TankMode::off: return "off";
    case TankMode::inference: return "inference";
    case TankMode::extended_termination: return "extended_termination";
    case TankMode::extended_state: return "extended_state";
  }
  return "?";
}

TankMode parse_tank_mode(std::string_view text) {
  for (TankMode mode : kTankModes) {
    if (text == to_string(mode)) return mode;
  }
  throw std::invalid_argument("unknown tank mode '" + std::string(text) +
                              "' (known: off, inference, extended_termination, extended_state)");
}

}  // namespace etank::tank
