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
// Books are exact (tank/energy_books.hpp): the ports' books add up to the tank's to the quantum. Nothing
// allocates after construction.
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/tank_ports.hpp"

namespace etank::tank {

/// Several ports sharing one level (rules above). Not thread-safe. Allocates only in its constructor and in
/// port_index() (and in the message of an exception); gate and update never do.
class MultiPortTank {
 public:
  /// shared: e0, ε, rule, e_max, smooth band, refill stop and the total power limit; ports in the order of
  /// their slices in the torque vector. \throws std::invalid_argument naming the field or port for an
  /// unusable config (no port, an empty or repeated name, a port of 0 dofs, a bad limit, and everything
  /// validate(TankConfig) refuses).
  MultiPortTank(const TankConfig& shared, std::vector<TankPort> ports);

  std::size_t dofs() const { return dofs_; }               ///< the torque vector's size: Σ ports' dofs
  std::size_t port_count() const { return ports_.size(); }
  /// \pre index < port_count() (not checked), as for every per-port accessor below.
  const TankPort& port(std::size_t index) const { return ports_[index].config; }
  /// The index of the port called `name`. \throws std::invalid_argument listing the ports.
  std::size_t port_index(std::string_view name) const;
  double port_spent(std::size_t index) const { return ports_[index].books.spent_j(); }        ///< [J]
  double port_refilled(std::size_t index) const { return ports_[index].books.refilled_j(); }  ///< [J]
  const EnergyBooks& port_books(std::size_t index) const { return ports_[index].books; }

  /// As EnergyTank::gate: w̄ = σ(e)·w for every port. \throws std::invalid_argument on size mismatch or
  /// non-finite w; std::logic_error if any power limit is configured (they need the velocity).
  bool gate(std::span<const double> w, std::span<double> w_bar) const;
  /// With the power limits for the interval ahead (qdot: velocities at its start [rad/s or m/s], dofs()
  /// entries like w and w_bar). \return whether any torque passed. \throws std::invalid_argument on size
  /// mismatch or non-finite w or q̇ (w_bar untouched).
  bool gate(std::span<const double> w, std::span<const double> qdot, std::span<double> w_bar) const;
  /// The factors that gate() applies, one per entry of the torque vector (each port's α_p over its slice),
  /// for callers that scale something else than the torque itself (a simulator's actuator controls).
  /// Checks as gate() does. \return whether any factor is > 0.
  bool gate_factors(std::span<const double> w, std::span<const double> qdot,
                    std::span<double> factor_per_dof) const;
  double gate_factor() const;  ///< σ(e) of the shared level, in [0, 1]; never throws

  /// Accounts one interval (torque w [N·m] held, displacement Δq [rad], dofs() entries each).
  /// \return the net energy that left the tank [J]. \throws std::invalid_argument on size mismatch or a
  /// non-finite port work (std::overflow_error past the books' capacity).
  double update_with_displacement(std::span<const double> w, std::span<const double> displacement);

  double level() const { return level_j_; }                    ///< e_k [J], shared by the ports
  double level_change_j() const { return books_.change_j(); }  ///< e_k − e0 [J], exact
  double spent() const { return books_.spent_j(); }            ///< ê_k [J]: Σ over the ports, exactly
  double refilled() const { return books_.refilled_j(); }      ///< accepted refills [J]
  const EnergyBooks& books() const { return books_; }
  bool depleted() const { return level_j_ <= config_.threshold_j; }  ///< e_k <= ε
  const TankConfig& config() const { return config_; }
  /// Back to e0 with every book empty. Never throws.
  void reset();

 private:
  // The tick's fields first: gate and update read them for every port, the name and the books less often.
  struct Port {
    std::size_t first = 0;  // index of its first entry in the torque vector
    std::size_t dofs = 0;
    double limit_w = kNoLimit;  // the limit its factor applies: its own, or with one port the tighter of its
                                // own and the total; +inf without one (the factor is then σ, no branch)
    mutable double factor = 0.0;  // gate's scratch between its two passes: its own factor (no storage per call)
    double work_j = 0.0;          // update's scratch between its passes: this interval's w_pᵀΔq_p [J]
    EnergyBooks::Booking outflow{0, 0.0};  // and its outflow's booking (0 when it offers energy back)
    EnergyBooks books;
    TankPort config;
  };
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();
  // Inline: three times per tick; the message is built out of line.
  void require_dofs(std::size_t size, const char* what) const {
    if (size != dofs_) [[unlikely]] refuse_dofs(size, what);
  }
  [[noreturn, gnu::cold]] void refuse_dofs(std::size_t size, const char* what) const;
  // Sets every port's own factor (σ and its port limit) in Port::factor and returns the total limit's share
  // (1 without one): a port's final factor is Port::factor · share. Checks w and q̇.
  // Inline into gate() and gate_factors(): one call fewer on every tick.
  [[gnu::always_inline]] inline double compute_factors(std::span<const double> w,
                                                     std::span<const double> qdot) const;
  // A port's entries of a whole vector, whose size was checked once: no check per slice.
  template <class T>
  static std::span<T> slice(std::span<T> whole, const Port& port) {
    return {whole.data() + port.first, port.dofs};
  }

  TankConfig config_;
  LevelGate level_gate_;
  double total_limit_w_ = kNoLimit;  // config_.power_limit_w, unless one port applies it as its own
  bool limited_ = false;             // any power limit, the total's or a port's: gate() needs q̇
  std::vector<Port> ports_;
  std::size_t dofs_ = 0;
  EnergyBooks books_;
  double level_j_;
  double band_offset_j_;  // what a smooth band's profile reads (energy_tank.hpp: band level)
};

}  // namespace etank::tank
