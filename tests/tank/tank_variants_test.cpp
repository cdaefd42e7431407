// The tank beyond the paper (issue 18): smooth gating, power limit, refill stop, several ports, exact books.
#include <gtest/gtest.h>

#include "tick_checked.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/multi_port_tank.hpp"

namespace etank::tank {
namespace {

TankConfig banded(double e0, double eps, double band, GateProfile profile) {
  TankConfig config;
  config.initial_energy_j = e0;
  config.threshold_j = eps;
  config.smooth_band_j = band;
  config.smooth_profile = profile;
  return config;
}

// Drains the tank by exactly `energy_j` with a 1-DoF step of 1 N·m.
void drain(EnergyTank& tank, double energy_j) {
  const double w[1] = {1.0}, dq[1] = {energy_j};
  energy_of(tank.update_with_displacement(w, dq));
}

TEST(SmoothGate, ProfilesFallFromOneToZeroThroughTheBand) {
  // ε = 1, b = 2: the band is [1, 3]. Levels are reached by draining from e0 = 4 in exact binary steps.
  for (GateProfile profile : {GateProfile::linear, GateProfile::cosine}) {
    EnergyTank tank(banded(4.0, 1.0, 2.0, profile));
    EXPECT_EQ(tank.gate_factor(), 1.0);
    drain(tank, 1.0);  // level 3: the band's top
    EXPECT_EQ(tank.gate_factor(), 1.0);
    drain(tank, 0.5);  // 2.5: depth 0.75
    const double expected = profile == GateProfile::linear ? 0.75 : 0.5 * (1.0 - std::cos(0.75 * std::numbers::pi));
    EXPECT_DOUBLE_EQ(tank.gate_factor(), expected);
    drain(tank, 0.5);  // 2.0: the middle, both profiles give one half
    EXPECT_DOUBLE_EQ(tank.gate_factor(), 0.5);
    const double w[2] = {2.0, -4.0};
    double w_bar[2];
    EXPECT_TRUE(passed(tank.gate(w, w_bar)));
    EXPECT_DOUBLE_EQ(w_bar[0], 1.0);
    EXPECT_DOUBLE_EQ(w_bar[1], -2.0);
    drain(tank, 1.0);  // 1.0 = ε: depleted, zero
    EXPECT_EQ(tank.gate_factor(), 0.0);
    EXPECT_FALSE(passed(tank.gate(w, w_bar)));
    EXPECT_EQ(w_bar[0], 0.0);
    EXPECT_FALSE(std::signbit(w_bar[1])) << "a zeroed torque is +0.0, as the hard gate writes";
  }
}

TEST(SmoothGate, CosineProfileHasZeroSlopeAtBothEndsLinearDoesNot) {
  const double h = 1e-6;
  EXPECT_LT(band_profile(h, GateProfile::cosine), 1e-10);
  EXPECT_GT(band_profile(1.0 - h, GateProfile::cosine), 1.0 - 1e-10);
  EXPECT_DOUBLE_EQ(band_profile(h, GateProfile::linear), h);
}

// The cosine band's polynomial (gate_shaping.hpp) against ½(1 − cos(π·depth)) in long double (64-bit
// mantissa: its own error is far below the bound) on a dense grid: the bound its header states, the exact
// ends and middle, and no step downwards (σ must not rise as the level falls).
TEST(SmoothGate, TheCosinePolynomialIsWithinItsStatedBoundOfTheCosineOverTheWholeBand) {
  const long points = 1L << 20;
  const long double pi = 3.141592653589793238462643383279502884L;
  long double largest_error = 0.0L;
  double previous = 0.0;
  for (long k = 0; k <= points; ++k) {
    const double depth = static_cast<double>(k) / static_cast<double>(points);
    const double sigma = cosine_band_profile(depth);
    const long double reference = 0.5L * (1.0L - std::cos(pi * static_cast<long double>(depth)));
    largest_error = std::max(largest_error, std::fabs(static_cast<long double>(sigma) - reference));
    ASSERT_GE(sigma, previous) << "depth " << depth;
    ASSERT_LE(sigma, 1.0);
    previous = sigma;
  }
  EXPECT_LE(largest_error, 3.2e-16L);
  EXPECT_EQ(cosine_band_profile(0.0), 0.0);
  EXPECT_EQ(cosine_band_profile(0.5), 0.5);
  EXPECT_EQ(cosine_band_profile(1.0), 1.0);
  EXPECT_EQ(band_profile(0.3, GateProfile::cosine), cosine_band_profile(0.3));
}

// The band level (energy_tank.hpp) is re-anchored to the exact books every interval, so its difference from
// the level does not grow with the number of ticks: 10⁶ irregular outflows inside a wide band at e0 = 1e6 J (the
// bench's case), each tick's factor within σ's slope times the stated 3 ulp(ε + b) + 2⁻⁶⁴ J of σ(level).
TEST(SmoothGate, TheBandLevelDoesNotDriftFromTheExactLevelOverAMillionTicks) {
  for (GateProfile profile : {GateProfile::linear, GateProfile::cosine}) {
    const TankConfig config = banded(1e6, 9e5, 2e5, profile);
    EnergyTank tank(config);
    const double slope_per_j = profile == GateProfile::linear ? 1.0 / 2e5 : std::numbers::pi / 2.0 / 2e5;
    double largest_difference = 0.0;
    for (int k = 0; k < 1'000'000; ++k) {
      const double w[2] = {1.0 + 1e-3 * (k % 7), 0.3}, dq[2] = {0.01 + 1e-9 * (k % 13), 1e-4 / 3.0};
      double w_bar[2];
      passed(tank.gate(w, w_bar));
      const double difference =
          std::fabs(tank.gate_factor() - level_gate_factor(tank.level(), 9e5, 2e5, profile));
      largest_difference = std::max(largest_difference, difference);
      energy_of(tank.update_with_displacement(w_bar, dq));
    }
    ASSERT_GT(tank.level(), 9e5 + 1e4) << "the case must stay inside the band";
    ASSERT_LT(tank.level(), 1e6 - 1e3) << "and must have moved through it";
    // ε + b = 1.1e6 J: ulp 2⁻³²; 1e-15 for the depth's own roundings (as the property test).
    EXPECT_LE(largest_difference, slope_per_j * (3 * 0x1p-32 + 0x1p-64) + 1e-15) << to_string(profile);
  }
}

TEST(PowerLimit, ScalesTheTorqueSoThatThePredictedPowerIsTheLimit) {
  TankConfig config;
  config.initial_energy_j = 100.0;
  config.power_limit_w = 3.0;
  EnergyTank tank(config);
  const double w[2] = {2.0, 1.0}, qdot[2] = {2.0, 2.0};  // wᵀq̇ = 6 W
  double w_bar[2];
  EXPECT_TRUE(passed(tank.gate(w, qdot, w_bar)));
  EXPECT_DOUBLE_EQ(w_bar[0], 1.0);
  EXPECT_DOUBLE_EQ(w_bar[1], 0.5);
  const double braking[2] = {-2.0, -1.0};  // negative power is never limited
  EXPECT_TRUE(passed(tank.gate(braking, qdot, w_bar)));
  EXPECT_EQ(w_bar[0], -2.0);
  EXPECT_EQ(w_bar[1], -1.0);
  EXPECT_EQ(tank.gate(w, w_bar), TickStatus::fault_velocity_required)
      << "a limit without the velocity cannot be applied: it fails closed";
  EXPECT_EQ(w_bar[0], 0.0);
  tank.reset();
  const double bad_qdot[2] = {NAN, 0.0};
  EXPECT_EQ(tank.gate(w, bad_qdot, w_bar), TickStatus::fault_nonfinite_velocity);
}

TEST(PowerLimit, ComposesWithTheSmoothBandAsTheSmallerFactor) {
  TankConfig config = banded(2.0, 0.0, 4.0, GateProfile::linear);  // σ = 0.5
  config.power_limit_w = 1.0;
  EnergyTank tank(config);
  const double qdot[1] = {1.0};
  double factor[1];
  const double small[1] = {1.0};  // σ·wᵀq̇ = 0.5 W <= 1 W: σ alone
  EXPECT_TRUE(passed(tank.gate_factors(small, qdot, factor)));
  EXPECT_DOUBLE_EQ(factor[0], 0.5);
  const double large[1] = {4.0};  // σ·wᵀq̇ = 2 W: limited to 1/4
  EXPECT_TRUE(passed(tank.gate_factors(large, qdot, factor)));
  EXPECT_DOUBLE_EQ(factor[0], 0.25);
}

TEST(RefillStop, RefillsAreRefusedWholeAtOrAboveTheStopAndSaturatedAtEmax) {
  TankConfig config;
  config.initial_energy_j = 10.0;
  config.rule = UpdateRule::exact;
  config.refill_stop_j = 8.0;
  config.max_energy_j = 12.0;
  EnergyTank tank(config);
  const double w[1] = {1.0};
  const double back[1] = {-1.0};
  EXPECT_EQ(energy_of(tank.update_with_displacement(w, back)), 0.0) << "level 10 >= stop 8: refused";
  EXPECT_EQ(tank.level(), 10.0);
  const double out[1] = {3.0};
  energy_of(tank.update_with_displacement(w, out));  // level 7 < 8
  const double far_back[1] = {-3.0};
  EXPECT_EQ(energy_of(tank.update_with_displacement(w, far_back)), -3.0) << "below the stop: accepted whole";
  EXPECT_EQ(tank.level(), 10.0) << "may end above the stop by one interval's refill";
  energy_of(tank.update_with_displacement(w, out));
  energy_of(tank.update_with_displacement(w, out));  // level 4
  const double huge_back[1] = {-20.0};
  EXPECT_EQ(energy_of(tank.update_with_displacement(w, huge_back)), -8.0) << "saturated at e_max = 12";
  EXPECT_EQ(tank.level(), 12.0);
  EXPECT_EQ(tank.refilled(), 11.0);
}

TEST(TankVariantConfig, InvalidValuesNameTheField) {
  auto message = [](const TankConfig& c) {
    try {
      validate(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  TankConfig c;
  c.smooth_band_j = -0.5;
  EXPECT_NE(message(c).find("smooth_band_j = -0.5"), std::string::npos) << message(c);
  c = TankConfig{};
  c.smooth_band_j = INFINITY;
  EXPECT_NE(message(c).find("smooth_band_j"), std::string::npos);
  c = TankConfig{};
  c.power_limit_w = 0.0;
  EXPECT_NE(message(c).find("power_limit_w = 0"), std::string::npos) << message(c);
  c = TankConfig{};
  c.refill_stop_j = 0.5;
  EXPECT_NE(message(c).find("only meaningful with the exact rule"), std::string::npos) << message(c);
  c.rule = UpdateRule::exact;
  c.refill_stop_j = 0.0;  // = ε
  EXPECT_NE(message(c).find("> threshold_j"), std::string::npos) << message(c);
  c.initial_energy_j = 2.0;
  c.max_energy_j = 3.0;
  c.refill_stop_j = 4.0;
  EXPECT_NE(message(c).find("<= max_energy_j"), std::string::npos) << message(c);
  c.refill_stop_j = 3.0;
  EXPECT_EQ(message(c), "(accepted)");
  EXPECT_EQ(parse_gate_profile("linear"), GateProfile::linear);
  EXPECT_EQ(parse_gate_profile("cosine"), GateProfile::cosine);
  EXPECT_THROW(parse_gate_profile("sine"), std::invalid_argument);
}

// Issue 19: the level's change since e0 must not carry the rounding of e0 itself.
TEST(ExactBooks, TheLevelChangeIsTheSameAtE0OneAndE0OneTrillion) {
  TankConfig small, large;
  small.initial_energy_j = 1.0;
  large.initial_energy_j = 1e12;
  EnergyTank a(small), b(large);
  const double w[3] = {0.3, -1.7, 2.9};
  for (int k = 0; k < 1000; ++k) {
    const double dq[3] = {1e-4 * std::sin(0.1 * k), 1e-4 * std::cos(0.3 * k), 2e-5 * std::sin(0.7 * k)};
    EXPECT_EQ(energy_of(a.update_with_displacement(w, dq)), energy_of(b.update_with_displacement(w, dq)));
  }
  EXPECT_EQ(a.level_change_j(), b.level_change_j()) << "bit for bit, whatever e0";
  EXPECT_EQ(a.spent(), b.spent());
  EXPECT_EQ(a.books().change_quanta() + a.books().spent_quanta() - a.books().refilled_quanta(), 0);
  // What a double level near 1e12 J would carry: a rounding step of 2⁻¹³ J.
  EXPECT_EQ(std::nextafter(1e12, 2e12) - 1e12, 0x1p-13);
  EXPECT_EQ(b.level(), 1e12 + b.level_change_j()) << "the level is e0 plus the exact change, rounded once";
}

TEST(ExactBooks, EnergiesOfAQuarterMillijouleAndMoreAreBookedWithoutRounding) {
  EnergyBooks books;
  double sum = 0.0;
  for (double e : {0.25, 1.5, 3e-4 * 8, 1024.0}) {
    EXPECT_EQ(books.draw(e), e);
    sum += e;
  }
  EXPECT_EQ(books.spent_j(), sum);
  EXPECT_EQ(books.refill(0.75), 0.75);
  EXPECT_EQ(books.change_j(), 0.75 - sum);
  // A tiny outflow is rounded up, a tiny inflow down: never in the tank's favour.
  EnergyBooks tiny;
  EXPECT_GE(tiny.draw(1e-25), 1e-25);
  EXPECT_LE(tiny.refill(1e-25), 1e-25);
  EXPECT_THROW(tiny.draw(-1.0), std::overflow_error);
  EXPECT_THROW(tiny.draw(NAN), std::overflow_error);
  EXPECT_THROW(tiny.draw(1e30), std::overflow_error);
  // Large books convert correctly past 2⁶³ quanta (0.5 J).
  EnergyBooks big;
  big.draw(3e9);
  big.draw(0.125);
  EXPECT_EQ(big.spent_j(), 3e9 + 0.125);
}

// A multi-port tank books each port's outflow with draw_part, after the tank's books took their sum.
TEST(ExactBooks, APartDrawnAfterItsWholeIsBookedAsADraw) {
  const EnergyBooks::Booking part = EnergyBooks::outflow(0.3), tiny = EnergyBooks::outflow(1e-25);
  EnergyBooks whole, port, plain;
  whole.draw(EnergyBooks::Booking{part.quanta + tiny.quanta, part.joules + tiny.joules});
  port.draw_part(part);
  EXPECT_EQ(plain.draw(part), 0.3);
  EXPECT_TRUE(port.spent_quanta() == plain.spent_quanta());
  EXPECT_TRUE(port.change_quanta() == plain.change_quanta());
  EXPECT_TRUE(port.change_quanta() + port.spent_quanta() - port.refilled_quanta() == 0);
  EXPECT_TRUE(whole.spent_quanta() - port.spent_quanta() == tiny.quanta);
}

TEST(MultiPortTank, PortsShareOneLevelAndKeepTheirOwnBooks) {
  TankConfig shared;
  shared.initial_energy_j = 10.0;
  MultiPortTank tank(shared, {{"arm", 2, std::nullopt}, {"gripper", 1, std::nullopt}});
  EXPECT_EQ(tank.dofs(), 3u);
  EXPECT_EQ(tank.port_index("gripper"), 1u);
  EXPECT_THROW(tank.port_index("wrist"), std::invalid_argument);
  const double w[3] = {1.0, 2.0, 4.0};
  const double dq[3] = {0.5, 0.25, -0.5};  // arm 1 J out; gripper −2 J: no_refill ignores it
  EXPECT_EQ(energy_of(tank.update_with_displacement(w, dq)), 1.0);
  EXPECT_EQ(tank.port_spent(0), 1.0);
  EXPECT_EQ(tank.port_spent(1), 0.0);
  EXPECT_EQ(tank.level(), 9.0) << "a port absorbing energy does not pay for another's work";
  EXPECT_EQ(tank.spent(), tank.port_spent(0) + tank.port_spent(1));
}

TEST(MultiPortTank, PortAndTotalPowerLimits) {
  TankConfig shared;
  shared.initial_energy_j = 10.0;
  shared.power_limit_w = 3.0;
  MultiPortTank tank(shared, {{"arm", 1, 2.0}, {"gripper", 1, std::nullopt}});
  const double w[2] = {4.0, 2.0}, qdot[2] = {1.0, 1.0};  // arm 4 W → limited to 2 W; gripper 2 W
  double w_bar[2];
  EXPECT_TRUE(passed(tank.gate(w, qdot, w_bar)));
  // Total predicted 4 W > 3 W: both scaled by 3/4.
  EXPECT_DOUBLE_EQ(w_bar[0], 2.0 * 0.75);
  EXPECT_DOUBLE_EQ(w_bar[1], 2.0 * 0.75);
  EXPECT_DOUBLE_EQ(w_bar[0] * qdot[0] + w_bar[1] * qdot[1], 3.0);
  EXPECT_EQ(tank.gate(w, w_bar), TickStatus::fault_velocity_required);
}

TEST(MultiPortTank, RefillsAreCreditedToTheOfferingPortsInOrderUpToEmax) {
  TankConfig shared;
  shared.initial_energy_j = 10.0;
  shared.rule = UpdateRule::exact;
  shared.max_energy_j = 11.0;
  MultiPortTank tank(shared, {{"a", 1, std::nullopt}, {"b", 1, std::nullopt}, {"c", 1, std::nullopt}});
  const double w[3] = {1.0, 1.0, 1.0};
  const double dq[3] = {-1.5, 0.5, -1.0};  // b: 0.5 J out (level 9.5), a and c offer 2.5 J, 1.5 J fits
  EXPECT_EQ(energy_of(tank.update_with_displacement(w, dq)), 0.5 - 1.5);
  EXPECT_EQ(tank.level(), 11.0);
  EXPECT_EQ(tank.port_refilled(0), 1.5);
  EXPECT_EQ(tank.port_refilled(2), 0.0);
  EXPECT_EQ(tank.port_spent(1), 0.5);
}

TEST(MultiPortTank, BadConfigsNameThePort) {
  TankConfig shared;
  EXPECT_THROW(MultiPortTank(shared, {}), std::invalid_argument);
  EXPECT_THROW(MultiPortTank(shared, {{"", 1, std::nullopt}}), std::invalid_argument);
  EXPECT_THROW(MultiPortTank(shared, {{"a", 0, std::nullopt}}), std::invalid_argument);
  EXPECT_THROW(MultiPortTank(shared, {{"a", 1, -1.0}}), std::invalid_argument);
  try {
    MultiPortTank(shared, {{"arm", 1, std::nullopt}, {"arm", 2, std::nullopt}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'arm' is named twice"), std::string::npos);
  }
  MultiPortTank tank(shared, {{"arm", 2, std::nullopt}});
  const double w[3] = {1, 2, 3};
  double w_bar[3];
  EXPECT_EQ(tank.gate(w, w_bar), TickStatus::fault_size_mismatch) << "3 torques for 2 dofs";
}

TEST(MultiPortTank, NonFiniteTorqueOrVelocityIsAFaultEvenWhenNoLimitWouldLookAtIt) {
  TankConfig shared;
  shared.initial_energy_j = 10.0;
  // The gripper has no limit of its own: its predicted outflow max(0, σ·wᵀq̇) would turn a NaN into 0.
  MultiPortTank tank(shared, {{"arm", 1, 1.0}, {"gripper", 1, std::nullopt}});
  const double qdot[2] = {1.0, 1.0};
  double w_bar[2] = {7.0, 7.0};
  const double nan_gripper[2] = {0.5, NAN};
  EXPECT_EQ(tank.gate(nan_gripper, qdot, w_bar), TickStatus::fault_nonfinite_torque);
  EXPECT_EQ(w_bar[0], 0.0) << "the output is zeroed on a fault";
  tank.reset();
  const double w[2] = {0.5, 0.5}, inf_qdot[2] = {0.0, INFINITY};
  w_bar[0] = 7.0;
  EXPECT_EQ(tank.gate(w, inf_qdot, w_bar), TickStatus::fault_nonfinite_velocity);
  EXPECT_EQ(w_bar[0], 0.0);
}

// A later port's bad work must not leave an earlier port's outflow booked (it once did: the arm's draw was in
// its books and the tank's, the level not updated, when the gripper's work turned out NaN).
TEST(MultiPortTank, ANonFiniteWorkInAnyPortLeavesEveryBookAndTheLevelUnchanged) {
  TankConfig shared;
  shared.initial_energy_j = 10.0;
  for (const double bad : {NAN, INFINITY}) {
    MultiPortTank tank(shared, {{"arm", 1, std::nullopt}, {"gripper", 1, std::nullopt}});
    const double w[2] = {2.0, 1.0}, dq[2] = {0.25, 0.5};
    energy_of(tank.update_with_displacement(w, dq));  // 0.5 J + 0.5 J
    const EnergyBooks before = tank.books(), arm_before = tank.port_books(0);
    const double level_before = tank.level();
    const double bad_dq[2] = {0.25, bad};
    EXPECT_EQ(tank.update_with_displacement(w, bad_dq).status, TickStatus::fault_nonfinite_displacement);
    EXPECT_EQ(tank.level(), level_before);
    EXPECT_EQ(tank.level(), shared.initial_energy_j + tank.level_change_j());
    EXPECT_TRUE(tank.books().spent_quanta() == before.spent_quanta());
    EXPECT_TRUE(tank.books().change_quanta() == before.change_quanta());
    EXPECT_TRUE(tank.port_books(0).spent_quanta() == arm_before.spent_quanta()) << "the arm came first";
    EXPECT_EQ(tank.spent(), 1.0);
  }
}

TEST(PowerLimit, AnInfiniteVelocityIsAFaultNotTurnedIntoAZeroFactor) {
  TankConfig config;
  config.initial_energy_j = 10.0;
  config.power_limit_w = 1.0;
  EnergyTank tank(config);
  const double w[2] = {1.0, 1.0}, qdot[2] = {INFINITY, 0.0};
  double w_bar[2] = {7.0, 7.0};
  EXPECT_EQ(tank.gate(w, qdot, w_bar), TickStatus::fault_nonfinite_velocity);
  EXPECT_EQ(w_bar[0], 0.0);
  EXPECT_EQ(w_bar[1], 0.0);
}

}  // namespace
}  // namespace etank::tank
