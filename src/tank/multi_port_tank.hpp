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
// Gate: the shared level's σ(e) (smooth band or hard switch) applies to every port. Power limits: each port
// may have its own P_p (its factor chosen as a single tank's, tank/gate_shaping.hpp), and the shared config's
// power_limit_w bounds the sum of the ports' predicted outflows Σ max(0, α_p T w_pᵀq̇_p): if that sum exceeds
// P_max T, every port's factor is multiplied by the one ratio that brings it to P_max T. The bound stated in
// gate_shaping.hpp holds for each port and for the sum.
//
// Books are exact (tank/energy_books.hpp): the ports' books add up to the tank's to the quantum. Nothing
// allocates after construction.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tank/energy_tank.hpp"

namespace etank::tank {

struct TankPort {
  std::string name;                     // non-empty, unique within the tank
  std::size_t dofs = 1;                 // >= 1: this port's entries in the torque vector
  std::optional<double> power_limit_w;  // P_p [W], finite, > 0
};

class MultiPortTank {
 public:
  // shared: e0, ε, rule, e_max, smooth band, refill stop and the total power limit. Throws
  // std::invalid_argument naming the field or port for an unusable config (no port, an empty or repeated
  // name, a port of 0 dofs, a bad limit, and everything validate(TankConfig) refuses).
  MultiPortTank(const TankConfig& shared, std::vector<TankPort> ports);

  std::size_t dofs() const { return dofs_; }
  std::size_t port_count() const { return ports_.size(); }
  const TankPort& port(std::size_t index) const { return ports_[index].config; }
  std::size_t port_index(std::string_view name) const;  // throws std::invalid_argument listing the ports
  double port_spent(std::size_t index) const { return ports_[index].books.spent_j(); }
  double port_refilled(std::size_t index) const { return ports_[index].books.refilled_j(); }
  const EnergyBooks& port_books(std::size_t index) const { return ports_[index].books; }

  // As EnergyTank::gate: σ(e) for every port; throws std::logic_error if any power limit is configured.
  bool gate(std::span<const double> w, std::span<double> w_bar) const;
  // With the power limits for the interval ahead (qdot: velocities at its start). Returns whether any
  // torque passed. Throws std::invalid_argument on size mismatch or non-finite input.
  bool gate(std::span<const double> w, std::span<const double> qdot, std::span<double> w_bar) const;
  double gate_factor() const;  // σ(e) of the shared level

  // Accounts one interval (torque held, displacement Δq); returns the net energy that left the tank [J].
  double update_with_displacement(std::span<const double> w, std::span<const double> displacement);

  double level() const { return level_j_; }
  double level_change_j() const { return books_.change_j(); }
  double spent() const { return books_.spent_j(); }
  double refilled() const { return books_.refilled_j(); }
  const EnergyBooks& books() const { return books_; }
  bool depleted() const { return level_j_ <= config_.threshold_j; }
  const TankConfig& config() const { return config_; }
  void reset();

 private:
  struct Port {
    TankPort config;
    std::size_t first = 0;  // index of its first entry in the torque vector
    EnergyBooks books;
    mutable double factor = 0.0;  // gate's scratch between its two passes (no storage per call)
  };
  // α_p before the total limit, and its predicted outflow power max(0, α_p w_pᵀq̇_p) [W].
  double port_factor(const Port& port, double level_factor, std::span<const double> w,
                     std::span<const double> qdot, double& predicted_power_w) const;
  void require_dofs(std::size_t size, const char* what) const;

  TankConfig config_;
  LevelGate level_gate_;
  std::vector<Port> ports_;
  std::size_t dofs_ = 0;
  EnergyBooks books_;
  double level_j_;
};

}  // namespace etank::tank
