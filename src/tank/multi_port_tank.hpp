#pragma once
// A tank with several named ports sharing one level — e.g. a Panda's seven joints and its gripper, or several
// tasks driven by one controller. The torque vector is the ports' vectors one after the other.
//
// Per interval, for each port p with its torque w_p and displacement Δq_p:
//   W_p = w_pᵀΔq_p                            the port's actuator work [J]
//   W_p >= 0   leaves the tank through port p (booked in port p's books and in the tank's)
//   W_p <  0   offered back; the shared refill rule (tank/energy_tank.hpp: exact rule, refill stop, e_max)
//              decides on the total offered, with the level after this interval's outflows, and the
//              accepted energy is credited to the offering ports in port order
// Each port's no_refill accounting is max(0, W_p): a port absorbing energy does not pay for another port's
// work (more conservative than one port over all joints, still passive). With one port the tank is exactly
// an EnergyTank of the same config.
//
// Gate: the shared level's σ(e) (smooth band or hard switch) applies to every port; inside a band, of the
// band level level_before − Σ outflows, as a single tank's (energy_tank.hpp). Power limits: each port
// may have its own P_p (its factor chosen as a single tank's, tank/gate_shaping.hpp), and the shared config's
// power_limit_w bounds the sum of the ports' predicted outflows Σ min(max(0, σ T w_pᵀq̇_p), P_p T) — each
// port's α_p T w_pᵀq̇_p, up to the rounding of α_p, taken in this form so that the total's division does not
// wait for the ports': if that sum exceeds P_max T, every port's factor is multiplied by the one ratio that
// brings it to P_max T. The bound stated in gate_shaping.hpp holds for each port and for the sum.
//
// Recharging (energy_tank.hpp): the charge of each tick, min(P_in·T, e_max − e) from the level after the
// ports' flows, is booked in the tank's books only — it comes through no port — so the ports' refills add up
// to the tank's minus recharged(), exactly.
//
// Books are exact (tank/energy_books.hpp): the ports' books add up to the tank's to the quantum. Nothing
// allocates after construction. The tick never throws: faults are statuses and latch, as an EnergyTank's
// (tank/energy_tank.hpp, tank/tick_status.hpp).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tank/detail/charger.hpp"
#include "tank/detail/fault_latch.hpp"
#include "tank/detail/level_gate.hpp"
#include "tank/energy_tank.hpp"
#include "tank/tank_ports.hpp"
#include "tank/tick_status.hpp"

namespace etank::tank {

/// Several ports sharing one level (rules above). Not thread-safe. Allocates only in its constructor and in
/// port_index() (and in the message of an exception); only they throw. The tick (gate, gate_by_level,
/// gate_factors, update, update_with_displacement) is noexcept and fails closed as an EnergyTank's
/// (tank/tick_status.hpp): on a fault every entry of the output is +0.0, nothing is booked, and the tank
/// latches until reset().
class MultiPortTank {
 public:
  /// shared: e0, ε, rule, e_max, smooth band, refill stop and the total power limit; ports in the order of
  /// their slices in the torque vector. \throws std::invalid_argument naming the field or port for an
  /// unusable config (no port, an empty or repeated name, a port of 0 dofs, a bad limit, and everything
  /// validate(TankConfig) refuses). tick_period_s: T [s], as EnergyTank's (needed by a recharge only).
  MultiPortTank(const TankConfig& shared, std::vector<TankPort> ports, double tick_period_s = 0.0);

  std::size_t dofs() const noexcept { return dofs_; }  ///< the torque vector's size: Σ ports' dofs
  std::size_t port_count() const noexcept { return ports_.size(); }
  /// \pre index < port_count() (not checked), as for every per-port accessor below.
  const TankPort& port(std::size_t index) const noexcept { return ports_[index].config; }
  /// The index of the port called `name`. \throws std::invalid_argument listing the ports.
  std::size_t port_index(std::string_view name) const;
  double port_spent(std::size_t index) const noexcept { return ports_[index].books.spent_j(); }  ///< [J]
  double port_refilled(std::size_t index) const noexcept { return ports_[index].books.refilled_j(); }  ///< [J]
  const EnergyBooks& port_books(std::size_t index) const noexcept { return ports_[index].books; }
  /// Whether the gate needs q̇: a power limit of the tank or of any port (fixed at construction).
  bool has_power_limit() const noexcept { return limited_; }

  /// As EnergyTank::gate: w̄ = σ(e)·w for every port, w and w_bar of dofs() entries (may be the same span).
  /// \return ok, depleted, or fault_size_mismatch, fault_nonfinite_torque, fault_velocity_required (any
  /// power limit needs q̇), fault_latched — then every entry of w_bar is +0.0.
  [[nodiscard]] TickStatus gate(std::span<const double> w, std::span<double> w_bar) noexcept;
  /// σ(e)·v for a vector v of any size (v and v_bar the same size): without power limits every port shares
  /// σ, so a simulator may scale its actuator controls with it. Faults as gate(w, w_bar).
  [[nodiscard]] TickStatus gate_by_level(std::span<const double> v, std::span<double> v_bar) noexcept;
  /// With the power limits for the interval ahead (qdot: velocities at its start [rad/s or m/s], dofs()
  /// entries like w and w_bar). \return as gate(w, w_bar), fault_nonfinite_velocity for a bad q̇ and
  /// fault_overflow for a predicted power that overflows.
  [[nodiscard]] TickStatus gate(std::span<const double> w, std::span<const double> qdot,
                                std::span<double> w_bar) noexcept;
  /// The factors that gate() applies, one per entry of the torque vector (each port's α_p over its slice),
  /// for callers that scale something else than the torque itself (a simulator's actuator controls).
  /// Checks, returns and latches as gate(w, qdot, w_bar); on a fault every factor is +0.0.
  [[nodiscard]] TickStatus gate_factors(std::span<const double> w, std::span<const double> qdot,
                                        std::span<double> factor_per_dof) noexcept;
  /// σ(e) of the shared level, in [0, 1]; 0 while a fault is latched.
  double gate_factor() const noexcept { return latch_.closed() ? 0.0 : level_gate_(level_j_, band_offset_j_); }

