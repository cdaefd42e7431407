#pragma once
// How an environment uses its tank (paper Sec. IV). Dependency-free, like the rest of tank/.
//   off                   no gate; ê is still measured (how the task energy e* is estimated)
//   inference             gate: after depletion the torque is zero for the rest of the episode
//   extended_termination  gate, and depletion ends the episode with terminated = true
//   extended_state        gate, and the observation gets e_k / e0 appended
#include <array>
#include <string_view>

namespace etank::tank {

/// The modes above.
enum class TankMode { off, inference, extended_termination, extended_state };

/// Every mode, in declaration order.
inline constexpr std::array<TankMode, 4> kTankModes = {TankMode::off, TankMode::inference,
                                                       TankMode::extended_termination, TankMode::extended_state};

/// The mode's name as the CLI and configs spell it. Never throws, never allocates.
std::string_view to_string(TankMode mode);
/// Parses a mode's name. \throws std::invalid_argument naming the text and listing the modes.
TankMode parse_tank_mode(std::string_view text);
/// Whether the mode gates the torque (every mode but off).
inline bool gates_torque(TankMode mode) { return mode != TankMode::off; }

}  // namespace etank::tank
