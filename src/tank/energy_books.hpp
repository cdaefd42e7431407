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
// smaller one is rounded by less than 2⁻⁶⁴ J ≈ 5.4e-20 J. Capacity: 2⁶² J in each book (std::overflow_error
// beyond — unreachable for any physical system, but never silent).
#include <cstdint>

namespace etank::tank {

class EnergyBooks {
 public:
  __extension__ typedef __int128 Quanta;  // GCC/Clang builtin; __extension__ keeps -Wpedantic builds quiet
  static constexpr double kQuantaPerJoule = 0x1p64;

  // Books an outflow of energy_j >= 0 [J] (rounded up to a whole quantum); returns the booked energy [J].
  double draw(double energy_j);
  // Books an inflow of energy_j >= 0 [J] (rounded down); returns the booked energy [J].
  double refill(double energy_j);

  double spent_j() const { return to_joules(spent_); }
  double refilled_j() const { return to_joules(refilled_); }
  double change_j() const { return to_joules(change_); }  // refilled − spent, one rounding

  Quanta spent_quanta() const { return spent_; }
  Quanta refilled_quanta() const { return refilled_; }
  Quanta change_quanta() const { return change_; }

  void reset() { spent_ = refilled_ = change_ = 0; }

  static double to_joules(Quanta quanta) { return static_cast<double>(quanta) / kQuantaPerJoule; }

 private:
  Quanta spent_ = 0;
  Quanta refilled_ = 0;
  Quanta change_ = 0;  // booked separately, not derived: the identity above checks the bookkeeping itself
};

}  // namespace etank::tank
