#pragma once
// How much of the commanded torque a tank lets through, as one factor α ∈ [0, 1] with w̄ = α·w:
// the product of the level's gate σ(e) and the power limit's share. Pure functions, no state, no allocation.
//
// Level gate σ(e), ε the threshold and b the band width [J]:
//   e <= ε           σ = 0   (depleted: eq:tanksCheck's side at equality, the one that keeps passivity)
//   e >= ε + b       σ = 1
//   in between       linear  σ = (e − ε) / b
//                    cosine  σ = ½(1 − cos(π (e − ε) / b))   (zero slope at both ends: no kink in w̄;
//                            computed by a polynomial within 2.3e-16 of it: cosine_band_profile below)
// With b = 0 the band is empty: σ = 1 while e > ε, else 0 — the paper's hard switch (eq:tanksCheck).
//
// Power limit, P_max [W] over the interval ahead of length T [s]. The energy that will leave through the
// port, w̄ᵀΔq, is known only at the interval's end. The factor is chosen at its start from the outflow
// predicted with the joint velocity q̇ held over the interval, Δq ≈ q̇ T:
//   α = σ                             if wᵀq̇ <= P_max / σ (in particular if wᵀq̇ <= 0)
//   α = P_max / (wᵀq̇)                 otherwise — the one factor that makes the predicted outflow α T wᵀq̇
//                                      equal P_max T.
// Bound this gives a sampled controller holding w̄ constant over the interval (the tank's exactness case):
//   w̄ᵀΔq − P_max T  <=  w̄ᵀ(Δq − q̇ T)  <=  ‖w̄‖ · ‖Δq − q̇ T‖  <=  ½ ‖w̄‖ a_max T²,
// a_max the largest joint acceleration norm inside the interval: exact when the velocity is constant, and
// otherwise exceeded by a term of second order in T (tests/tank/tank_variants_test.cpp checks it on a
// destabilised mass–spring–damper).
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string_view>

namespace etank::tank {

/// The shape of the smooth band's fade-out (formulas above).
enum class GateProfile { linear, cosine };

/// "linear" or "cosine". Never throws, never allocates.
std::string_view to_string(GateProfile profile) noexcept;
/// Parses "linear" or "cosine". \throws std::invalid_argument naming the accepted values.
GateProfile parse_gate_profile(std::string_view text);

/// The cosine profile ½(1 − cos(π·depth)) for depth ∈ [0, 1], without a call to cos: with x = depth − ½ it is
/// ½ + ½ sin(πx) = ½ + x·Q(x²), Q a degree-7 polynomial (Chebyshev interpolation of ½ sin(πx)/x on
/// x² ∈ [0, ¼]: its own error is below 9e-17; the constant term is the double nearest π/2, one unit above the
/// interpolant's, which makes the ends exact: 0 at depth 0, 1 at depth 1) evaluated by Estrin's scheme with x
/// multiplied in at the leaves, so that its latency is three multiply-adds deep rather than Horner's seven
/// and no product waits for the whole of Q: the profile sits on the level → σ → torque → books → level chain
/// of every tick inside the band. Measured: within 3.2e-16 of ½(1 − cos(π·depth)) over [0, 1] (a long-double
/// reference on 2²⁰ + 1 points, tests/tank/tank_variants_test.cpp; the std::cos formula is within 2.2e-16
/// of it), non-decreasing there, exactly ½ at depth ½; it differs from the std::cos formula of issue 18's
/// first version in the last bits only. This form takes x itself; outside [−½, ½] (a level a few ulps outside
/// the band) it is the nearer end, 0 below and 1 above. Pure, never throws.
inline double cosine_band_profile_centered(double x) noexcept {
  constexpr double c0 = 0x1.921fb54442d18p+0, c1 = -0x1.4abbce625bd83p+1, c2 = 0x1.466bc677522bdp+0,
                   c3 = -0x1.32d2cce1ea145p-2, c4 = 0x1.5078327046959p-5, c5 = -0x1.e30631bdf732dp-9,
                   c6 = 0x1.e89f6fe44fe7bp-13, c7 = -0x1.62903d02bb153p-17;
  // x² clamped at ¼: |x| > ½ gives ½ + x·Q(¼) = ½ + x, which the final clamp takes to the nearer end.
  const double t = std::min(x * x, 0.25);
  const double t2 = t * t;
  const double t4 = t2 * t2;
  const double low = x * (c0 + c1 * t) + (x * t2) * (c2 + c3 * t);
  const double high = (x * t4) * ((c4 + c5 * t) + (c6 + c7 * t) * t2);
  // Near the ends ½ ± x·Q cancels to a few units of 2⁻⁵³: the clamp keeps σ in [0, 1].
  return std::clamp(0.5 + (low + high), 0.0, 1.0);
}

/// The same of the depth ∈ [0, 1].
inline double cosine_band_profile(double depth) noexcept { return cosine_band_profile_centered(depth - 0.5); }

/// The band's interior: depth = (e − ε)/b ∈ (0, 1) → σ ∈ [0, 1]. Pure, never throws. Inline: it is on every
/// torque-loop tick inside the band.
inline double band_profile(double depth, GateProfile profile) noexcept {
  if (profile == GateProfile::linear) return depth;
  return cosine_band_profile(depth);
}

/// σ(e) above from the level, ε and b [J]. \pre band_j >= 0 (not checked here: validated with the tank's
/// config). Pure, never throws.
double level_gate_factor(double level_j, double threshold_j, double band_j, GateProfile profile) noexcept;

/// α above from σ ∈ [0, 1], the commanded torque w and the velocity q̇ at the interval's start (same size).
/// \pre max_power_w > 0, sizes equal (not checked). Pure, never throws.
double power_limited_factor(double level_factor, std::span<const double> w, std::span<const double> qdot,
                            double max_power_w) noexcept;

/// The same from the power the ungated torque would draw, power_w = wᵀq̇ [W], for callers that need that
/// power anyway (its finiteness check, a port's predicted outflow): one dot product per tick instead of two.
inline double power_limited_factor(double level_factor, double power_w, double max_power_w) noexcept {
  if (power_w * level_factor <= max_power_w) return level_factor;
  return max_power_w / power_w;  // < level_factor, > 0
}

}  // namespace etank::tank
