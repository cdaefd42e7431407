#pragma once
// How an environment uses its tank (paper Sec. IV): a training and evaluation choice, not the tank's own
// concept (tank/ knows nothing of episodes). Header-only and dependency-free, like the rest of core/.
//   off                   no gate; ê is still measured (how the task energy e* is estimated)
//   inference             gate: after depletion the torque is zero for the rest of the episode
//   extended_termination  gate, and depletion ends the episode with terminated = true
//   extended_state        gate, and the observation gets e_k / e0 appended
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

namespace etank::core {

/// The modes above.
enum class TankMode { off, inference, extended_termination, extended_state };

/// Every mode, in declaration order.
inline constexpr std::array<TankMode, 4> kTankModes = {TankMode::off, TankMode::inference,
                                                       TankMode::extended_termination, TankMode::extended_state};

/// The mode's name as the CLI and configs spell it. Never throws, never allocates.
constexpr std::string_view to_string(TankMode mode) noexcept {
  switch (mode) {
    case TankMode::off: return "off";
    case TankMode::inference: return "inference";
    case TankMode::extended_termination: return "extended_termination";
    case TankMode::extended_state: return "extended_state";
  }
  return "?";
}

/// Parses a mode's name. \throws std::invalid_argument naming the text and listing the modes.
inline TankMode parse_tank_mode(std::string_view text) {
  for (TankMode mode : kTankModes) {
    if (text == to_string(mode)) return mode;
  }
  throw std::invalid_argument("unknown tank mode '" + std::string(text) +
                              "' (known: off, inference, extended_termination, extended_state)");
}

/// Whether the mode gates the torque (every mode but off).
constexpr bool gates_torque(TankMode mode) noexcept { return mode != TankMode::off; }

}  // namespace etank::core
