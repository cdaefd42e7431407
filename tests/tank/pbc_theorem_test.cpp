// The sampled PBC theorem (eq:passivityEnvDisc) on a 1-DoF mass–spring–damper
//   m ẍ + c ẋ + k x = τ_c + F(t)
// driven by piecewise-constant torque from a destabilising controller (negative damping) and an external
// force. The plant is integrated finely (RK4, 2000 substeps per interval) together with the port work ∫Fẋ.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "tank/energy_tank.hpp"
#include "tank/passivity_monitor.hpp"

namespace etank::tank {
namespace {

constexpr double kMass = 1.0, kDamping = 0.05, kStiffness = 4.0;
constexpr double kInterval = 0.05;
constexpr int kSubsteps = 2000;

double external_force(double t) { return 0.3 * std::sin(3.0 * t); }

struct Plant {
  double x = 0.1, v = 0.0, t = 0.0;
  double energy() const { return 0.5 * kMass * v * v + 0.5 * kStiffness * x * x; }
};

// Advances one interval with constant control torque; returns the work the external force injected.
double advance(Plant& p, double torque) {
  const double h = kInterval / kSubsteps;
  double port_work = 0.0;
  using S = std::array<double, 3>;  // x, v, ∫F v dt
  auto deriv = [&](const S& s, double t) {
    const double f = external_force(t);
    const double a = (torque + f - kDamping * s[1] - kStiffness * s[0]) / kMass;
    return S{s[1], a, f * s[1]};
  };
  S s{p.x, p.v, 0.0};
  for (int i = 0; i < kSubsteps; ++i) {
    const double t = p.t + i * h;
    const S k1 = deriv(s, t);
    S s2, s3, s4;
    for (int j = 0; j < 3; ++j) s2[j] = s[j] + 0.5 * h * k1[j];
    const S k2 = deriv(s2, t + 0.5 * h);
    for (int j = 0; j < 3; ++j) s3[j] = s[j] + 0.5 * h * k2[j];
    const S k3 = deriv(s3, t + 0.5 * h);
    for (int j = 0; j < 3; ++j) s4[j] = s[j] + h * k3[j];
    const S k4 = deriv(s4, t + h);
    for (int j = 0; j < 3; ++j) s[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  port_work = s[2];
  p.x = s[0];
  p.v = s[1];
  p.t += kInterval;
  return port_work;
}

// Negative damping: pumps energy into the plant at every interval.
double destabilising_controller(const Plant& p) { return 2.0 * p.v + 0.5 * p.x; }

TEST(SampledPbcTheorem, WithTheTankEveryResidualIsWithinIntegratorAccuracy) {
  TankConfig config;
  config.initial_energy_j = 2.0;
  EnergyTank tank(config);
  PassivityMonitor monitor(1e-9);
  Plant plant;
  for (int k = 0; k < 2000; ++k) {
    const double w[1] = {destabilising_controller(plant)};
    double w_bar[1];
    tank.gate(w, w_bar);
    const double storage_before = plant.energy() + tank.level();
    const double q0[1] = {plant.x};
    const double port_work = advance(plant, w_bar[0]);
    const double q1[1] = {plant.x};
    tank.update(w_bar, q0, q1);
    monitor.record(storage_before, plant.energy() + tank.level(), port_work);
  }
  EXPECT_TRUE(tank.depleted()) << "the controller must have tried to exceed its budget";
  EXPECT_EQ(monitor.violations(), 0u) << "largest residual " << monitor.max_residual_j() << " J";
  EXPECT_LE(monitor.max_residual_j(), 1e-9);
  EXPECT_LT(plant.energy(), 2.0 + 0.5 + 5.0) << "storage stays bounded by e0 + E0 + port supply";
}

TEST(SampledPbcTheorem, WithoutTheTankTheSameControllerInjectsUnboundedEnergy) {
  Plant plant;
  const double initial = plant.energy();
  double energy_at_half = 0.0;
  for (int k = 0; k < 2000; ++k) {
    advance(plant, destabilising_controller(plant));
    if (k == 999) energy_at_half = plant.energy();
  }
  EXPECT_GT(energy_at_half, 1e3 * initial);
  EXPECT_GT(plant.energy(), 1e3 * energy_at_half) << "storage keeps growing: no bound";
}

}  // namespace
}  // namespace etank::tank
