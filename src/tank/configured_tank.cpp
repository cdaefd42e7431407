#include "tank/configured_tank.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace etank::tank {
namespace {

std::variant<EnergyTank, MultiPortTank> make_tank(const TankConfig& config, std::vector<TankPort> ports) {
  if (ports.empty()) return EnergyTank(config);
  return MultiPortTank(config, std::move(ports));
}

}  // namespace

ConfiguredTank::ConfiguredTank(const TankConfig& config, std::vector<TankPort> ports)
    : tank_(make_tank(config, std::move(ports))) {}

bool ConfiguredTank::has_power_limit() const {
  if (config().power_limit_w) return true;
  for (std::size_t i = 0; i < port_count(); ++i) {
    if (port(i).power_limit_w) return true;
  }
  return false;
}

bool ConfiguredTank::gate(std::span<const double> w, std::span<double> w_bar) const {
  if (plain()) return plain()->gate(w, w_bar);  // the paper's gate, exactly as an EnergyTank alone
  if (has_power_limit()) {
    throw std::logic_error("multi-port tank: a power limit needs the joint velocity: call gate_factors");
  }
  if (w.size() != w_bar.size()) {
    throw std::invalid_argument("multi-port tank: gated torque has " + std::to_string(w_bar.size()) +
                                " entries, torque has " + std::to_string(w.size()));
  }
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i])) throw std::invalid_argument("multi-port tank: torque[" + std::to_string(i) + "] is not finite");
  }
  // Every port shares σ(e) without a power limit: the same scaling as MultiPortTank::gate, on any vector.
  const double factor = multi()->gate_factor();
  scale_torque(factor, w, w_bar);
  return factor > 0.0;
}

bool ConfiguredTank::gate_factors(std::span<const double> w, std::span<const double> qdot,
                                  std::span<double> factor_per_dof) const {
  if (multi()) return multi()->gate_factors(w, qdot, factor_per_dof);
  if (factor_per_dof.size() != w.size()) {
    throw std::invalid_argument("energy tank: factor per dof has " + std::to_string(factor_per_dof.size()) +
                                " entries, torque has " + std::to_string(w.size()));
  }
  const double factor = plain()->gate_factor(w, qdot);
  std::fill(factor_per_dof.begin(), factor_per_dof.end(), factor);
  return factor > 0.0;
}

void ConfiguredTank::reset() {
  if (plain()) {
    plain()->reset();
  } else {
    multi()->reset();
  }
}

}  // namespace etank::tank
