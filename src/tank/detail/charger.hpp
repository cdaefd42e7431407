#pragma once
// The charger of a recharging tank (tank/energy_tank.hpp: "recharging"): P_in·T per tick, up to e_max, on the
// exact books. Internal: EnergyTank and MultiPortTank hold one; off (a default-constructed one) it is never
// asked for a charge.
#include <algorithm>

#include "tank/energy_books.hpp"

namespace etank::tank::detail {

class Charger {
 public:
  Charger() = default;  ///< off
  /// P_in [W] > 0 over ticks of T [s] > 0, for a tank starting at e0 [J] and holding at most e_max [J].
  /// \pre validated (energy_tank.cpp): finite, e0 <= e_max <= 2⁶² J, P_in·T <= 2⁶² J.
  Charger(double recharge_w, double tick_period_s, double initial_energy_j, double max_energy_j) noexcept
      : per_tick_(EnergyBooks::inflow_unchecked(recharge_w * tick_period_s)),
        // e_max − e0 in quanta, rounded towards the smaller capacity (e_max down, e0 up): the exact level never
        // passes e_max.
        capacity_quanta_(std::max<EnergyBooks::Quanta>(
            0, EnergyBooks::inflow_unchecked(max_energy_j).quanta -
                   EnergyBooks::outflow_unchecked(initial_energy_j).quanta)) {}

  /// Whether it charges at all (P_in·T is at least one quantum, 2⁻⁶⁴ J).
  bool on() const noexcept { return per_tick_.quanta > 0; }
  /// The charge of one tick whose flows leave the level at e0 + change_after (quanta, exact):
  /// min(P_in·T, e_max − e), never negative, in quanta (rounded down: never more than P_in·T).
  EnergyBooks::Booking charge(EnergyBooks::Quanta change_after) const noexcept {
    const EnergyBooks::Quanta headroom = capacity_quanta_ - change_after;
    if (headroom >= per_tick_.quanta) return per_tick_;
    if (headroom <= 0) return {0, 0.0};
    return {headroom, EnergyBooks::to_joules(headroom)};
  }

 private:
  EnergyBooks::Booking per_tick_{0, 0.0};
  EnergyBooks::Quanta capacity_quanta_ = 0;  // the largest change since e0 the charge may reach
};

}  // namespace etank::tank::detail
