#pragma once
// Helpers shared by the sim tests: building environments by config and stepping them with a policy.
#include <cstdint>
#include <memory>
#include <vector>

#include "stack/registry.hpp"
#include "core/policy.hpp"

namespace etank::testing_support {

inline stack::EnvConfig pendulum_config(core::TankMode mode, double initial_energy_j) {
  stack::EnvConfig config;
  config.name = "pendulum";
  config.tank_mode = mode;
  config.tank.initial_energy_j = initial_energy_j;
  return config;
}

// Applies a = sign(β̇) at full torque: pushes along the motion, pumping energy into the pendulum.
class EnergyPumpingPolicy final : public core::Policy {
 public:
  std::size_t action_size() const override { return 1; }
  void act(std::span<const double> observation, std::span<double> action) override {
    action[0] = observation[2] >= 0.0 ? 1.0 : -1.0;  // observation[2] = tanh β̇
  }
};

}  // namespace etank::testing_support
