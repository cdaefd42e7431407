#pragma once
// σ(e) of a tank's level with its band's constants computed once (tank/gate_shaping.hpp has the formula).
// Internal: not part of the API (installed because the tanks' headers hold one).
#include <algorithm>
#include <limits>

#include "tank/gate_shaping.hpp"

namespace etank::tank::detail {

/// σ(e) for a fixed ε, b and profile: 1/b computed once, so a tick costs a multiplication rather than a
/// division. Inline: it is on every torque-loop tick. Never throws, never allocates. Internal to the tanks
/// (their state holds one); the formula is level_gate_factor() in tank/gate_shaping.hpp.
class LevelGate {
 public:
  /// ε and b [J]. \pre band_j >= 0, both finite (validated with the tank's config).
  LevelGate(double threshold_j, double band_j, GateProfile profile) noexcept
      : threshold_j_(threshold_j),
        top_j_(threshold_j + band_j),
        origin_j_(profile == GateProfile::cosine ? threshold_j + 0.5 * band_j : threshold_j),
        // Capped: a subnormal b would make 1/b infinite, and 0·∞ a NaN at the band's edge.
        inverse_band_per_j_(band_j > 0.0 ? std::min(1.0 / band_j, std::numeric_limits<double>::max()) : 0.0),
        profile_(profile) {}
  /// σ(level_j) ∈ [0, 1].
  double operator()(double level_j) const noexcept { return (*this)(level_j, band_offset(level_j)); }
  /// σ ∈ [0, 1] with the band's ends decided on level_j and the profile inside the band evaluated at
  /// band_offset_j, the offset from the profile's origin of a level tracked within a few units in the last
  /// place of level_j (EnergyTank says why): 0 once level_j <= ε and 1 at or above ε + b whatever
  /// band_offset_j is, so b = 0 is the hard switch on level_j exactly. With band_offset_j ==
  /// band_offset(level_j) it is σ(level_j).
  double operator()(double level_j, double band_offset_j) const noexcept {
    if (level_j <= threshold_j_) return 0.0;
    if (level_j >= top_j_) return 1.0;  // b = 0: every level above ε
    // The offset may sit a few ulps outside the band: each profile reads it as the nearer end.
    const double scaled = band_offset_j * inverse_band_per_j_;  // the cosine's x = depth − ½, or the depth
    if (profile_ == GateProfile::cosine) return cosine_band_profile_centered(scaled);
    return std::clamp(scaled, 0.0, 1.0);
  }
  /// level_j − the profile's origin [J]: the band's middle ε + b/2 for the cosine (whose polynomial is in
  /// depth − ½), ε for the linear profile. A tank computes the offset of its level before an interval off
  /// the tick's dependency chain and subtracts the interval's outflow from it: one subtraction on the chain.
  double band_offset(double level_j) const noexcept { return level_j - origin_j_; }

 private:
  double threshold_j_;
  double top_j_;
  double origin_j_;  // see band_offset()
  double inverse_band_per_j_;
  GateProfile profile_;
};

}  // namespace etank::tank::detail
