#include "tank/configured_tank.hpp"

#include <utility>

namespace etank::tank {
namespace {

std::variant<EnergyTank, MultiPortTank> make_tank(const TankConfig& config, std::vector<TankPort> ports,
                                                  double tick_period_s) {
  if (ports.empty()) return EnergyTank(config, tick_period_s);
  return MultiPortTank(config, std::move(ports), tick_period_s);
}

}  // namespace

ConfiguredTank::ConfiguredTank(const TankConfig& config, std::vector<TankPort> ports, double tick_period_s)
    : tank_(make_tank(config, std::move(ports), tick_period_s)),
      has_power_limit_(plain() ? config.power_limit_w.has_value() : multi()->has_power_limit()) {}

void ConfiguredTank::reset() noexcept {
  if (plain()) {
    plain()->reset();
  } else {
    multi()->reset();
  }
}

}  // namespace etank::tank
