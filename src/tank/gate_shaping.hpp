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
std::string_view to_string(GateProfile profile);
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
inline double cosine_band_profile_centered(double x) {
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
inline double cosine_band_profile(double depth) { return cosine_band_profile_centered(depth - 0.5); }

/// The band's interior: depth = (e − ε)/b ∈ (0, 1) → σ ∈ [0, 1]. Pure, never throws. Inline: it is on every
/// torque-loop tick inside the band.
inline double band_profile(double depth, GateProfile profile) {
  if (profile == GateProfile::linear) return depth;
  return cosine_band_profile(depth);
}

/// σ(e) above from the level, ε and b [J]. \pre band_j >= 0 (not checked here: validated with the tank's
/// config). Pure, never throws.
double level_gate_factor(double level_j, double threshold_j, double band_j, GateProfile profile);

/// σ(e) for a fixed ε, b and profile: 1/b computed once, so a tick costs a multiplication rather than a
/// division. Inline: it is on every torque-loop tick. Never throws, never allocates.
class LevelGate {
 public:
  /// ε and b [J]. \pre band_j >= 0, both finite (validated with the tank's config).
  LevelGate(double threshold_j, double band_j, GateProfile profile)
      : threshold_j_(threshold_j),
        top_j_(threshold_j + band_j),
        origin_j_(profile == GateProfile::cosine ? threshold_j + 0.5 * band_j : threshold_j),
        // Capped: a subnormal b would make 1/b infinite, and 0·∞ a NaN at the band's edge.
        inverse_band_per_j_(band_j > 0.0 ? std::min(1.0 / band_j, std::numeric_limits<double>::max()) : 0.0),
        profile_(profile) {}
  /// σ(level_j) ∈ [0, 1].
  double operator()(double level_j) const { return (*this)(level_j, band_offset(level_j)); }
  /// σ ∈ [0, 1] with the band's ends decided on level_j and the profile inside the band evaluated at
  /// band_offset_j, the offset from the profile's origin of a level tracked within a few units in the last
  /// place of level_j (EnergyTank says why): 0 once level_j <= ε and 1 at or above ε + b whatever
  /// band_offset_j is, so b = 0 is the hard switch on level_j exactly. With band_offset_j ==
  /// band_offset(level_j) it is σ(level_j).
  double operator()(double level_j, double band_offset_j) const {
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
  double band_offset(double level_j) const { return level_j - origin_j_; }

 private:
  double threshold_j_;
  double top_j_;
  double origin_j_;  // see band_offset()
  double inverse_band_per_j_;
  GateProfile profile_;
};

/// α above from σ ∈ [0, 1], the commanded torque w and the velocity q̇ at the interval's start (same size).
/// \pre max_power_w > 0, sizes equal (not checked). Pure, never throws.
double power_limited_factor(double level_factor, std::span<const double> w, std::span<const double> qdot,
                            double max_power_w);

/// The same from the power the ungated torque would draw, power_w = wᵀq̇ [W], for callers that need that
//// power anyway (its finiteness check, a port's predicted outflow): one dot product per tick instead of two.
inline double power_limited_factor(double level_factor, double power_w, double max_power_w) {
  if (power_w * level_factor <= max_power_w) return level_factor;
  return max_power_w / power_w;  // < level_factor, > 0
}

/// Σ product(i) over i < n in four interleaved partial sums: s_k = Σ_{i ≡ k (mod 4)} product(i) in index
/// order, then (s₀ + s₁) + (s₂ + s₃); each s_k starts from its first term (no 0.0 + x). Up to 3 terms this
/// is the plain index-order sum (a missing s_k adds nothing); from 4 on it rounds along another tree (the
/// same error bound, n·2⁻⁵³·Σ|termᵢ|). Why: the actuator work sits on the tick's level → σ → w̄ → wᵀΔq →
/// books → level chain inside a smooth band, and the power wᵀq̇ on the power limit's q̇ → α → w̄ → wᵀΔq
/// chain; at 7 DoF each is 3 additions deep instead of 6 or 7 (tank_bench). All of the tank's books take
/// their work in this one order (EnergyTank::update and update_with_displacement, a multi-port tank's
/// ports), so that one interval books the same quanta whichever call accounts it, and every power limit
/// its power (EnergyTank, each port), so that one port is an EnergyTank exactly. product(i) must be pure.
template <class Product>
inline double sum_interleaved(std::size_t n, Product product) {
  if (n < 4) {
    if (n == 0) return 0.0;
    double sum = product(0);
    for (std::size_t i = 1; i < n; ++i) sum += product(i);
    return sum;
  }
  double s0 = product(0), s1 = product(1), s2 = product(2), s3 = product(3);
  std::size_t i = 4;
  for (; i + 4 <= n; i += 4) {
    s0 += product(i);
    s1 += product(i + 1);
    s2 += product(i + 2);
    s3 += product(i + 3);
  }
  if (i < n) s0 += product(i);
  if (i + 1 < n) s1 += product(i + 1);
  if (i + 2 < n) s2 += product(i + 2);
  return (s0 + s1) + (s2 + s3);
}

/// aᵀb by sum_interleaved: the order of the tank's books (wᵀΔq) and of its power limits (wᵀq̇).
/// \pre b.size() >= a.size() (not checked).
inline double dot_interleaved(std::span<const double> a, std::span<const double> b) {
  return sum_interleaved(a.size(), [a, b](std::size_t i) { return a[i] * b[i]; });
}

/// Whether every entry is finite, in one pass without a branch per entry: v·0 is 0 for a finite v and NaN
/// otherwise. Callers look at the entries one by one only when it says no, to name the culprit. Never throws.
inline bool all_finite(std::span<const double> values) {
  double poison = 0.0;
  for (double value : values) poison += value * 0.0;
  return poison == 0.0;
}

/// w̄ = α·w, written so that α = 1 copies w and α = 0 writes +0.0 (not −0.0 for a negative w): the b = 0
/// gate is then the hard gate bit for bit. w and w_bar may alias. \pre w_bar.size() >= w.size() (not
/// checked). Never throws.
inline void scale_torque(double factor, std::span<const double> w, std::span<double> w_bar) {
  if (factor == 1.0) {
    for (std::size_t i = 0; i < w.size(); ++i) w_bar[i] = w[i];
  } else if (factor == 0.0) {
    for (std::size_t i = 0; i < w.size(); ++i) w_bar[i] = 0.0;
  } else {
    for (std::size_t i = 0; i < w.size(); ++i) w_bar[i] = factor * w[i];
  }
}

}  // namespace etank::tank
