// Properties of the no_refill tank over random torques and trajectories (rapidcheck).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <vector>

#include "tank/energy_tank.hpp"

namespace etank::tank {
namespace {

struct Step {
  std::vector<double> torque_nm;
  std::vector<double> displacement_rad;
};

// Values in a physically plausible range, built from integers so shrinking gives readable cases.
rc::Gen<double> bounded(double scale) {
  return rc::gen::map(rc::gen::inRange(-1000, 1001), [scale](int v) { return scale * v / 1000.0; });
}

rc::Gen<std::vector<Step>> trajectory(int dofs) {
  const auto step = rc::gen::build<Step>(
      rc::gen::set(&Step::torque_nm, rc::gen::container<std::vector<double>>(dofs, bounded(50.0))),
      rc::gen::set(&Step::displacement_rad, rc::gen::container<std::vector<double>>(dofs, bounded(0.2))));
  return rc::gen::container<std::vector<Step>>(step);
}

RC_GTEST_PROP(TankProperties, NoRefillLevelNeverRisesSpentNeverFallsAndTheyAddUpToE0, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const double e0 = *rc::gen::map(rc::gen::inRange(1, 100000), [](int v) { return v / 100.0; });
  const auto steps = *trajectory(dofs);
  TankConfig config;
  config.initial_energy_j = e0;
  EnergyTank tank(config);
  std::vector<double> gated(dofs);
  for (const auto& step : steps) {
    const double level_before = tank.level();
    const double spent_before = tank.spent();
    tank.gate(step.torque_nm, gated);
    tank.update_with_displacement(gated, step.displacement_rad);
    RC_ASSERT(tank.level() <= level_before);
    RC_ASSERT(tank.spent() >= spent_before);
    RC_ASSERT(std::abs(tank.level() + tank.spent() - e0) <= 1e-9 * (1.0 + tank.spent()));
  }
}

RC_GTEST_PROP(TankProperties, AfterDepletionEveryGatedTorqueIsZero, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const double eps = *rc::gen::map(rc::gen::inRange(0, 100), [](int v) { return v / 100.0; });
  const auto steps = *trajectory(dofs);
  TankConfig config;
  config.initial_energy_j = eps + 0.5;
  config.threshold_j = eps;
  EnergyTank tank(config);
  std::vector<double> gated(dofs);
  bool was_depleted = false;
  for (const auto& step : steps) {
    const bool open = tank.gate(step.torque_nm, gated);
    if (was_depleted) {
      RC_ASSERT(!open);
      for (double w : gated) RC_ASSERT(w == 0.0);
    }
    tank.update_with_displacement(gated, step.displacement_rad);
    was_depleted = was_depleted || tank.depleted();
  }
}

RC_GTEST_PROP(TankProperties, ExactRuleKeepsTheBookBalancedAndRespectsMaxEnergy, ()) {
  const int dofs = *rc::gen::inRange(1, 8);
  const auto steps = *trajectory(dofs);
  TankConfig config;
  config.initial_energy_j = 10.0;
  config.rule = UpdateRule::exact;
  config.max_energy_j = 12.0;
  EnergyTank tank(config);
  for (const auto& step : steps) {
    tank.update_with_displacement(step.torque_nm, step.displacement_rad);
    RC_ASSERT(tank.level() <= 12.0 + 1e-12);
    RC_ASSERT(std::abs(tank.level() - (10.0 - tank.spent() + tank.refilled())) <= 1e-9 * (1.0 + tank.spent()));
  }
}

}  // namespace
}  // namespace etank::tank
