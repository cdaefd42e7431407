#include "tank/multi_port_tank.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace etank::tank {
namespace {

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

}  // namespace

MultiPortTank::MultiPortTank(const TankConfig& shared, std::vector<TankPort> ports)
    : config_(shared),
      level_gate_(shared.threshold_j, shared.smooth_band_j, shared.smooth_profile),
      level_j_(shared.initial_energy_j),
      band_offset_j_(level_gate_.band_offset(shared.initial_energy_j)) {
  validate(config_);
  try {
    validate_ports(ports);
  } catch (const std::invalid_argument& error) {
    fail(std::string("multi-port tank: ") + error.what());
  }
  ports_.reserve(ports.size());
  for (auto& port : ports) {
    Port entry;
    entry.first = dofs_;
    entry.dofs = port.dofs;
    dofs_ += port.dofs;
    entry.limit_w = port.power_limit_w.value_or(kNoLimit);
    entry.config = std::move(port);
    ports_.push_back(std::move(entry));
  }
  limited_ = config_.power_limit_w.has_value();
  for (const Port& port : ports_) limited_ = limited_ || port.config.power_limit_w.has_value();
  // One port applies the total as its own: the same factor as an EnergyTank's with the tighter limit.
  const double total_limit_w = config_.power_limit_w.value_or(kNoLimit);
  if (ports_.size() == 1) {
    ports_.front().limit_w = std::min(ports_.front().limit_w, total_limit_w);
  } else {
    total_limit_w_ = total_limit_w;
  }
}

std::size_t MultiPortTank::port_index(std::string_view name) const {
  std::string known;
  for (std::size_t i = 0; i < ports_.size(); ++i) {
    if (ports_[i].config.name == name) return i;
    known += (i ? ", " : "") + ports_[i].config.name;
  }
  fail("multi-port tank: no port '" + std::string(name) + "' (ports: " + known + ")");
}

void MultiPortTank::refuse_dofs(std::size_t size, const char* what) const {
  fail(std::string("multi-port tank: ") + what + " has " + std::to_string(size) + " entries, the ports have " +
       std::to_string(dofs_));
}

double MultiPortTank::gate_factor() const {
  return level_gate_(level_j_, band_offset_j_);
}

bool MultiPortTank::gate(std::span<const double> w, std::span<double> w_bar) const {
  if (limited_) {
    throw std::logic_error("multi-port tank: a power limit needs the joint velocity: call gate(w, qdot, w_bar)");
  }
  require_dofs(w.size(), "torque");
  require_dofs(w_bar.size(), "gated torque");
  if (!all_finite(w)) [[unlikely]] {  // then names the culprit
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (!std::isfinite(w[i])) fail("multi-port tank: torque[" + std::to_string(i) + "] is not finite");
    }
  }
  const double factor = gate_factor();
  scale_torque(factor, w, w_bar);
  return factor > 0.0;
}

inline double MultiPortTank::compute_factors(std::span<const double> w, std::span<const double> qdot) const {
  require_dofs(w.size(), "torque");
  require_dofs(qdot.size(), "joint velocity");
  const double level_factor = gate_factor();
  // Pass 1: the ports' own factors and the total outflow they predict; pass 2 (the caller) applies the
  // total's share. No storage per call.
  double predicted_w = 0.0;  // Σ min(max(0, σ w_pᵀq̇_p), P_p) [W] (header)
  // Σ w_pᵀq̇_p before any factor: NaN/Inf anywhere in w or q̇ makes it non-finite, while the predicted
  // outflows alone would hide a NaN (max(0, NaN) is 0) and let it through to w̄.
  double ungated_power_w = 0.0;
  for (const Port& port : ports_) {
    // w_pᵀq̇_p once: the port's limit and its predicted outflow both need it. Without a limit (+inf) the
    // factor is σ. In the books' order: with one port, the same factor as an EnergyTank.
    const double power_w = dot_interleaved(slice(w, port), slice(qdot, port));
    port.factor = power_limited_factor(level_factor, power_w, port.limit_w);
    ungated_power_w += power_w;
    // The port's predicted power σ w_pᵀq̇_p, or its limit P_p when that binds (what α_p w_pᵀq̇_p is, to the
    // rounding of α_p), not α_p w_pᵀq̇_p itself: the total's division need not wait for the port's.
    const double level_power_w = level_factor * power_w;
    predicted_w += level_power_w <= port.limit_w ? std::max(0.0, level_power_w) : port.limit_w;
  }
  if (!std::isfinite(ungated_power_w) || !std::isfinite(predicted_w)) [[unlikely]] {
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (!std::isfinite(w[i]) || !std::isfinite(qdot[i])) {
        fail("multi-port tank: torque or joint velocity [" + std::to_string(i) + "] is not finite");
      }
    }
    fail("multi-port tank: predicted power overflows");
  }
  return predicted_w > total_limit_w_ ? total_limit_w_ / predicted_w : 1.0;
}

