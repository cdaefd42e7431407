#pragma once
// Exact energy books for a tank: what left it (ê), what came back (refills) and the level's change since e0,
// kept in fixed point — integer quanta of 2⁻⁶⁴ J in 128-bit integers — instead of running double sums.
//
// Why. A double level near e0 = 1e12 J moves in steps of 2⁻¹³ J ≈ 1.2e-4 J, so a level kept as a double (and
// any storage E + e built from it) carries a rounding error that grows with e0, whatever the physics does.
// Integer books have no rounding at all once an energy is booked, so
//   change_quanta() + spent_quanta() − refilled_quanta() == 0          exactly, at every step,
// and the level's change since e0 (level_change_j()) is as exact at e0 = 1e12 J as at e0 = 1 J.
//
// Booking. An energy is converted to quanta once, rounded towards the side that keeps passivity: an outflow
// up (the tank is never charged less than the work that left it), an inflow down (never credited more than
// came back). Any double energy >= 2⁻¹² J converts without rounding (its last bit is worth >= 2⁻⁶⁴ J); a
// smaller one is rounded by less than 2⁻⁶⁴ J ≈ 5.4e-20 J. Capacity: 2⁶² J in each book — unreachable for any
// physical system, but never silent: the tanks' tick uses the noexcept calls (try_draw, try_refill), which
// refuse a booking past it and book nothing (the tank then latches fault_overflow); the throwing calls
// (draw, refill) are for books used alone.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace etank::tank {

/// The three books of one tank (or one port). All members are inline and never allocate; only draw(),
/// refill(), outflow() and inflow() throw (std::overflow_error, for an energy that cannot be booked or past
/// the capacity of 2⁶² J).
class EnergyBooks {
 public:
  /// An energy in units of 2⁻⁶⁴ J.
  __extension__ typedef __int128 Quanta;  // GCC/Clang builtin; __extension__ keeps -Wpedantic builds quiet
  static constexpr double kQuantaPerJoule = 0x1p64;  ///< 2⁶⁴ quanta per joule
  static constexpr double kMaxBookingJ = 0x1p62;     ///< the largest energy one booking takes [J]

  /// An energy converted to quanta once, so that the same energy can be booked in several books (a port's
  /// and its tank's) with one conversion and the same rounding in each.
  struct Booking {
    Quanta quanta;
    double joules;  // the booked energy [J], exact
  };
  /// energy_j >= 0 [J] as an outflow (rounded up) or an inflow (rounded down). \throws std::overflow_error
  /// for a negative, non-finite or absurd (> 2⁶² J) energy.
  static Booking outflow(double energy_j) {
    if (!bookable(energy_j)) refuse(energy_j);
    return outflow_unchecked(energy_j);
  }
  static Booking inflow(double energy_j) {
    if (!bookable(energy_j)) refuse(energy_j);
    return inflow_unchecked(energy_j);
  }
  /// Whether energy_j [J] can be booked at all: 0 <= energy_j <= kMaxBookingJ (false for NaN).
  static bool bookable(double energy_j) noexcept { return energy_j >= 0.0 && energy_j <= kMaxBookingJ; }
  /// outflow() and inflow() for an energy the caller has checked. \pre bookable(energy_j).
  static Booking outflow_unchecked(double energy_j) noexcept {
    Booking booking;
    booking.quanta = quanta_of(energy_j, /*round_up=*/true, booking.joules);
    return booking;
  }
  static Booking inflow_unchecked(double energy_j) noexcept {
    Booking booking;
    booking.quanta = quanta_of(energy_j, /*round_up=*/false, booking.joules);
    return booking;
  }
  /// Books a converted outflow (draw) or inflow (refill). \return its energy [J].
  /// \throws std::overflow_error past capacity.
  double draw(const Booking& booking) {
    spent_ += booking.quanta;
    change_ -= booking.quanta;
    if (spent_ > kBookCapacity) overflow();
    return booking.joules;
  }
  /// draw() for a book whose bookings are all booked, summed with others, in a larger book that has just
  /// drawn this one and checked its capacity (a multi-port tank's port: its spent never exceeds the tank's),
  /// so that this book cannot pass it: no check of its own, off the tick's dependency chain.
  void draw_part(const Booking& booking) noexcept {
    spent_ += booking.quanta;
    change_ -= booking.quanta;
  }
  /// The same for a refill: a part of an inflow that the larger book has just taken with try_refill().
  void refill_part(const Booking& booking) noexcept {
    refilled_ += booking.quanta;
    change_ += booking.quanta;
  }
  /// draw() and refill() for the tick: \return false, booking nothing, when the booking would pass the
  /// capacity (the books stay as they were); true once booked.
  [[nodiscard]] bool try_draw(const Booking& booking) noexcept {
    const Quanta spent = spent_ + booking.quanta;
    if (spent > kBookCapacity) [[unlikely]] return false;
    spent_ = spent;
    change_ -= booking.quanta;
    return true;
  }
  [[nodiscard]] bool try_refill(const Booking& booking) noexcept {
    const Quanta refilled = refilled_ + booking.quanta;
    if (refilled > kBookCapacity) [[unlikely]] return false;
    refilled_ = refilled;
    change_ += booking.quanta;
    return true;
  }
  /// Whether try_draw() / try_refill() would book `booking`, without booking it (for a caller that must
  /// check several books before it books any).
  bool can_draw(const Booking& booking) const noexcept { return spent_ + booking.quanta <= kBookCapacity; }
  bool can_refill(const Booking& booking) const noexcept { return refilled_ + booking.quanta <= kBookCapacity; }
  double refill(const Booking& booking) {
    refilled_ += booking.quanta;
    change_ += booking.quanta;
    if (refilled_ > kBookCapacity) overflow();
    return booking.joules;
  }

