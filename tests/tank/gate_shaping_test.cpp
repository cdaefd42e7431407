// The tick's small helpers in tank/detail/tick_arithmetic.hpp: the books' summation order, the torque scaling, the
// finiteness check. Every tank's exactness rests on the first (one interval books the same quanta whichever
// call accounts it, one port is an EnergyTank bit for bit), and the b = 0 gate's equality with the hard
// gate on the second.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <vector>

#include "tank/detail/tick_arithmetic.hpp"
#include "tank/gate_shaping.hpp"

namespace etank::tank {
namespace {

using detail::all_finite;
using detail::dot_interleaved;
using detail::scale_torque;
using detail::sum_interleaved;

// The order detail/tick_arithmetic.hpp states, written out the plain way: s_k = Σ_{i ≡ k (mod 4)} term(i) in index
// order, each from its first term, then (s₀ + s₁) + (s₂ + s₃); below four terms the index-order sum.
double stated_order_sum(const std::vector<double>& terms) {
  const std::size_t n = terms.size();
  if (n == 0) return 0.0;
  if (n < 4) {
    double sum = terms[0];
    for (std::size_t i = 1; i < n; ++i) sum += terms[i];
    return sum;
  }
  double s[4] = {terms[0], terms[1], terms[2], terms[3]};
  for (std::size_t i = 4; i < n; ++i) s[i % 4] += terms[i];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Terms of mixed signs over 12 orders of magnitude: another summation order gives other last bits for most
// of them, so an implementation that summed in another order fails here.
std::vector<double> random_terms(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-20, 20);
  std::vector<double> terms(n);
  for (double& term : terms) term = std::ldexp(mantissa(rng), exponent(rng));
  return terms;
}

TEST(SumInterleaved, EverySizeSumsInTheStatedOrderBitForBit) {
  std::mt19937_64 rng(18);
  for (std::size_t n = 0; n <= 13; ++n) {
    for (int trial = 0; trial < 2000; ++trial) {
      const std::vector<double> terms = random_terms(rng, n);
      const double sum = sum_interleaved(n, [&terms](std::size_t i) { return terms[i]; });
      ASSERT_EQ(bits(sum), bits(stated_order_sum(terms))) << "n = " << n << ", trial " << trial;
    }
  }
}

TEST(SumInterleaved, TheDotProductIsTheSumOfItsProductsInThatOrder) {
  std::mt19937_64 rng(7);
  for (std::size_t n = 0; n <= 13; ++n) {
    const std::vector<double> a = random_terms(rng, n), b = random_terms(rng, n);
    std::vector<double> products(n);
    for (std::size_t i = 0; i < n; ++i) products[i] = a[i] * b[i];
    EXPECT_EQ(bits(dot_interleaved(a, b)), bits(stated_order_sum(products))) << "n = " << n;
  }
}

TEST(ScaleTorque, OneCopiesZeroWritesPositiveZeroOtherwiseMultiplies) {
  const std::vector<double> w = {-0.0, 1.5, -2.25, 3e-300, -7.0, 0.1, 1e300};
  std::vector<double> w_bar(w.size(), 42.0);
  scale_torque(1.0, w, w_bar);
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(bits(w_bar[i]), bits(w[i])) << i;  // −0.0 stays −0.0
  scale_torque(0.0, w, w_bar);
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(bits(w_bar[i]), bits(0.0)) << i;  // never −0.0
  scale_torque(0.375, w, w_bar);
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(bits(w_bar[i]), bits(0.375 * w[i])) << i;
}

TEST(ScaleTorque, GatesInPlaceAndLeavesTheEntriesAfterTheTorqueAlone) {
  std::vector<double> w = {1.0, -2.0, 3.0};
  scale_torque(1.0, w, w);
  EXPECT_EQ(w, (std::vector<double>{1.0, -2.0, 3.0}));
  scale_torque(0.5, w, w);
  EXPECT_EQ(w, (std::vector<double>{0.5, -1.0, 1.5}));
  std::vector<double> longer(5, 9.0);
  scale_torque(1.0, w, longer);  // w_bar may be longer: only w.size() entries are written
  EXPECT_EQ(longer, (std::vector<double>{0.5, -1.0, 1.5, 9.0, 9.0}));
  scale_torque(1.0, std::span<const double>{}, std::span<double>{});  // no entries: nothing to write
}

TEST(AllFinite, AnyNaNOrInfinityAnywhereIsFound) {
  std::vector<double> values = {0.0, -0.0, 1e308, -1e-310, 5.0, std::numeric_limits<double>::max(), 2.0};
  EXPECT_TRUE(all_finite(values));
  EXPECT_TRUE(all_finite(std::span<const double>{}));
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::vector<double> poisoned = values;
      poisoned[i] = bad;
      EXPECT_FALSE(all_finite(poisoned)) << "entry " << i << " = " << bad;
    }
  }
}

}  // namespace
}  // namespace etank::tank
