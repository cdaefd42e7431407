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
}

EnergyTank::EnergyTank(const TankConfig& config) : config_(config), level_j_(config.initial_energy_j) {
  validate(config_);
}

bool EnergyTank::gate(std::span<const double> w, std::span<double> w_bar) const {
  require_same_size(w.size(), w_bar.size(), "gated torque");
  // One pass: w·0 is 0 for finite w and NaN otherwise, so a single check at the end finds any bad entry.
  double poison = 0.0;
  for (double value : w) poison += value * 0.0;
  if (poison != 0.0) require_finite(w, "torque");  // names the culprit
  const bool open = !depleted();
  for (std::size_t i = 0; i < w.size(); ++i) w_bar[i] = open ? w[i] : 0.0;
  return open;
}

double EnergyTank::update(std::span<const double> w, std::span<const double> q_before,
                          std::span<const double> q_after) {
  require_same_size(w.size(), q_before.size(), "q_before");
  require_same_size(w.size(), q_after.size(), "q_after");
  double work_j = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) work_j += w[i] * (q_after[i] - q_before[i]);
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
  double work_j = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) work_j += w[i] * displacement[i];
  if (!std::isfinite(work_j)) {
    require_finite(w, "torque");
    require_finite(displacement, "displacement");
    fail("energy tank: actuator work overflows (" + number(work_j) + " J)");
  }
  return account(work_j);
}

double EnergyTank::account(double work_j) {
  if (work_j >= 0.0) {
    level_j_ -= work_j;
    spent_j_ += work_j;
    return work_j;
  }
  if (config_.rule == UpdateRule::no_refill) return 0.0;
  // Exact rule: negative actuator work flows back into the tank, saturated at e_max.
  double inflow_j = -work_j;
  if (config_.max_energy_j) inflow_j = std::max(0.0, std::min(inflow_j, *config_.max_energy_j - level_j_));
  level_j_ += inflow_j;
  refilled_j_ += inflow_j;
  return -inflow_j;
}

void EnergyTank::reset() {
  level_j_ = config_.initial_energy_j;
  spent_j_ = 0.0;
  refilled_j_ = 0.0;
}

}  // namespace etank::tank
