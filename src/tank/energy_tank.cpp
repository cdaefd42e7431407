#include "tank/energy_tank.hpp"

#include "tank/detail/tick_arithmetic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

namespace etank::tank {
namespace {

std::string number(double value) {
  // std::to_string prints 6 decimals and hides small values; %g keeps the message honest.
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

}  // namespace

std::string_view to_string(UpdateRule rule) noexcept {
  return rule == UpdateRule::exact ? "exact" : "no_refill";
}

UpdateRule parse_update_rule(std::string_view text) {
  if (text == "no_refill") return UpdateRule::no_refill;
  if (text == "exact") return UpdateRule::exact;
  fail("unknown tank update rule '" + std::string(text) + "' (expected no_refill or exact)");
}

TankConfigError::TankConfigError(std::string key, std::string value, std::string rule)
    : std::invalid_argument("tank " + key + " = " + value + " " + rule),
      key_(std::move(key)),
      value_(std::move(value)),
      rule_(std::move(rule)) {}

namespace {

[[noreturn]] void refuse_setting(const char* key, double value, const std::string& rule) {
  throw TankConfigError(key, number(value), rule);
}

}  // namespace

void validate(const TankConfig& c) {
  if (!std::isfinite(c.initial_energy_j) || c.initial_energy_j < 0.0) {
    refuse_setting("initial_energy_j", c.initial_energy_j, "must be a finite energy >= 0 J");
  }
  if (!std::isfinite(c.threshold_j) || c.threshold_j < 0.0) {
    refuse_setting("threshold_j", c.threshold_j, "must be a finite energy >= 0 J");
  }
  if (c.initial_energy_j <= c.threshold_j) {
    refuse_setting("initial_energy_j", c.initial_energy_j,
                   "must exceed threshold_j = " + number(c.threshold_j) + ": the tank would start depleted");
  }
  if (!std::isfinite(c.recharge_w) || c.recharge_w < 0.0) {
    refuse_setting("recharge_w", c.recharge_w, "must be a finite power >= 0 W");
  }
  const bool recharging = c.recharge_w > 0.0;
  if (recharging && !c.max_energy_j) {
    refuse_setting("recharge_w", c.recharge_w, "needs max_energy_j, the capacity e_max it recharges up to");
  }
  if (c.max_energy_j) {
    const double e_max = *c.max_energy_j;
    if (c.rule != UpdateRule::exact && !recharging) {
      refuse_setting("max_energy_j", e_max,
                     "is only meaningful with the exact rule or a recharge (no_refill never refills)");
    }
    if (recharging && !(e_max <= EnergyBooks::kMaxBookingJ)) {
      refuse_setting("max_energy_j", e_max, "must be <= 2^62 J with a recharge (the books' capacity)");
    }
    if (!std::isfinite(e_max) || e_max < c.initial_energy_j) {
      refuse_setting("max_energy_j", e_max,
                     "must be finite and >= initial_energy_j = " + number(c.initial_energy_j));
    }
  }
  if (!std::isfinite(c.smooth_band_j) || c.smooth_band_j < 0.0) {
    refuse_setting("smooth_band_j", c.smooth_band_j, "must be a finite energy >= 0 J");
  }
  if (c.power_limit_w && !(std::isfinite(*c.power_limit_w) && *c.power_limit_w > 0.0)) {
    refuse_setting("power_limit_w", *c.power_limit_w, "must be a finite power > 0 W");
  }
  if (c.refill_stop_j) {
    const double stop = *c.refill_stop_j;
    if (c.rule != UpdateRule::exact) {
      refuse_setting("refill_stop_j", stop, "is only meaningful with the exact rule (no_refill never refills)");
    }
    if (!std::isfinite(stop) || stop <= c.threshold_j) {
      refuse_setting("refill_stop_j", stop, "must be finite and > threshold_j = " + number(c.threshold_j));
    }
    if (c.max_energy_j && stop > *c.max_energy_j) {
      refuse_setting("refill_stop_j", stop, "must be <= max_energy_j = " + number(*c.max_energy_j));
    }
  }
}

double accepted_refill_j(const TankConfig& c, double level_j, double offered_j) noexcept {
  if (c.rule == UpdateRule::no_refill) return 0.0;
  if (c.refill_stop_j && level_j >= *c.refill_stop_j) return 0.0;
  if (c.max_energy_j) return std::max(0.0, std::min(offered_j, *c.max_energy_j - level_j));
  return offered_j;
}

detail::Charger make_charger(const TankConfig& config, double tick_period_s) {
  if (!(config.recharge_w > 0.0)) return {};
  if (!(std::isfinite(tick_period_s) && tick_period_s > 0.0)) {
    fail("tank recharge_w = " + number(config.recharge_w) + " needs the tick period T > 0 s at construction (got " +
         number(tick_period_s) + "): the interval each update accounts");
  }
  if (!EnergyBooks::bookable(config.recharge_w * tick_period_s)) {
    fail("tank recharge_w = " + number(config.recharge_w) + ": P_in·T beyond 2^62 J per tick");
  }
  return detail::Charger(config.recharge_w, tick_period_s, config.initial_energy_j, *config.max_energy_j);
}

EnergyTank::EnergyTank(const TankConfig& config, double tick_period_s)
    : config_(config),
      level_gate_(config.threshold_j, config.smooth_band_j, config.smooth_profile),
      level_j_(config.initial_energy_j),
      band_offset_j_(level_gate_.band_offset(config.initial_energy_j)) {
  validate(config_);
  charger_ = make_charger(config_, tick_period_s);
}

TickStatus EnergyTank::refuse(TickStatus fault, std::span<double> out) noexcept {
  detail::zero_fill(out);
  return latch_.closed() ? TickStatus::fault_latched : latch_.latch(fault);
}

TankUpdate EnergyTank::refuse_update(TickStatus fault) noexcept {
  return {latch_.closed() ? TickStatus::fault_latched : latch_.latch(fault), 0.0};
}

TickStatus EnergyTank::limited_factor(std::span<const double> w, std::span<const double> qdot,
                                      double& factor) const noexcept {
  if (w.size() != qdot.size()) [[unlikely]] return TickStatus::fault_size_mismatch;
  // One pass for the power and the finiteness check of both inputs (with or without a limit, as a
  // multi-port tank's): any NaN/Inf in w or q̇ makes wᵀq̇ non-finite (inf·0 is NaN), so the entries are looked
  // at one by one only on that rare path, to name the culprit.
  const double power_w = detail::dot_interleaved(w, qdot);
  if (!std::isfinite(power_w)) [[unlikely]] {
    return detail::classify_fault(
        {{w, TickStatus::fault_nonfinite_torque}, {qdot, TickStatus::fault_nonfinite_velocity}});
  }
  const double level_factor = this->level_factor();
  factor = config_.power_limit_w ? power_limited_factor(level_factor, power_w, *config_.power_limit_w)  // 0 at σ = 0
                                 : level_factor;
  return TickStatus::ok;
}

TickStatus EnergyTank::gate(std::span<const double> w, std::span<double> w_bar) noexcept {
  if (latch_.closed()) [[unlikely]] return refuse(TickStatus::fault_latched, w_bar);
  if (config_.power_limit_w) [[unlikely]] return refuse(TickStatus::fault_velocity_required, w_bar);
  if (w.size() != w_bar.size()) [[unlikely]] return refuse(TickStatus::fault_size_mismatch, w_bar);
  if (!detail::all_finite(w)) [[unlikely]] return refuse(TickStatus::fault_nonfinite_torque, w_bar);
  const double factor = level_factor();
  detail::scale_torque(factor, w, w_bar);
  return factor > 0.0 ? TickStatus::ok : TickStatus::depleted;
}

TickStatus EnergyTank::gate(std::span<const double> w, std::span<const double> qdot,
                            std::span<double> w_bar) noexcept {
  if (latch_.closed()) [[unlikely]] return refuse(TickStatus::fault_latched, w_bar);
  if (w.size() != w_bar.size()) [[unlikely]] return refuse(TickStatus::fault_size_mismatch, w_bar);
  double factor = 0.0;
  const TickStatus status = limited_factor(w, qdot, factor);
  if (status != TickStatus::ok) [[unlikely]] return refuse(status, w_bar);
  detail::scale_torque(factor, w, w_bar);
  return factor > 0.0 ? TickStatus::ok : TickStatus::depleted;
}

TickStatus EnergyTank::gate_factors(std::span<const double> w, std::span<const double> qdot,
                                    std::span<double> factor_per_dof) noexcept {
  if (latch_.closed()) [[unlikely]] return refuse(TickStatus::fault_latched, factor_per_dof);
  if (w.size() != factor_per_dof.size()) [[unlikely]] return refuse(TickStatus::fault_size_mismatch, factor_per_dof);
  double factor = 0.0;
  const TickStatus status = limited_factor(w, qdot, factor);
  if (status != TickStatus::ok) [[unlikely]] return refuse(status, factor_per_dof);
  std::fill(factor_per_dof.begin(), factor_per_dof.end(), factor);
  return factor > 0.0 ? TickStatus::ok : TickStatus::depleted;
}

TankUpdate EnergyTank::update(std::span<const double> w, std::span<const double> q_before,
                              std::span<const double> q_after) noexcept {
  if (latch_.closed()) [[unlikely]] return refuse_update(TickStatus::fault_latched);
  if (w.size() != q_before.size() || w.size() != q_after.size()) [[unlikely]] {
    return refuse_update(TickStatus::fault_size_mismatch);
  }
  // The books' order (detail/tick_arithmetic.hpp): the same work as update_with_displacement(w, q_after − q_before).
  const double work_j =
      detail::sum_interleaved(w.size(), [&](std::size_t i) { return w[i] * (q_after[i] - q_before[i]); });
  // Any NaN/Inf input makes the sum non-finite (inf·0 and inf−inf are NaN): one check, the culprit named on
  // the rare path. Beyond 2⁶² J no booking is possible (energy_books.hpp).
  if (!(std::fabs(work_j) <= EnergyBooks::kMaxBookingJ)) [[unlikely]] {
    return refuse_update(detail::classify_fault({{w, TickStatus::fault_nonfinite_torque},
                                                 {q_before, TickStatus::fault_nonfinite_position},
                                                 {q_after, TickStatus::fault_nonfinite_position}}));
  }
  return account(work_j);
}

TankUpdate EnergyTank::update_with_displacement(std::span<const double> w,
                                                std::span<const double> displacement) noexcept {
  if (latch_.closed()) [[unlikely]] return refuse_update(TickStatus::fault_latched);
  if (w.size() != displacement.size()) [[unlikely]] return refuse_update(TickStatus::fault_size_mismatch);
  const double work_j = detail::dot_interleaved(w, displacement);  // the books' order
  if (!(std::fabs(work_j) <= EnergyBooks::kMaxBookingJ)) [[unlikely]] {
    return refuse_update(detail::classify_fault(
        {{w, TickStatus::fault_nonfinite_torque}, {displacement, TickStatus::fault_nonfinite_displacement}}));
  }
  return account(work_j);
}

TankUpdate EnergyTank::account(double work_j) noexcept {
  if (charger_.on()) return account_recharging(work_j);
  if (work_j >= 0.0) {
    const EnergyBooks::Booking outflow = EnergyBooks::outflow_unchecked(work_j);  // |work_j| <= 2⁶² J
    if (!books_.try_draw(outflow)) [[unlikely]] return refuse_update(TickStatus::fault_overflow);
    // The band level (header), as its offset from the profile's origin: the exact level's offset before the
    // interval (off the tick's chain) minus the outflow, not the books' round trip.
    band_offset_j_ = level_gate_.band_offset(level_j_) - work_j;
    level_j_ = config_.initial_energy_j + books_.change_j();
    return {TickStatus::ok, outflow.joules};
  }
  // Negative actuator work: what the refill rule accepts flows back into the tank.
  const double inflow_j = accepted_refill_j(config_, level_j_, -work_j);
  if (inflow_j == 0.0) {
    band_offset_j_ = level_gate_.band_offset(level_j_);
    return {TickStatus::ok, 0.0};
  }
  const EnergyBooks::Booking inflow = EnergyBooks::inflow_unchecked(inflow_j);  // <= −work_j <= 2⁶² J
  if (!books_.try_refill(inflow)) [[unlikely]] return refuse_update(TickStatus::fault_overflow);
  level_j_ = config_.initial_energy_j + books_.change_j();
  band_offset_j_ = level_gate_.band_offset(level_j_);
  return {TickStatus::ok, -inflow.joules};
}

TankUpdate EnergyTank::account_recharging(double work_j) noexcept {
  // The interval's flow as account() books it, then the charge from the level it leaves; every booking is
  // converted and checked before any book takes a quantum (a fault books nothing).
  EnergyBooks::Booking outflow{0, 0.0};
  EnergyBooks::Booking inflow{0, 0.0};
  if (work_j >= 0.0) {
    outflow = EnergyBooks::outflow_unchecked(work_j);  // |work_j| <= 2⁶² J
  } else if (const double accepted_j = accepted_refill_j(config_, level_j_, -work_j); accepted_j > 0.0) {
    inflow = EnergyBooks::inflow_unchecked(accepted_j);  // <= −work_j
  }
  const EnergyBooks::Booking charge = charger_.charge(books_.change_quanta() - outflow.quanta + inflow.quanta);
  const EnergyBooks::Booking refill{inflow.quanta + charge.quanta, inflow.joules + charge.joules};
  if (!books_.can_draw(outflow) || !books_.can_refill(refill)) [[unlikely]] {
    return refuse_update(TickStatus::fault_overflow);
  }
  const bool booked = books_.try_draw(outflow) && books_.try_refill(refill);  // both checked just above
  (void)booked;
  recharged_quanta_ += charge.quanta;
  level_j_ = config_.initial_energy_j + books_.change_j();
  band_offset_j_ = level_gate_.band_offset(level_j_);  // re-anchored, as after any refill
  return {TickStatus::ok, outflow.joules - inflow.joules};
}

void EnergyTank::reset() noexcept {
  recharged_quanta_ = 0;
  level_j_ = config_.initial_energy_j;
  band_offset_j_ = level_gate_.band_offset(config_.initial_energy_j);
  books_.reset();
  latch_.reopen();
}

}  // namespace etank::tank
