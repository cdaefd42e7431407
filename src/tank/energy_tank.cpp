#include "tank/energy_tank.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace etank::tank {
namespace {

std::string number(double value) {
  // std::to_string prints 6 decimals and hides small values; %g keeps the message honest.
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument(message); }

void require_same_size(std::size_t a, std::size_t b, const char* what) {
  if (a != b) {
    fail(std::string("energy tank: ") + what + " has " + std::to_string(b) + " entries, torque has " +
         std::to_string(a));
  }
}

void require_finite(std::span<const double> values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      fail(std::string("energy tank: ") + what + "[" + std::to_string(i) + "] is " + number(values[i]) +
           " (must be finite)");
    }
  }
}

}  // namespace

std::string_view to_string(UpdateRule rule) {
  return rule == UpdateRule::exact ? "exact" : "no_refill";
}

UpdateRule parse_update_rule(std::string_view text) {
  if (text == "no_refill") return UpdateRule::no_refill;
  if (text == "exact") return UpdateRule::exact;
  fail("unknown tank update rule '" + std::string(text) + "' (expected no_refill or exact)");
}

void validate(const TankConfig& c) {
  if (!std::isfinite(c.initial_energy_j) || c.initial_energy_j < 0.0) {
    fail("tank initial_energy_j = " + number(c.initial_energy_j) + ": must be a finite energy >= 0 J");
  }
  if (!std::isfinite(c.threshold_j) || c.threshold_j < 0.0) {
    fail("tank threshold_j = " + number(c.threshold_j) + ": must be a finite energy >= 0 J");
  }
  if (c.initial_energy_j <= c.threshold_j) {
    fail("tank initial_energy_j = " + number(c.initial_energy_j) + " must exceed threshold_j = " +
         number(c.threshold_j) + ": the tank would start depleted");
  }
  if (c.max_energy_j) {
    const double e_max = *c.max_energy_j;
    if (c.rule != UpdateRule::exact) {
      fail("tank max_energy_j = " + number(e_max) +
           " is only meaningful with the exact rule (no_refill never refills)");
    }
    if (!std::isfinite(e_max) || e_max < c.initial_energy_j) {
      fail("tank max_energy_j = " + number(e_max) + ": must be finite and >= initial_energy_j = " +
           number(c.initial_energy_j));
    }
  }
  if (!std::isfinite(c.smooth_band_j) || c.smooth_band_j < 0.0) {
    fail("tank smooth_band_j = " + number(c.smooth_band_j) + ": must be a finite energy >= 0 J");
  }
  if (c.power_limit_w && !(std::isfinite(*c.power_limit_w) && *c.power_limit_w > 0.0)) {
    fail("tank power_limit_w = " + number(*c.power_limit_w) + ": must be a finite power > 0 W");
  }
  if (c.refill_stop_j) {
    const double stop = *c.refill_stop_j;
    if (c.rule != UpdateRule::exact) {
      fail("tank refill_stop_j = " + number(stop) +
           " is only meaningful with the exact rule (no_refill never refills)");
    }
    if (!std::isfinite(stop) || stop <= c.threshold_j) {
      fail("tank refill_stop_j = " + number(stop) + ": must be finite and > threshold_j = " +
           number(c.threshold_j));
    }
    if (c.max_energy_j && stop > *c.max_energy_j) {
      fail("tank refill_stop_j = " + number(stop) + ": must be <= max_energy_j = " + number(*c.max_energy_j));
    }
  }
}

double accepted_refill_j(const TankConfig& c, double level_j, double offered_j) {
  if (c.rule == UpdateRule::no_refill) return 0.0;
  if (c.refill_stop_j && level_j >= *c.refill_stop_j) return 0.0;
  if (c.max_energy_j) return std::max(0.0, std::min(offered_j, *c.max_energy_j - level_j));
  return offered_j;
}

EnergyTank::EnergyTank(const TankConfig& config)
    : config_(config),
      level_gate_(config.threshold_j, config.smooth_band_j, config.smooth_profile),
      level_j_(config.initial_energy_j),
      band_offset_j_(level_gate_.band_offset(config.initial_energy_j)) {
  validate(config_);
}

namespace {
void require_finite_torque(std::span<const double> w) {
  if (!all_finite(w)) require_finite(w, "torque");  // names the culprit
}
}  // namespace

