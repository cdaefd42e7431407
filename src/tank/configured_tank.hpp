#pragma once
// The tank a configuration selects, behind one interface: the paper's single-port EnergyTank when no ports
// are given, a MultiPortTank (tank/multi_port_tank.hpp) when they are. A simulator or controller holds one of
// these and never asks which kind it has: the gate, the update and the books are the same calls, and the
// per-port books are simply empty for the plain tank.
//
// The plain tank is the EnergyTank itself (not a one-port MultiPortTank), so a configuration without ports
// keeps today's results bit for bit; a one-port tank gives the same results too (tested on rollouts).
//
// No allocation after construction, except when a call throws (the message is a std::string).
#include <cstddef>
#include <span>
#include <variant>
#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/multi_port_tank.hpp"
#include "tank/tank_ports.hpp"

namespace etank::tank {

class ConfiguredTank {
 public:
  /// ports empty: an EnergyTank of `config`; else a MultiPortTank with `config` shared by the ports.
  /// \throws std::invalid_argument as validate(TankConfig) and validate_ports().
  explicit ConfiguredTank(const TankConfig& config, std::vector<TankPort> ports = {});

  /// Named ports: 0 for the plain tank.
  std::size_t port_count() const { return multi() ? multi()->port_count() : 0; }
  /// \pre index < port_count() (not checked), as for the two accessors below.
  const TankPort& port(std::size_t index) const { return multi()->port(index); }
  double port_spent(std::size_t index) const { return multi()->port_spent(index); }  ///< [J]
  const EnergyBooks& port_books(std::size_t index) const { return multi()->port_books(index); }

  /// Whether the gate needs the joint velocity (a power limit of the tank or of any port).
  bool has_power_limit() const;

  /// σ(e) of the (shared) level, in [0, 1]. Never throws.
  double gate_factor() const { return plain() ? plain()->gate_factor() : multi()->gate_factor(); }
  /// w̄ = σ(e)·w. Every port shares σ, so w may be any vector scaled by the level's gate (a simulator's
  /// actuator controls). \throws std::invalid_argument on size mismatch or non-finite w; std::logic_error if
  /// has_power_limit() (use gate_factors).
  bool gate(std::span<const double> w, std::span<double> w_bar) const;
  /// The factor α applied to each entry of the torque vector for the interval ahead: the plain tank's one α
  /// on every entry, a ported tank's α_p on its port's slice. w, qdot [rad/s or m/s] and factor_per_dof of
  /// the same size (the ports' dofs for a ported tank). \return whether any factor is > 0.
  /// \throws std::invalid_argument on size mismatch or non-finite w or q̇.
  bool gate_factors(std::span<const double> w, std::span<const double> qdot,
                    std::span<double> factor_per_dof) const;

  /// As EnergyTank::update_with_displacement (ported: each port's slice booked in its books and the tank's).
  double update_with_displacement(std::span<const double> w, std::span<const double> displacement) {
    return plain() ? plain()->update_with_displacement(w, displacement)
                   : multi()->update_with_displacement(w, displacement);
  }

  double level() const { return plain() ? plain()->level() : multi()->level(); }  ///< e_k [J]
  double level_change_j() const { return books().change_j(); }                     ///< e_k − e0 [J], exact
  double spent() const { return books().spent_j(); }                               ///< ê_k [J]
  double refilled() const { return books().refilled_j(); }                         ///< [J]
  const EnergyBooks& books() const { return plain() ? plain()->books() : multi()->books(); }
  bool depleted() const { return plain() ? plain()->depleted() : multi()->depleted(); }  ///< e_k <= ε
  const TankConfig& config() const { return plain() ? plain()->config() : multi()->config(); }
  /// Back to e0 with every book empty. Never throws.
  void reset();

 private:
  const EnergyTank* plain() const { return std::get_if<EnergyTank>(&tank_); }
  EnergyTank* plain() { return std::get_if<EnergyTank>(&tank_); }
  const MultiPortTank* multi() const { return std::get_if<MultiPortTank>(&tank_); }
  MultiPortTank* multi() { return std::get_if<MultiPortTank>(&tank_); }

  std::variant<EnergyTank, MultiPortTank> tank_;
};

}  // namespace etank::tank
