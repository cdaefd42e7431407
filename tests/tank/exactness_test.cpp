// The paper's exactness claim (Sec. III, after eq:defek): with the torque held constant over an interval,
// Δe = wᵀ(q_{k+1} − q_k) is the exact actuator work ∫ wᵀ q̇ dt, for any interval length T.
#include <gtest/gtest.h>

#include "tick_checked.hpp"

#include <cmath>
#include <vector>

#include "tank/energy_tank.hpp"

namespace etank::tank {
namespace {

// A smooth 2-DoF trajectory and its analytic velocity.
double q_of(int joint, double t) { return joint == 0 ? 0.7 * std::sin(1.3 * t) + 0.1 * t * t : std::cos(2.1 * t) * std::exp(-0.2 * t); }
double qdot_of(int joint, double t) {
  return joint == 0 ? 0.7 * 1.3 * std::cos(1.3 * t) + 0.2 * t
                    : -2.1 * std::sin(2.1 * t) * std::exp(-0.2 * t) - 0.2 * std::cos(2.1 * t) * std::exp(-0.2 * t);
}

// Composite Simpson integral of wᵀ q̇ over [t0, t1] with many panels: an independent computation.
double integrated_work(const std::vector<double>& w, double t0, double t1) {
  const int panels = 20000;
  const double h = (t1 - t0) / panels;
  auto power = [&](double t) { return w[0] * qdot_of(0, t) + w[1] * qdot_of(1, t); };
  double sum = power(t0) + power(t1);
  for (int i = 1; i < panels; ++i) sum += power(t0 + i * h) * (i % 2 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

TEST(EnergySampling, DeltaEEqualsIntegratedWorkForAnyIntervalLength) {
  const std::vector<double> w{3.0, -1.5};  // held constant over each interval
  for (double interval_s : {0.001, 0.02, 0.1, 0.5, 2.0}) {
    TankConfig config;
    config.initial_energy_j = 1e6;
    config.rule = UpdateRule::exact;  // signed, so negative work is checked as well
    EnergyTank tank(config);
    double accounted = 0.0, integrated = 0.0;
    for (int k = 0; k < 5; ++k) {
      const double t0 = 0.3 + k * interval_s, t1 = t0 + interval_s;
      const std::vector<double> q0{q_of(0, t0), q_of(1, t0)}, q1{q_of(0, t1), q_of(1, t1)};
      const double delta_e = energy_of(tank.update(w, q0, q1));
      const double reference = integrated_work(w, t0, t1);
      EXPECT_NEAR(delta_e, reference, 1e-9) << "T = " << interval_s << " s, interval " << k;
      accounted += delta_e;
      integrated += reference;
    }
    EXPECT_NEAR(1e6 - tank.level(), integrated, 1e-8) << "T = " << interval_s;
    EXPECT_NEAR(accounted, integrated, 1e-9);
  }
}

}  // namespace
}  // namespace etank::tank