double EnergyTank::gate_factor() const {
  return level_gate_(level_j_, band_offset_j_);
}

double EnergyTank::gate_factor(std::span<const double> w, std::span<const double> qdot) const {
  require_same_size(w.size(), qdot.size(), "joint velocity");
  const double level_factor = gate_factor();
  if (!config_.power_limit_w || level_factor == 0.0) {
    require_finite_torque(w);
    return level_factor;
  }
  // One pass for the power and the finiteness check: any NaN/Inf in w or q̇ makes wᵀq̇ non-finite
  // (inf·0 is NaN), so the entries are looked at one by one only on that rare path, to name the culprit.
  const double power_w = dot_interleaved(w, qdot);
  if (!std::isfinite(power_w)) {
    require_finite(w, "torque");
    require_finite(qdot, "joint velocity");
    fail("energy tank: predicted power overflows (" + number(power_w) + " W)");
  }
  return power_limited_factor(level_factor, power_w, *config_.power_limit_w);
}

bool EnergyTank::gate(std::span<const double> w, std::span<double> w_bar) const {
  if (config_.power_limit_w) {
    throw std::logic_error("energy tank: a power limit needs the joint velocity: call gate(w, qdot, w_bar)");
  }
  require_same_size(w.size(), w_bar.size(), "gated torque");
  require_finite_torque(w);
  const double factor = gate_factor();
  scale_torque(factor, w, w_bar);
  return factor > 0.0;
}

bool EnergyTank::gate(std::span<const double> w, std::span<const double> qdot, std::span<double> w_bar) const {
  require_same_size(w.size(), w_bar.size(), "gated torque");
  const double factor = gate_factor(w, qdot);
  scale_torque(factor, w, w_bar);
  return factor > 0.0;
}

double EnergyTank::update(std::span<const double> w, std::span<const double> q_before,
                          std::span<const double> q_after) {
  require_same_size(w.size(), q_before.size(), "q_before");
  require_same_size(w.size(), q_after.size(), "q_after");
  // The books' order (gate_shaping.hpp): the same work as update_with_displacement(w, q_after − q_before).
  const double work_j =
      sum_interleaved(w.size(), [&](std::size_t i) { return w[i] * (q_after[i] - q_before[i]); });
  // Any NaN/Inf input makes the sum non-finite (inf·0 and inf−inf are NaN): check the rare path only.
  if (!std::isfinite(work_j)) {
    require_finite(w, "torque");
    require_finite(q_before, "q_before");
    require_finite(q_after, "q_after");
    fail("energy tank: actuator work overflows (" + number(work_j) + " J)");
  }
  return account(work_j);
}

double EnergyTank::update_with_displacement(std::span<const double> w, std::span<const double> displacement) {
  require_same_size(w.size(), displacement.size(), "displacement");
  const double work_j = dot_interleaved(w, displacement);  // the books' order (gate_shaping.hpp)
  if (!std::isfinite(work_j)) {
    require_finite(w, "torque");
    require_finite(displacement, "displacement");
    fail("energy tank: actuator work overflows (" + number(work_j) + " J)");
  }
  return account(work_j);
}

double EnergyTank::account(double work_j) {
  if (work_j >= 0.0) {
    // The band level (header), as its offset from the profile's origin: the exact level's offset before the
    // interval (off the tick's chain) minus the outflow, before the books' round trip.
    band_offset_j_ = level_gate_.band_offset(level_j_) - work_j;
    const double booked_j = books_.draw(work_j);
    level_j_ = config_.initial_energy_j + books_.change_j();
    return booked_j;
  }
  // Negative actuator work: what the refill rule accepts flows back into the tank.
  const double inflow_j = accepted_refill_j(config_, level_j_, -work_j);
  if (inflow_j == 0.0) {
    band_offset_j_ = level_gate_.band_offset(level_j_);
    return 0.0;
  }
  const double booked_j = books_.refill(inflow_j);
  level_j_ = config_.initial_energy_j + books_.change_j();
  band_offset_j_ = level_gate_.band_offset(level_j_);
  return -booked_j;
}

void EnergyTank::reset() {
  level_j_ = config_.initial_energy_j;
  band_offset_j_ = level_gate_.band_offset(config_.initial_energy_j);
  books_.reset();
}

}  // namespace etank::tank
