#include "tank/gate_shaping.hpp"

#include "tank/detail/tick_arithmetic.hpp"

#include <stdexcept>
#include <string>

namespace etank::tank {

std::string_view to_string(GateProfile profile) noexcept {
  return profile == GateProfile::linear ? "linear" : "cosine";
}

GateProfile parse_gate_profile(std::string_view text) {
  if (text == "linear") return GateProfile::linear;
  if (text == "cosine") return GateProfile::cosine;
  throw std::invalid_argument("unknown tank smoothing profile '" + std::string(text) +
                              "' (expected linear or cosine)");
}

double level_gate_factor(double level_j, double threshold_j, double band_j, GateProfile profile) noexcept {
  if (level_j <= threshold_j) return 0.0;
  if (level_j >= threshold_j + band_j) return 1.0;
  return band_profile((level_j - threshold_j) / band_j, profile);
}

double power_limited_factor(double level_factor, std::span<const double> w, std::span<const double> qdot,
                            double max_power_w) noexcept {
  // wᵀq̇: the power the ungated torque would draw at the interval's start.
  return power_limited_factor(level_factor, detail::dot_interleaved(w, qdot), max_power_w);
}

}  // namespace etank::tank
