#include "tank/multi_port_tank.hpp"

#include "tank/detail/tick_arithmetic.hpp"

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

MultiPortTank::MultiPortTank(const TankConfig& shared, std::vector<TankPort> ports, double tick_period_s)
    : config_(shared),
      level_gate_(shared.threshold_j, shared.smooth_band_j, shared.smooth_profile),
      level_j_(shared.initial_energy_j),
      band_offset_j_(level_gate_.band_offset(shared.initial_energy_j)) {
  validate(config_);
  charger_ = make_charger(config_, tick_period_s);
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

TickStatus MultiPortTank::refuse(TickStatus fault, std::span<double> out) noexcept {
  detail::zero_fill(out);
  return latch_.closed() ? TickStatus::fault_latched : latch_.latch(fault);
}

TankUpdate MultiPortTank::refuse_update(TickStatus fault) noexcept {
  return {latch_.closed() ? TickStatus::fault_latched : latch_.latch(fault), 0.0};
}

inline TickStatus MultiPortTank::scale_by_level(std::span<const double> v, std::span<double> v_bar) noexcept {
  if (latch_.closed()) [[unlikely]] return refuse(TickStatus::fault_latched, v_bar);
  if (limited_) [[unlikely]] return refuse(TickStatus::fault_velocity_required, v_bar);
  if (v.size() != v_bar.size()) [[unlikely]] return refuse(TickStatus::fault_size_mismatch, v_bar);
  if (!detail::all_finite(v)) [[unlikely]] return refuse(TickStatus::fault_nonfinite_torque, v_bar);
  const double factor = level_gate_(level_j_, band_offset_j_);
  detail::scale_torque(factor, v, v_bar);
  return factor > 0.0 ? TickStatus::ok : TickStatus::depleted;
}

TickStatus MultiPortTank::gate(std::span<const double> w, std::span<double> w_bar) noexcept {
  if (w.size() != dofs_ || w_bar.size() != dofs_) [[unlikely]] {
    return refuse(latch_.closed() ? TickStatus::fault_latched : TickStatus::fault_size_mismatch, w_bar);
  }
  return scale_by_level(w, w_bar);
}

TickStatus MultiPortTank::gate_by_level(std::span<const double> v, std::span<double> v_bar) noexcept {
  return scale_by_level(v, v_bar);
}

inline TickStatus MultiPortTank::compute_factors(std::span<const double> w, std::span<const double> qdot,
                                                 double& total_share) noexcept {
  if (w.size() != dofs_ || qdot.size() != dofs_) [[unlikely]] return TickStatus::fault_size_mismatch;
  const double level_factor = level_gate_(level_j_, band_offset_j_);
  // Pass 1: the ports' own factors and the total outflow they predict; pass 2 (the caller) applies the
  // total's share. No storage per call.
  double predicted_w = 0.0;  // Σ min(max(0, σ w_pᵀq̇_p), P_p) [W] (header)
  // Σ w_pᵀq̇_p before any factor: NaN/Inf anywhere in w or q̇ makes it non-finite, while the predicted
  // outflows alone would hide a NaN (max(0, NaN) is 0) and let it through to w̄.
  double ungated_power_w = 0.0;
  for (Port& port : ports_) {
    // w_pᵀq̇_p once: the port's limit and its predicted outflow both need it. Without a limit (+inf) the
    // factor is σ. In the books' order: with one port, the same factor as an EnergyTank.
    const double power_w = detail::dot_interleaved(slice(w, port), slice(qdot, port));
    port.factor = power_limited_factor(level_factor, power_w, port.limit_w);
    ungated_power_w += power_w;
    // The port's predicted power σ w_pᵀq̇_p, or its limit P_p when that binds (what α_p w_pᵀq̇_p is, to the
    // rounding of α_p), not α_p w_pᵀq̇_p itself: the total's division need not wait for the port's.
    const double level_power_w = level_factor * power_w;
    predicted_w += level_power_w <= port.limit_w ? std::max(0.0, level_power_w) : port.limit_w;
  }
  if (!std::isfinite(ungated_power_w) || !std::isfinite(predicted_w)) [[unlikely]] {
    return detail::classify_fault(
        {{w, TickStatus::fault_nonfinite_torque}, {qdot, TickStatus::fault_nonfinite_velocity}});
  }
  total_share = predicted_w > total_limit_w_ ? total_limit_w_ / predicted_w : 1.0;
  return TickStatus::ok;
}

TickStatus MultiPortTank::gate(std::span<const double> w, std::span<const double> qdot,
                               std::span<double> w_bar) noexcept {
  if (latch_.closed()) [[unlikely]] return refuse(TickStatus::fault_latched, w_bar);
  if (w_bar.size() != dofs_) [[unlikely]] return refuse(TickStatus::fault_size_mismatch, w_bar);
  double total_share = 1.0;
  const TickStatus status = compute_factors(w, qdot, total_share);
  if (status != TickStatus::ok) [[unlikely]] return refuse(status, w_bar);  // nothing written yet: w may alias
  bool passed = false;
  for (const auto& port : ports_) {
    const double factor = port.factor * total_share;  // exact when there is no total limit (share 1)
    detail::scale_torque(factor, slice(w, port), slice(w_bar, port));
    passed = passed || factor > 0.0;
  }
  return passed ? TickStatus::ok : TickStatus::depleted;
}

TickStatus MultiPortTank::gate_factors(std::span<const double> w, std::span<const double> qdot,
                                       std::span<double> factor_per_dof) noexcept {
  if (latch_.closed()) [[unlikely]] return refuse(TickStatus::fault_latched, factor_per_dof);
  if (factor_per_dof.size() != dofs_) [[unlikely]] return refuse(TickStatus::fault_size_mismatch, factor_per_dof);
  double total_share = 1.0;
  const TickStatus status = compute_factors(w, qdot, total_share);
  if (status != TickStatus::ok) [[unlikely]] return refuse(status, factor_per_dof);
  bool passed = false;
  for (const auto& port : ports_) {
    const double factor = port.factor * total_share;  // as gate() applies it
    std::ranges::fill(slice(factor_per_dof, port), factor);
    passed = passed || factor > 0.0;
  }
  return passed ? TickStatus::ok : TickStatus::depleted;
}

TankUpdate MultiPortTank::update_with_displacement(std::span<const double> w,
                                                   std::span<const double> displacement) noexcept {
  if (latch_.closed()) [[unlikely]] return refuse_update(TickStatus::fault_latched);
  if (w.size() != dofs_ || displacement.size() != dofs_) [[unlikely]] {
    return refuse_update(TickStatus::fault_size_mismatch);
  }
  return account(
      // The spans by value: in registers, not reloaded after each store to a port's scratch.
      [w, displacement](const Port& port) {
        return detail::dot_interleaved(slice(w, port), slice(displacement, port));
      },
      [&] {
        return detail::classify_fault(
            {{w, TickStatus::fault_nonfinite_torque}, {displacement, TickStatus::fault_nonfinite_displacement}});
      });
}

TankUpdate MultiPortTank::update(std::span<const double> w, std::span<const double> q_before,
                                 std::span<const double> q_after) noexcept {
  if (latch_.closed()) [[unlikely]] return refuse_update(TickStatus::fault_latched);
  if (w.size() != dofs_ || q_before.size() != dofs_ || q_after.size() != dofs_) [[unlikely]] {
    return refuse_update(TickStatus::fault_size_mismatch);
  }
  return account(
      [w, q_before, q_after](const Port& port) {
        const std::size_t first = port.first;
        return detail::sum_interleaved(port.dofs, [&](std::size_t i) {
          return w[first + i] * (q_after[first + i] - q_before[first + i]);  // as EnergyTank::update
        });
      },
      [&] {
        return detail::classify_fault({{w, TickStatus::fault_nonfinite_torque},
                                       {q_before, TickStatus::fault_nonfinite_position},
                                       {q_after, TickStatus::fault_nonfinite_position}});
      });
}

template <class PortWork, class FaultCause>
TankUpdate MultiPortTank::account(PortWork port_work, FaultCause fault_cause) noexcept {
  // Every port's work and outflow booking before anything is booked: a non-finite or absurd work leaves the
  // tank unchanged. The outflows are converted once each: booked in the port's books, and their sum in the
  // tank's once, so that the ports' books add up to the tank's exactly.
  double offered_j = 0.0;
  double outflow_j = 0.0;  // Σ of the ports' outflows as computed, for the band level (energy_tank.hpp)
  EnergyBooks::Booking drawn{0, 0.0};
  for (Port& port : ports_) {
    const double work_j = port_work(port);  // an EnergyTank's quanta
    port.work_j = work_j;
    if (!(std::fabs(work_j) <= EnergyBooks::kMaxBookingJ)) [[unlikely]] {
      return refuse_update(fault_cause());
    }
    if (work_j >= 0.0) {
      port.outflow = EnergyBooks::outflow_unchecked(work_j);
      drawn.quanta += port.outflow.quanta;
      drawn.joules += port.outflow.joules;
      outflow_j += work_j;
    } else {
      port.outflow = {0, 0.0};
      offered_j -= work_j;
    }
  }
  if (offered_j == 0.0 && !charger_.on()) {
    // The tank's books first: they check the capacity for every port's (each port's spent is a part of the
    // tank's), and the level does not wait for the ports' books. A sum past 2⁶² J books nothing anywhere.
    if (!books_.try_draw(drawn)) [[unlikely]] return refuse_update(TickStatus::fault_overflow);
    for (Port& port : ports_) port.books.draw_part(port.outflow);  // a port offering energy draws 0
    const double offset_before_j = level_gate_.band_offset(level_j_);
    level_j_ = config_.initial_energy_j + books_.change_j();
    band_offset_j_ = offset_before_j - outflow_j;
    return {TickStatus::ok, drawn.joules};
  }
  return account_with_refill(drawn, offered_j);  // with the charge, if recharging
}

TankUpdate MultiPortTank::account_with_refill(EnergyBooks::Booking drawn, double offered_j) noexcept {
  // What comes back: the shared rule decides on the total offered, with the level after this interval's
  // outflows, and the accepted energy is credited to the offering ports in port order. Everything is
  // converted and checked against the books' capacity before any book takes a quantum.
  if (!books_.can_draw(drawn)) [[unlikely]] return refuse_update(TickStatus::fault_overflow);
  const double level_after_outflows_j =
      config_.initial_energy_j + EnergyBooks::to_joules(books_.change_quanta() - drawn.quanta);
  double accepted_j = offered_j > 0.0 ? accepted_refill_j(config_, level_after_outflows_j, offered_j) : 0.0;
  EnergyBooks::Booking credited{0, 0.0};
  for (Port& port : ports_) {
    port.inflow = {0, 0.0};
    if (accepted_j <= 0.0 || port.work_j >= 0.0) continue;
    const double inflow_j = std::min(-port.work_j, accepted_j);
    accepted_j -= inflow_j;
    port.inflow = EnergyBooks::inflow_unchecked(inflow_j);  // <= −work_j <= 2⁶² J
    credited.quanta += port.inflow.quanta;
  }
  // The charger's share, from the level the ports' flows leave; in the tank's books only (header).
  const EnergyBooks::Booking charge = charger_.on()
                                          ? charger_.charge(books_.change_quanta() - drawn.quanta + credited.quanta)
                                          : EnergyBooks::Booking{0, 0.0};
  if (!books_.can_refill({credited.quanta + charge.quanta, 0.0})) [[unlikely]] {
    return refuse_update(TickStatus::fault_overflow);
  }
  books_.draw_part(drawn);  // checked above
  books_.refill_part(credited);
  books_.refill_part(charge);
  recharged_quanta_ += charge.quanta;
  double net_j = drawn.joules;
  for (Port& port : ports_) {
    port.books.draw_part(port.outflow);
    port.books.refill_part(port.inflow);
    net_j -= port.inflow.joules;
  }
  level_j_ = config_.initial_energy_j + books_.change_j();
  band_offset_j_ = level_gate_.band_offset(level_j_);
  return {TickStatus::ok, net_j};
}

void MultiPortTank::reset() noexcept {
  recharged_quanta_ = 0;
  level_j_ = config_.initial_energy_j;
  band_offset_j_ = level_gate_.band_offset(config_.initial_energy_j);
  books_.reset();
  for (auto& port : ports_) port.books.reset();
  latch_.reopen();
}

}  // namespace etank::tank
