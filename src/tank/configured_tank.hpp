#pragma once
// The tank a configuration selects, behind one interface: the paper's single-port EnergyTank when no ports
// are given, a MultiPortTank (tank/multi_port_tank.hpp) when they are. A simulator or controller holds one of
// these and never asks which kind it has: the gate, the update and the books are the same calls, and the
// per-port books are simply empty for the plain tank.
//
// The plain tank is the EnergyTank itself (not a one-port MultiPortTank), so a configuration without ports
// keeps today's results bit for bit; a one-port tank gives the same results too (tested on rollouts).
//
// No allocation after construction; only the constructor throws. The tick is noexcept and fails closed
// (tank/tick_status.hpp).
#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/multi_port_tank.hpp"
#include "tank/tank_ports.hpp"
#include "tank/tick_status.hpp"

namespace etank::tank {

class ConfiguredTank {
 public:
  /// ports empty: an EnergyTank of `config`; else a MultiPortTank with `config` shared by the ports.
  /// tick_period_s: T [s], the interval each update accounts (needed by a recharge only: energy_tank.hpp).
  /// \throws std::invalid_argument as validate(TankConfig), validate_ports() and the tanks' constructors.
  explicit ConfiguredTank(const TankConfig& config, std::vector<TankPort> ports = {}, double tick_period_s = 0.0);

  /// Named ports: 0 for the plain tank.
  std::size_t port_count() const noexcept { return multi() ? multi()->port_count() : 0; }
  /// \pre index < port_count() (not checked), as for the two accessors below.
  const TankPort& port(std::size_t index) const noexcept { return multi()->port(index); }
  double port_spent(std::size_t index) const noexcept { return multi()->port_spent(index); }  ///< [J]
  const EnergyBooks& port_books(std::size_t index) const noexcept { return multi()->port_books(index); }

  /// Whether the gate needs the joint velocity (a power limit of the tank or of any port), fixed at
  /// construction: then gate() is fault_velocity_required and gate_factors() is the call to make.
  bool has_power_limit() const noexcept { return has_power_limit_; }

  /// σ(e) of the (shared) level, in [0, 1]; 0 while a fault is latched.
  double gate_factor() const noexcept { return plain() ? plain()->gate_factor() : multi()->gate_factor(); }
  /// w̄ = σ(e)·w. Every port shares σ, so w may be any vector scaled by the level's gate (a simulator's
  /// actuator controls), w_bar of its size (may be the same span). \return as EnergyTank::gate(w, w_bar):
  /// ok, depleted or a fault (fault_velocity_required if has_power_limit()); on a fault every entry of w_bar
  /// is +0.0 and the tank latches.
  [[nodiscard]] TickStatus gate(std::span<const double> w, std::span<double> w_bar) noexcept {
    return plain() ? plain()->gate(w, w_bar) : multi()->gate_by_level(w, w_bar);
  }
  /// The factor α applied to each entry of the torque vector for the interval ahead: the plain tank's one α
  /// on every entry, a ported tank's α_p on its port's slice. w, qdot [rad/s or m/s] and factor_per_dof of
  /// the same size (the ports' dofs for a ported tank). \return ok (some factor > 0), depleted, or a fault
  /// (every factor +0.0, the tank latched).
  [[nodiscard]] TickStatus gate_factors(std::span<const double> w, std::span<const double> qdot,
                                        std::span<double> factor_per_dof) noexcept {
    return plain() ? plain()->gate_factors(w, qdot, factor_per_dof)
                   : multi()->gate_factors(w, qdot, factor_per_dof);
  }

  /// As EnergyTank::update_with_displacement (ported: each port's slice booked in its books and the tank's).
  [[nodiscard]] TankUpdate update_with_displacement(std::span<const double> w,
                                                    std::span<const double> displacement) noexcept {
    return plain() ? plain()->update_with_displacement(w, displacement)
                   : multi()->update_with_displacement(w, displacement);
  }

  double level() const noexcept { return plain() ? plain()->level() : multi()->level(); }  ///< e_k [J]
  double level_change_j() const noexcept { return books().change_j(); }  ///< e_k − e0 [J], exact
  double spent() const noexcept { return books().spent_j(); }            ///< ê_k [J]
  double refilled() const noexcept { return books().refilled_j(); }      ///< [J], recharge included
  /// The recharge booked since reset() [J] (a part of refilled(); 0 without one).
  double recharged() const noexcept { return plain() ? plain()->recharged() : multi()->recharged(); }
  EnergyBooks::Quanta recharged_quanta() const noexcept {  ///< exact
    return plain() ? plain()->recharged_quanta() : multi()->recharged_quanta();
  }
  const EnergyBooks& books() const noexcept { return plain() ? plain()->books() : multi()->books(); }
  bool depleted() const noexcept { return plain() ? plain()->depleted() : multi()->depleted(); }  ///< e_k <= ε
  const TankConfig& config() const noexcept { return plain() ? plain()->config() : multi()->config(); }
  /// The latched fault, ok when none (tank/tick_status.hpp).
  TickStatus fault() const noexcept { return plain() ? plain()->fault() : multi()->fault(); }
  /// Faults latched since construction.
  std::uint64_t fault_count() const noexcept { return plain() ? plain()->fault_count() : multi()->fault_count(); }
  /// Back to e0 with every book empty and the fault latch open.
  void reset() noexcept;

 private:
  const EnergyTank* plain() const noexcept { return std::get_if<EnergyTank>(&tank_); }
  EnergyTank* plain() noexcept { return std::get_if<EnergyTank>(&tank_); }
  const MultiPortTank* multi() const noexcept { return std::get_if<MultiPortTank>(&tank_); }
  MultiPortTank* multi() noexcept { return std::get_if<MultiPortTank>(&tank_); }

  std::variant<EnergyTank, MultiPortTank> tank_;
  bool has_power_limit_;
};

}  // namespace etank::tank