  /// Accounts one interval (torque w [N·m] held, displacement Δq [rad], dofs() entries each).
  /// \return the status (ok, or fault_size_mismatch, fault_nonfinite_torque, fault_nonfinite_displacement,
  /// fault_overflow, fault_latched: nothing booked in any book) and the net energy that left the tank [J].
  [[nodiscard]] TankUpdate update_with_displacement(std::span<const double> w,
                                                    std::span<const double> displacement) noexcept;
  /// The same from the positions before and after [rad or m] (Δq = q_after − q_before, in the books' order:
  /// the same quanta as update_with_displacement); fault_nonfinite_position for a bad q.
  [[nodiscard]] TankUpdate update(std::span<const double> w, std::span<const double> q_before,
                                  std::span<const double> q_after) noexcept;

  double level() const noexcept { return level_j_; }                    ///< e_k [J], shared by the ports
  double level_change_j() const noexcept { return books_.change_j(); }  ///< e_k − e0 [J], exact
  double spent() const noexcept { return books_.spent_j(); }            ///< ê_k [J]: Σ over the ports, exactly
  double refilled() const noexcept { return books_.refilled_j(); }      ///< accepted refills [J], recharge included
  double recharged() const noexcept { return EnergyBooks::to_joules(recharged_quanta_); }  ///< [J], part of refilled()
  EnergyBooks::Quanta recharged_quanta() const noexcept { return recharged_quanta_; }     ///< exact
  const EnergyBooks& books() const noexcept { return books_; }
  bool depleted() const noexcept { return level_j_ <= config_.threshold_j; }  ///< e_k <= ε
  const TankConfig& config() const noexcept { return config_; }
  /// The latched fault (the first since reset()), ok when none: while it is not ok every gate passes nothing.
  TickStatus fault() const noexcept { return latch_.cause(); }
  /// Faults latched since construction (reset() clears the latch, not the count).
  std::uint64_t fault_count() const noexcept { return latch_.count(); }
  /// Back to e0 with every book empty and the fault latch open.
  void reset() noexcept;

 private:
  // The tick's fields first: gate and update read them for every port, the name and the books less often.
  struct Port {
    std::size_t first = 0;  // index of its first entry in the torque vector
    std::size_t dofs = 0;
    double limit_w = kNoLimit;  // the limit its factor applies: its own, or with one port the tighter of its
                                // own and the total; +inf without one (the factor is then σ, no branch)
    double factor = 0.0;  // the gate's scratch between its two passes: its own factor (no storage per call)
    double work_j = 0.0;  // update's scratch between its passes: this interval's w_pᵀΔq_p [J]
    EnergyBooks::Booking outflow{0, 0.0};  // and its outflow's booking (0 when it offers energy back)
    EnergyBooks::Booking inflow{0, 0.0};   // the refill credited to it (account_with_refill's scratch)
    EnergyBooks books;
    TankPort config;
  };
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();
  // gate_by_level()'s body, inline into gate() too: one call per tick rather than two.
  [[gnu::always_inline]] inline TickStatus scale_by_level(std::span<const double> v, std::span<double> v_bar) noexcept;
  // Sets every port's own factor (σ and its port limit) in Port::factor and its total limit's share in
  // total_share (1 without one): a port's final factor is Port::factor · total_share. Checks w and q̇.
  // Inline into gate() and gate_factors(): one call fewer on every tick.
  [[gnu::always_inline]] inline TickStatus compute_factors(std::span<const double> w,
                                                           std::span<const double> qdot,
                                                           double& total_share) noexcept;
  // Both updates: port_work(port) is the port's w_pᵀΔq_p; fault_cause() names the input at fault, called on
  // that rare path only.
  template <class PortWork, class FaultCause>
  TankUpdate account(PortWork port_work, FaultCause fault_cause) noexcept;
  // account()'s end when some port offered energy back (offered_j > 0 [J]): the shared refill rule (header).
  TankUpdate account_with_refill(EnergyBooks::Booking drawn, double offered_j) noexcept;
  // A fault: zeroes `out` (every entry), latches (if still open); fault_latched if it already was.
  [[gnu::cold, gnu::noinline]] TickStatus refuse(TickStatus fault, std::span<double> out) noexcept;
  [[gnu::cold, gnu::noinline]] TankUpdate refuse_update(TickStatus fault) noexcept;  // books nothing
  // A port's entries of a whole vector, whose size was checked once: no check per slice.
  template <class T>
  static std::span<T> slice(std::span<T> whole, const Port& port) noexcept {
    return {whole.data() + port.first, port.dofs};
  }

  TankConfig config_;
  detail::LevelGate level_gate_;
  double total_limit_w_ = kNoLimit;  // config_.power_limit_w, unless one port applies it as its own
  bool limited_ = false;             // any power limit, the total's or a port's: gate() needs q̇
  std::vector<Port> ports_;
  std::size_t dofs_ = 0;
  EnergyBooks books_;
  double level_j_;
  double band_offset_j_;  // what a smooth band's profile reads (energy_tank.hpp: band level)
  detail::FaultLatch latch_;
  detail::Charger charger_;                   // off unless recharge_w > 0
  EnergyBooks::Quanta recharged_quanta_ = 0;  // the charger's part of books_.refilled_quanta()
};

}  // namespace etank::tank
