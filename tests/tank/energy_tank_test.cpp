#include "tank/energy_tank.hpp"

#include <gtest/gtest.h>

#include "tick_checked.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace etank::tank {
namespace {

TankConfig config_with(double e0, double eps = 0.0, UpdateRule rule = UpdateRule::no_refill) {
  TankConfig c;
  c.initial_energy_j = e0;
  c.threshold_j = eps;
  c.rule = rule;
  return c;
}

double update1(EnergyTank& tank, double w, double q0, double q1) {
  const double wv[1] = {w}, a[1] = {q0}, b[1] = {q1};
  return energy_of(tank.update(wv, a, b));
}

TEST(EnergyTank, PositivePowerDrainsTheTankUnderBothRules) {
  for (auto rule : {UpdateRule::no_refill, UpdateRule::exact}) {
    EnergyTank tank(config_with(10.0, 0.0, rule));
    EXPECT_DOUBLE_EQ(update1(tank, 2.0, 0.0, 0.5), 1.0);  // 2 N·m over 0.5 rad
    EXPECT_DOUBLE_EQ(tank.level(), 9.0);
    EXPECT_DOUBLE_EQ(tank.spent(), 1.0);
  }
}

TEST(EnergyTank, NegativePowerIsIgnoredByNoRefill) {
  EnergyTank tank(config_with(10.0));
  EXPECT_DOUBLE_EQ(update1(tank, -2.0, 0.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(tank.level(), 10.0);
  EXPECT_DOUBLE_EQ(tank.spent(), 0.0);
  EXPECT_DOUBLE_EQ(tank.refilled(), 0.0);
}

TEST(EnergyTank, NegativePowerRefillsUnderExact) {
  EnergyTank tank(config_with(10.0, 0.0, UpdateRule::exact));
  EXPECT_DOUBLE_EQ(update1(tank, 2.0, 0.0, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(update1(tank, 2.0, 1.0, 0.5), -1.0);  // torque against the motion gives energy back
  EXPECT_DOUBLE_EQ(tank.level(), 9.0);
  EXPECT_DOUBLE_EQ(tank.spent(), 2.0);
  EXPECT_DOUBLE_EQ(tank.refilled(), 1.0);
}

TEST(EnergyTank, ZeroDisplacementCostsNothing) {
  EnergyTank tank(config_with(1.0));
  EXPECT_DOUBLE_EQ(update1(tank, 50.0, 0.3, 0.3), 0.0);
  EXPECT_DOUBLE_EQ(tank.level(), 1.0);
}

TEST(EnergyTank, MultiDofWorkIsTheSumOverJoints) {
  EnergyTank tank(config_with(100.0));
  const std::vector<double> w{1.0, -2.0, 3.0}, q0{0.0, 0.0, 0.0}, q1{1.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(energy_of(tank.update(w, q0, q1)), 2.0);  // 1 − 2 + 3: joints may trade energy inside one step
  const std::vector<double> dq{1.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(energy_of(tank.update_with_displacement(w, dq)), 2.0);
  EXPECT_DOUBLE_EQ(tank.spent(), 4.0);
}

TEST(EnergyTank, LevelExactlyAtThresholdCountsAsDepleted) {
  EnergyTank tank(config_with(1.0, 0.25));
  update1(tank, 1.0, 0.0, 0.75);  // level 1 − 0.75 = 0.25 == ε
  EXPECT_DOUBLE_EQ(tank.level(), 0.25);
  EXPECT_TRUE(tank.depleted());
  const double w[2] = {3.0, -4.0};
  double w_bar[2] = {9.0, 9.0};
  EXPECT_FALSE(passed(tank.gate(w, w_bar)));
  EXPECT_EQ(w_bar[0], 0.0);
  EXPECT_EQ(w_bar[1], 0.0);
}

TEST(EnergyTank, GatePassesTorqueWhileAboveThreshold) {
  EnergyTank tank(config_with(1.0, 0.25));
  update1(tank, 1.0, 0.0, 0.7);  // level 0.3 > ε
  const double w[2] = {3.0, -4.0};
  double w_bar[2] = {0.0, 0.0};
  EXPECT_TRUE(passed(tank.gate(w, w_bar)));
  EXPECT_EQ(w_bar[0], 3.0);
  EXPECT_EQ(w_bar[1], -4.0);
}

TEST(EnergyTank, DepletionThenGateGivesZerosAndNoFurtherSpending) {
  EnergyTank tank(config_with(0.5));
  const double w[1] = {1.0};
  double w_bar[1];
  double q = 0.0;
  for (int k = 0; k < 10; ++k) {
    passed(tank.gate(w, w_bar));
    const double q_next = q + 0.2;
    const double a[1] = {q}, b[1] = {q_next};
    energy_of(tank.update(w_bar, a, b));
    q = q_next;
  }
  EXPECT_TRUE(tank.depleted());
  EXPECT_EQ(w_bar[0], 0.0);
  // Overshoot is bounded by one interval's energy (0.2 J here) and level + spent stays e0.
  EXPECT_GE(tank.level(), -0.2);
  EXPECT_DOUBLE_EQ(tank.level() + tank.spent(), 0.5);
  EXPECT_NEAR(tank.spent(), 0.6, 1e-12);  // three intervals of 0.2 J passed the gate before it closed
}

TEST(EnergyTank, GateMayWriteInPlace) {
  EnergyTank tank(config_with(1.0));
  double w[2] = {1.5, 2.5};
  EXPECT_TRUE(passed(tank.gate(w, w)));
  EXPECT_EQ(w[1], 2.5);
}

TEST(EnergyTank, ResetRestoresInitialEnergy) {
  EnergyTank tank(config_with(3.0, 0.0, UpdateRule::exact));
  update1(tank, 10.0, 0.0, 1.0);
  ASSERT_TRUE(tank.depleted());
  tank.reset();
  EXPECT_DOUBLE_EQ(tank.level(), 3.0);
  EXPECT_DOUBLE_EQ(tank.spent(), 0.0);
  EXPECT_DOUBLE_EQ(tank.refilled(), 0.0);
  EXPECT_FALSE(tank.depleted());
}

TEST(EnergyTank, ExactRuleSaturatesAtMaxEnergy) {
  TankConfig c = config_with(5.0, 0.0, UpdateRule::exact);
  c.max_energy_j = 6.0;
  EnergyTank tank(c);
  EXPECT_DOUBLE_EQ(update1(tank, -10.0, 0.0, 1.0), -1.0);  // 10 J offered, 1 J fits
  EXPECT_DOUBLE_EQ(tank.level(), 6.0);
  EXPECT_DOUBLE_EQ(update1(tank, -10.0, 0.0, 1.0), 0.0);   // full: nothing accepted
  EXPECT_DOUBLE_EQ(tank.level(), 6.0);
  EXPECT_DOUBLE_EQ(tank.refilled(), 1.0);
  EXPECT_DOUBLE_EQ(update1(tank, 1.0, 0.0, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(tank.level(), 4.0);
}

TEST(EnergyTank, ExactRuleWithoutBoundRefillsFreely) {
  EnergyTank tank(config_with(1.0, 0.0, UpdateRule::exact));
  update1(tank, -100.0, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(tank.level(), 101.0);
}

void expect_invalid(const TankConfig& c, const std::string& fragment) {
  try {
    validate(c);
    FAIL() << "expected invalid config: " << fragment;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(TankConfig, InvalidValuesNameTheFieldAndValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_invalid(config_with(-1.0), "initial_energy_j = -1");
  expect_invalid(config_with(nan), "initial_energy_j = nan");
  expect_invalid(config_with(inf), "initial_energy_j = inf");
  expect_invalid(config_with(1.0, -0.5), "threshold_j = -0.5");
  expect_invalid(config_with(1.0, nan), "threshold_j = nan");
  expect_invalid(config_with(1.0, 1.0), "start depleted");
  TankConfig bounded = config_with(2.0, 0.0, UpdateRule::exact);
  bounded.max_energy_j = 1.0;
  expect_invalid(bounded, "max_energy_j = 1");
  bounded.max_energy_j = nan;
  expect_invalid(bounded, "max_energy_j = nan");
  TankConfig no_refill_bounded = config_with(2.0);
  no_refill_bounded.max_energy_j = 3.0;
  expect_invalid(no_refill_bounded, "only meaningful with the exact rule");
  EXPECT_THROW(EnergyTank{config_with(-1.0)}, std::invalid_argument);
}

TEST(TankConfig, UpdateRuleParsing) {
  EXPECT_EQ(parse_update_rule("exact"), UpdateRule::exact);
  EXPECT_EQ(parse_update_rule("no_refill"), UpdateRule::no_refill);
  EXPECT_EQ(to_string(UpdateRule::exact), "exact");
  EXPECT_THROW(parse_update_rule("refill"), std::invalid_argument);
}

// Each bad input is refused with the status naming it, books nothing, and latches (reset between cases).
TEST(EnergyTank, DimensionMismatchAndNonFiniteInputsAreFaultsThatBookNothing) {
  EnergyTank tank(config_with(1.0));
  const std::vector<double> w2{1.0, 2.0}, q1{0.0}, q2{0.0, 0.0};
  std::vector<double> out1(1);
  const std::vector<double> bad{std::numeric_limits<double>::quiet_NaN(), 0.0};
  const std::vector<double> inf{0.0, std::numeric_limits<double>::infinity()};
  std::vector<double> out2(2);
  const auto expect_fault = [&tank](TickStatus status, TickStatus expected) {
    EXPECT_EQ(status, expected);
    EXPECT_EQ(tank.fault(), expected);
    EXPECT_DOUBLE_EQ(tank.level(), 1.0) << "a rejected update must not change the tank";
    EXPECT_EQ(tank.spent(), 0.0);
    tank.reset();
  };
  expect_fault(tank.update(w2, q1, q2).status, TickStatus::fault_size_mismatch);
  expect_fault(tank.update(w2, q2, q1).status, TickStatus::fault_size_mismatch);
  expect_fault(tank.update_with_displacement(w2, q1).status, TickStatus::fault_size_mismatch);
  expect_fault(tank.gate(w2, out1), TickStatus::fault_size_mismatch);
  expect_fault(tank.gate(bad, out2), TickStatus::fault_nonfinite_torque);
  expect_fault(tank.update(bad, q2, q2).status, TickStatus::fault_nonfinite_torque);
  expect_fault(tank.update(w2, inf, q2).status, TickStatus::fault_nonfinite_position);
  expect_fault(tank.update(w2, q2, inf).status, TickStatus::fault_nonfinite_position);
  expect_fault(tank.update_with_displacement(w2, inf).status, TickStatus::fault_nonfinite_displacement);
  EXPECT_EQ(tank.fault_count(), 9u) << "reset() clears the latch, not the count";
}

}  // namespace
}  // namespace etank::tank