  /// Books an outflow of energy_j >= 0 [J] (rounded up to a whole quantum). \return the booked energy [J].
  /// \throws std::overflow_error for a negative, non-finite or absurd (> 2⁶² J) energy.
  double draw(double energy_j) { return draw(outflow(energy_j)); }
  /// Books an inflow of energy_j >= 0 [J] (rounded down). \return the booked energy [J].
  double refill(double energy_j) { return refill(inflow(energy_j)); }

  /// In joules, rounded to within one unit in the last place (exactly rounded below 0.5 J).
  double spent_j() const noexcept { return to_joules(spent_); }
  double refilled_j() const noexcept { return to_joules(refilled_); }  ///< [J]
  double change_j() const noexcept { return to_joules(change_); }      ///< refilled − spent [J]

  Quanta spent_quanta() const noexcept { return spent_; }        ///< exact, in quanta
  Quanta refilled_quanta() const noexcept { return refilled_; }  ///< exact, in quanta
  Quanta change_quanta() const noexcept { return change_; }      ///< exact: always refilled − spent

  void reset() noexcept { spent_ = refilled_ = change_ = 0; }  ///< every book empty

  /// Quanta to joules, rounded within one unit in the last place. Without the compiler's 128-bit
  /// conversions (library calls that would double the cost of a tank step).
  /// The split quanta = high·2⁶⁴ + low with a signed low ∈ [−2⁶³, 2⁶³) needs one signed conversion (an
  /// unsigned one is several instructions without AVX-512) and is odd: to_joules(−q) == −to_joules(q).
  static double to_joules(Quanta quanta) noexcept {
    const auto low = static_cast<std::int64_t>(quanta);  // the low 64 bits, two's complement
    const auto high = static_cast<std::int64_t>((quanta - low) >> 64);  // exact in a double below 2⁵³ J
    if (high == 0) return static_cast<double>(low) / kQuantaPerJoule;  // |quanta| < 2⁶³: one rounding
    return static_cast<double>(high) + static_cast<double>(low) / kQuantaPerJoule;
  }

 private:
  static constexpr Quanta kBookCapacity = static_cast<Quanta>(1) << 126;  // 2⁶² J
  [[noreturn]] static void overflow();
  [[noreturn]] static void refuse(double energy_j);
  // Whether 0 <= x < 2⁶³ is not an integer, from its bits: the mantissa bits below the binary point are not
  // all zero (none below for x >= 2⁵²; all of them, and the exponent, for x < 1: any x > 0 there).
  static bool has_fraction(double x) noexcept {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const int point = 1075 - static_cast<int>(bits >> 52);  // fraction bits in the 52-bit mantissa field
    const std::uint64_t below_point =
        point > 52 ? ~std::uint64_t{0} : (std::uint64_t{1} << std::max(point, 0)) - 1;
    return (bits & below_point) != 0;
  }
  // energy_j in quanta, rounded up or down; booked_j the same in joules (exact). \pre bookable(energy_j).
  static Quanta quanta_of(double energy_j, bool round_up, double& booked_j) noexcept {
    const double scaled = energy_j * kQuantaPerJoule;  // exact: a power of two
    if (scaled < 0x1p63) {
      // Truncation is floor for a non-negative value; one more quantum if rounding up lost a fraction.
      // (std::ceil would be a library call on baseline x86-64.) The fraction is read off scaled's bits, in
      // parallel with the truncation and without a branch: whether an outflow below 2⁻¹² J has one is as good
      // as random from tick to tick (e.g. inside a smooth band, where it changes in its last bits), and both a
      // mispredicted branch and the round trip int → double → compare sat on the tick's level → books → level
      // chain.
      auto whole = static_cast<std::int64_t>(scaled);
      if (round_up) whole += static_cast<std::int64_t>(has_fraction(scaled));
      booked_j = static_cast<double>(whole) / kQuantaPerJoule;
      return whole;
    }
    const double whole = scaled;  // >= 2⁶³: an integer already
    booked_j = energy_j;
    // whole = mantissa · 2^shift with a 53-bit integer mantissa and shift >= 11 here.
    const auto bits = std::bit_cast<std::uint64_t>(whole);
    const int shift = static_cast<int>((bits >> 52) & 0x7ff) - 1075;
    const std::uint64_t mantissa = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
    return static_cast<Quanta>(mantissa) << shift;
  }

  Quanta spent_ = 0;
  Quanta refilled_ = 0;
  Quanta change_ = 0;  // booked separately, not derived: the identity above checks the bookkeeping itself
};

}  // namespace etank::tank
