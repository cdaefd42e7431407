// Named ports: their text form, their checks, and the tank a configuration selects (tank/tank_ports.hpp,
// tank/configured_tank.hpp).
#include <gtest/gtest.h>

#include "tick_checked.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "tank/configured_tank.hpp"
#include "tank/tank_ports.hpp"

namespace etank::tank {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_tank_ports(text);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(TankPortsText, ParsesNamesDofsAndOptionalLimitsInOrder) {
  const std::vector<TankPort> ports = parse_tank_ports(" arm:7@50 , gripper:2");
  ASSERT_EQ(ports.size(), 2u);
  EXPECT_EQ(ports[0].name, "arm");
  EXPECT_EQ(ports[0].dofs, 7u);
  ASSERT_TRUE(ports[0].power_limit_w.has_value());
  EXPECT_EQ(*ports[0].power_limit_w, 50.0);
  EXPECT_EQ(ports[1].name, "gripper");
  EXPECT_EQ(ports[1].dofs, 2u);
  EXPECT_FALSE(ports[1].power_limit_w.has_value());
}

TEST(TankPortsText, ToStringReadsBackToTheSamePorts) {
  const std::vector<TankPort> ports = {{"arm", 7, 0.1}, {"wrist_2", 3, std::nullopt}, {"g", 1, 1e-300}};
  const std::string text = to_string(ports);
  EXPECT_EQ(text, "arm:7@0.1,wrist_2:3,g:1@1e-300");
  EXPECT_EQ(parse_tank_ports(text), ports);
  EXPECT_EQ(to_string(std::vector<TankPort>{}), "");
}

TEST(TankPortsText, EveryMistakeIsNamed) {
  EXPECT_NE(error_of("").find("names no port"), std::string::npos);
  EXPECT_NE(error_of("arm").find("'arm' must look like NAME:DOFS[@WATTS]"), std::string::npos);
  EXPECT_NE(error_of("arm:seven").find("'seven' is not a number of dofs"), std::string::npos);
  EXPECT_NE(error_of("arm:-7").find("'-7' is not a number of dofs"), std::string::npos);
  EXPECT_NE(error_of("arm:7@fast").find("'fast' is not a finite power"), std::string::npos);
  EXPECT_NE(error_of("arm:7@inf").find("'inf' is not a finite power"), std::string::npos);
  EXPECT_NE(error_of("arm:7,,gripper:2").find("an empty port between commas"), std::string::npos);
  EXPECT_NE(error_of("arm:7,").find("an empty port between commas"), std::string::npos);
  EXPECT_NE(error_of("arm:0").find("'arm' has 0 dofs"), std::string::npos);
  EXPECT_NE(error_of("arm:7,arm:2").find("'arm' is named twice"), std::string::npos);
  EXPECT_NE(error_of(":7").find("port 1 has an empty name"), std::string::npos);
  EXPECT_NE(error_of("left arm:7").find("only letters, digits and '_'"), std::string::npos);
  EXPECT_NE(error_of("arm:7@-5").find("power_limit_w = -5"), std::string::npos);
  EXPECT_NE(error_of("arm:7@0").find("power_limit_w = 0"), std::string::npos);
}

TEST(ConfiguredTank, WithoutPortsItIsThePlainTankWithNoPortBooks) {
  TankConfig config;
  config.initial_energy_j = 5.0;
  ConfiguredTank tank(config);
  EXPECT_EQ(tank.port_count(), 0u);
  EXPECT_FALSE(tank.has_power_limit());
  const double w[2] = {1.0, 2.0}, dq[2] = {0.5, 0.25};
  EXPECT_EQ(energy_of(tank.update_with_displacement(w, dq)), 1.0);
  EXPECT_EQ(tank.level(), 4.0);
  EXPECT_EQ(tank.spent(), 1.0);
  tank.reset();
  EXPECT_EQ(tank.level(), 5.0);
  EXPECT_EQ(tank.spent(), 0.0);
}

TEST(ConfiguredTank, WithPortsEachPortKeepsItsBooksAndTheyAddUpToTheTanksExactly) {
  TankConfig config;
  config.initial_energy_j = 5.0;
  ConfiguredTank tank(config, {{"arm", 2, std::nullopt}, {"gripper", 1, std::nullopt}});
  ASSERT_EQ(tank.port_count(), 2u);
  EXPECT_EQ(tank.port(1).name, "gripper");
  const double w[3] = {1.0, 3.0, 0.1}, dq[3] = {0.1, 0.2, 0.3};  // arm 0.7 J, gripper 0.03 J
  energy_of(tank.update_with_displacement(w, dq));
  EXPECT_EQ(tank.port_books(0).spent_quanta() + tank.port_books(1).spent_quanta(), tank.books().spent_quanta());
  EXPECT_GT(tank.port_spent(0), tank.port_spent(1));
  EXPECT_EQ(tank.level_change_j(), -tank.spent());
  tank.reset();
  EXPECT_EQ(tank.port_spent(0), 0.0);
  EXPECT_EQ(tank.books().spent_quanta(), 0);
}

TEST(ConfiguredTank, TheLevelGateScalesAnyVectorAndAPortLimitNeedsTheVelocity) {
  TankConfig config;
  config.initial_energy_j = 1.5;
  config.threshold_j = 1.0;
  config.smooth_band_j = 1.0;
  config.smooth_profile = GateProfile::linear;  // σ = 0.5 at e = 1.5
  ConfiguredTank shared_gate(config, {{"arm", 2, std::nullopt}, {"gripper", 1, std::nullopt}});
  const double controls[5] = {2.0, -4.0, 6.0, 8.0, 1.0};  // 5 actuator controls for 3 joints: σ applies to all
  double gated[5];
  EXPECT_TRUE(passed(shared_gate.gate(controls, gated)));
  for (int i = 0; i < 5; ++i) EXPECT_EQ(gated[i], 0.5 * controls[i]);

  ConfiguredTank limited(config, {{"arm", 2, 1.0}, {"gripper", 1, std::nullopt}});
  EXPECT_TRUE(limited.has_power_limit());
  EXPECT_EQ(limited.gate(controls, gated), TickStatus::fault_velocity_required);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(gated[i], 0.0) << "fails closed";
  limited.reset();
  const double w[3] = {2.0, 2.0, 2.0}, qdot[3] = {1.0, 1.0, 1.0};  // arm 4 W ungated, 2 W at σ: limited to 1 W
  double factors[3];
  EXPECT_TRUE(passed(limited.gate_factors(w, qdot, factors)));
  EXPECT_EQ(factors[0], 1.0 / 4.0);
  EXPECT_EQ(factors[1], 1.0 / 4.0);
  EXPECT_EQ(factors[2], 0.5) << "the gripper has no limit of its own: σ alone";
  double too_few[2];
  EXPECT_EQ(limited.gate_factors(w, qdot, too_few), TickStatus::fault_size_mismatch);
  EXPECT_EQ(too_few[0], 0.0);
  EXPECT_EQ(too_few[1], 0.0);
}

TEST(ConfiguredTank, OnePortAppliesTheTotalLimitAsItsOwnLikeThePlainTank) {
  TankConfig config;
  config.initial_energy_j = 1.7;
  config.threshold_j = 1.0;
  config.smooth_band_j = 1.0;  // σ = ½(1 − cos(0.7π)), not a power of two: a rescaled factor would round
  config.power_limit_w = 3.0;
  ConfiguredTank plain(config);
  ConfiguredTank one_port(config, {{"all", 3, std::nullopt}});
  ConfiguredTank both_limits(config, {{"all", 3, 7.0}});  // the tighter (3 W) applies
  const double w[3] = {3.1, -0.7, 2.9}, qdot[3] = {1.3, 0.1, 0.9};
  double a[3], b[3], c[3];
  passed(plain.gate_factors(w, qdot, a));
  passed(one_port.gate_factors(w, qdot, b));
  passed(both_limits.gate_factors(w, qdot, c));
  EXPECT_LT(a[0], plain.gate_factor()) << "the case must bind the limit";
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a[i], b[i]);
    EXPECT_EQ(a[i], c[i]);
  }
}

}  // namespace
}  // namespace etank::tank
