// The recharging tank's rule, case by case (tank/energy_tank.hpp: recharging): P_in·T per tick up to e_max,
// booked as a refill and counted apart, with either rule and with ports; its settings refused naming them.
#include <gtest/gtest.h>

#include "tick_checked.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "tank/configured_tank.hpp"
#include "tank/energy_tank.hpp"
#include "tank/multi_port_tank.hpp"

namespace etank::tank {
namespace {

constexpr double kPeriodS = 0.125;  // T [s]: with the powers below every energy is a dyadic number, exact

TankConfig battery(double e0_j, double e_max_j, double recharge_w) {
  TankConfig config;
  config.initial_energy_j = e0_j;
  config.max_energy_j = e_max_j;
  config.recharge_w = recharge_w;
  return config;
}

TEST(Recharge, GainsPinTPerTickUpToEmaxExactlyAndCountsItApart) {
  EnergyTank tank(battery(1.0, 1.21875, 0.5), kPeriodS);  // 0.0625 J per tick: 3 whole ticks, then half of one
  const std::vector<double> none{0.0};
  for (int tick = 1; tick <= 3; ++tick) {
    EXPECT_EQ(energy_of(tank.update_with_displacement(none, none)), 0.0) << "the port's flow, without the charge";
    EXPECT_EQ(tank.level(), 1.0 + 0.0625 * tick);
  }
  energy_of(tank.update_with_displacement(none, none));
  EXPECT_EQ(tank.level(), 1.21875) << "saturated at e_max exactly";
  EXPECT_EQ(tank.books().change_quanta(), tank.books().refilled_quanta());
  EXPECT_EQ(tank.recharged_quanta(), tank.books().refilled_quanta()) << "no port refilled: all of it is the charge";
  energy_of(tank.update_with_displacement(none, none));
  EXPECT_EQ(tank.level(), 1.21875);
  EXPECT_EQ(tank.recharged(), 0.21875);
  tank.reset();
  EXPECT_EQ(tank.level(), 1.0);
  EXPECT_EQ(tank.recharged(), 0.0);
}

TEST(Recharge, ADepletedTankRechargesAndItsGateReopens) {
  TankConfig config = battery(1.0, 2.0, 1.0);  // 0.125 J per tick
  config.threshold_j = 0.5;
  EnergyTank tank(config, kPeriodS);
  const std::vector<double> w{2.0}, dq{0.375};  // 0.75 J out: the level ends at 1 − 0.75 + 0.125 = 0.375 J <= ε
  std::vector<double> w_bar{0.0};
  EXPECT_EQ(tank.gate(w, w_bar), TickStatus::ok);
  EXPECT_EQ(energy_of(tank.update_with_displacement(w_bar, dq)), 0.75);
  EXPECT_EQ(tank.level(), 0.375);
  int closed_ticks = 0;
  while (tank.gate(w, w_bar) == TickStatus::depleted) {
    ++closed_ticks;
    EXPECT_EQ(w_bar[0], 0.0);
    energy_of(tank.update_with_displacement(w_bar, dq));  // no torque: only the charge
  }
  EXPECT_EQ(closed_ticks, 2) << "0.375 and 0.5 J are <= ε; 0.625 J opens the gate";
  EXPECT_EQ(w_bar[0], 2.0);
}

TEST(Recharge, WithTheExactRuleRefillsAndTheChargeShareTheCapacity) {
  TankConfig config = battery(1.0, 1.5, 2.0);  // 0.25 J per tick
  config.rule = UpdateRule::exact;
  EnergyTank tank(config, kPeriodS);
  const std::vector<double> w{-1.0}, dq{0.375};  // 0.375 J back through the port
  EXPECT_EQ(energy_of(tank.update_with_displacement(w, dq)), -0.375);
  EXPECT_EQ(tank.level(), 1.5) << "0.375 J accepted, then 0.125 J of charge fills it";
  EXPECT_EQ(tank.recharged(), 0.125);
  EXPECT_EQ(tank.refilled(), 0.5);
}

TEST(Recharge, PortsShareTheChargeWhichComesThroughNoPort) {
  TankConfig config = battery(1.0, 3.0, 1.0);  // 0.125 J per tick
  config.rule = UpdateRule::exact;
  const std::vector<TankPort> ports{{"a", 1, std::nullopt}, {"b", 1, std::nullopt}};
  MultiPortTank tank(config, ports, kPeriodS);
  const std::vector<double> w{1.0, -1.0}, dq{0.25, 0.125};  // a: 0.25 J out, b: 0.125 J back; the charge 0.125 J
  EXPECT_EQ(energy_of(tank.update_with_displacement(w, dq)), 0.125);
  EXPECT_EQ(tank.level(), 1.0);
  EXPECT_EQ(tank.recharged(), 0.125);
  EXPECT_EQ(tank.port_books(0).refilled_quanta() + tank.port_books(1).refilled_quanta() + tank.recharged_quanta(),
            tank.books().refilled_quanta());
  EXPECT_EQ(tank.port_books(0).spent_quanta() + tank.port_books(1).spent_quanta(), tank.books().spent_quanta());
  ConfiguredTank configured(config, ports, kPeriodS);
  energy_of(configured.update_with_displacement(w, dq));
  EXPECT_EQ(configured.level(), tank.level());
  EXPECT_EQ(configured.recharged_quanta(), tank.recharged_quanta());
}

std::string refusal(const TankConfig& config, double period_s = kPeriodS) {
  try {
    EnergyTank tank(config, period_s);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(Recharge, ItsSettingsAreRefusedNamingThem) {
  TankConfig no_capacity;
  no_capacity.initial_energy_j = 1.0;
  no_capacity.recharge_w = 1.0;
  EXPECT_NE(refusal(no_capacity).find("tank recharge_w = 1 needs max_energy_j"), std::string::npos) << refusal(no_capacity);
  EXPECT_NE(refusal(battery(1.0, 2.0, -1.0)).find("recharge_w = -1"), std::string::npos);
  EXPECT_NE(refusal(battery(1.0, 0.5, 1.0)).find("max_energy_j = 0.5"), std::string::npos);
  EXPECT_NE(refusal(battery(1.0, 2.0, 1.0), 0.0).find("needs the tick period"), std::string::npos);
  EXPECT_EQ(refusal(battery(1.0, 2.0, 1.0)), "(accepted)") << "e_max with the no_refill rule: for the recharge";
  EXPECT_NE(refusal(battery(1.0, 2.0, 0.0), 0.0).find("max_energy_j = 2 is only meaningful with the exact rule or a recharge"),
            std::string::npos)
      << "without a recharge e_max still needs the exact rule";
}

}  // namespace
}  // namespace etank::tank