bool MultiPortTank::gate(std::span<const double> w, std::span<const double> qdot, std::span<double> w_bar) const {
  require_dofs(w_bar.size(), "gated torque");
  const double total_share = compute_factors(w, qdot);
  bool passed = false;
  for (const auto& port : ports_) {
    const double factor = port.factor * total_share;  // exact when there is no total limit (share 1)
    scale_torque(factor, slice(w, port), slice(w_bar, port));
    passed = passed || factor > 0.0;
  }
  return passed;
}

bool MultiPortTank::gate_factors(std::span<const double> w, std::span<const double> qdot,
                                 std::span<double> factor_per_dof) const {
  require_dofs(factor_per_dof.size(), "factor per dof");
  const double total_share = compute_factors(w, qdot);
  bool passed = false;
  for (const auto& port : ports_) {
    const double factor = port.factor * total_share;  // as gate() applies it
    std::ranges::fill(slice(factor_per_dof, port), factor);
    passed = passed || factor > 0.0;
  }
  return passed;
}

double MultiPortTank::update_with_displacement(std::span<const double> w, std::span<const double> displacement) {
  require_dofs(w.size(), "torque");
  require_dofs(displacement.size(), "displacement");
  // Every port's work and outflow booking before anything is booked: a non-finite or absurd work leaves the
  // tank unchanged. The outflows are converted once each: booked in the port's books, and their sum in the
  // tank's once, so that the ports' books add up to the tank's exactly.
  double offered_j = 0.0;
  double outflow_j = 0.0;  // Σ of the ports' outflows as computed, for the band level (energy_tank.hpp)
  EnergyBooks::Booking drawn{0, 0.0};
  for (Port& port : ports_) {
    const double work_j = dot_interleaved(slice(w, port), slice(displacement, port));  // an EnergyTank's quanta
    port.work_j = work_j;
    if (!(std::fabs(work_j) <= std::numeric_limits<double>::max())) [[unlikely]] {
      fail("multi-port tank: actuator work of port '" + port.config.name + "' is not finite");
    }
    if (work_j >= 0.0) {
      port.outflow = EnergyBooks::outflow(work_j);
      drawn.quanta += port.outflow.quanta;
      drawn.joules += port.outflow.joules;
      outflow_j += work_j;
    } else {
      port.outflow = {0, 0.0};
      offered_j -= work_j;
    }
  }
  // The tank's books first: they check the capacity for every port's (each port's spent is a part of the
  // tank's), and the level does not wait for the ports' books.
  books_.draw(drawn);
  for (Port& port : ports_) port.books.draw_part(port.outflow);  // a port offering energy draws 0
  double net_j = drawn.joules;
  const double offset_before_j = level_gate_.band_offset(level_j_);
  level_j_ = config_.initial_energy_j + books_.change_j();
  if (offered_j == 0.0) {
    band_offset_j_ = offset_before_j - outflow_j;
    return net_j;
  }
  // Then what comes back: the shared rule decides on the total, credited in port order.
  double accepted_j = accepted_refill_j(config_, level_j_, offered_j);
  for (auto& port : ports_) {
    if (accepted_j <= 0.0) break;
    if (port.work_j >= 0.0) continue;
    const double inflow_j = std::min(-port.work_j, accepted_j);
    accepted_j -= inflow_j;
    const EnergyBooks::Booking booking = EnergyBooks::inflow(inflow_j);
    port.books.refill(booking);
    net_j -= books_.refill(booking);
  }
  level_j_ = config_.initial_energy_j + books_.change_j();
  band_offset_j_ = level_gate_.band_offset(level_j_);
  return net_j;
}

void MultiPortTank::reset() {
  level_j_ = config_.initial_energy_j;
  band_offset_j_ = level_gate_.band_offset(config_.initial_energy_j);
  books_.reset();
  for (auto& port : ports_) port.books.reset();
}

}  // namespace etank::tank
