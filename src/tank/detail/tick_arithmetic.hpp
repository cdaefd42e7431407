#pragma once
// The arithmetic of a tank's tick, shared by EnergyTank, MultiPortTank and ConfiguredTank: the one summation
// order of the books and the power limits, the finiteness check and the torque's scaling. Internal: not part
// of the API (installed only because the tanks' headers and inline calls use it). Pure, noexcept, no
// allocation.
#include <cstddef>
#include <span>

namespace etank::tank::detail {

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
inline double sum_interleaved(std::size_t n, Product product) noexcept {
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
inline double dot_interleaved(std::span<const double> a, std::span<const double> b) noexcept {
  return sum_interleaved(a.size(), [a, b](std::size_t i) { return a[i] * b[i]; });
}

/// Whether every entry is finite, in one pass without a branch per entry: v·0 is 0 for a finite v and NaN
/// otherwise. A tank calls it on its rare fault path only, to name the input at fault.
inline bool all_finite(std::span<const double> values) noexcept {
  double poison = 0.0;
  for (double value : values) poison += value * 0.0;
  return poison == 0.0;
}

/// w̄ = α·w, written so that α = 1 copies w and α = 0 writes +0.0 (not −0.0 for a negative w): the b = 0
/// gate is then the hard gate bit for bit. w and w_bar may alias. \pre w_bar.size() >= w.size() (not
/// checked).
inline void scale_torque(double factor, std::span<const double> w, std::span<double> w_bar) noexcept {
  if (factor == 1.0) {
    for (std::size_t i = 0; i < w.size(); ++i) w_bar[i] = w[i];
  } else if (factor == 0.0) {
    for (std::size_t i = 0; i < w.size(); ++i) w_bar[i] = 0.0;
  } else {
    for (std::size_t i = 0; i < w.size(); ++i) w_bar[i] = factor * w[i];
  }
}

/// The fail-closed output: +0.0 (never −0.0) in every entry of `out`, whatever size it has — a span's
/// entries are its own memory, so all of them can be written safely even when the size is the fault.
inline void zero_fill(std::span<double> out) noexcept {
  for (double& value : out) value = 0.0;
}

}  // namespace etank::tank::detail
