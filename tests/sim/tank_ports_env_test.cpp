// Tank ports in the environments (PhysicsOptions::tank_ports): a one-port tank changes nothing but the port
// column, the Door's arm and gripper keep exact books that add up to the tank's, and ports that are not the
// task's joint groups are refused with one line naming the problem.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "envs/door.hpp"
#include "experiments/policy_factory.hpp"
#include "io/error.hpp"
#include "sim/mujoco_env.hpp"
#include "stack/registry.hpp"

namespace etank {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_bits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

const sim::MujocoEnv& task_of(core::Env& env) { return dynamic_cast<const sim::MujocoEnv&>(env.unwrapped()); }

struct Variant {
  const char* name;
  tank::TankConfig tank;
};

std::vector<Variant> pendulum_variants() {
  tank::TankConfig small;  // depletes within the rollout
  small.initial_energy_j = 0.8;
  tank::TankConfig band = small;
  band.smooth_band_j = 0.5;
  tank::TankConfig limited = small;
  limited.power_limit_w = 2.0;
  limited.smooth_band_j = 0.3;
  limited.smooth_profile = tank::GateProfile::linear;
  tank::TankConfig refilling = small;
  refilling.rule = tank::UpdateRule::exact;
  refilling.max_energy_j = 1.0;
  refilling.refill_stop_j = 0.9;
  return {{"hard gate", small}, {"cosine band", band}, {"power limit in a linear band", limited},
          {"exact rule, e_max, refill stop", refilling}};
}

// The same 400 random actions through the plain tank and a tank whose one port covers the joint.
TEST(TankPortsInEnvironments, AOnePortPendulumRunsBitForBitAsThePlainTank) {
  for (const Variant& variant : pendulum_variants()) {
    SCOPED_TRACE(variant.name);
    stack::EnvConfig plain_config;
    plain_config.name = "pendulum";
    plain_config.tank_mode = core::TankMode::inference;
    plain_config.tank = variant.tank;
    stack::EnvConfig port_config = plain_config;
    port_config.tank_ports = {{"hinge", 1, std::nullopt}};
    auto plain = stack::make_env(plain_config);
    auto ported = stack::make_env(port_config);
    EXPECT_TRUE(plain->spec().tank_port_names.empty());
    ASSERT_EQ(ported->spec().tank_port_names, std::vector<std::string>{"hinge"});
    plain->reset(3);
    ported->reset(3);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    bool depleted = false, shaped = false;  // the gate cut the torque / the level entered the band
    for (int k = 0; k < 400; ++k) {
      const double action[1] = {uniform(rng)};
      const core::StepResult a = plain->step(action);
      const core::StepResult b = ported->step(action);
      ASSERT_TRUE(same_bits(a.observation, b.observation)) << "step " << k;
      ASSERT_TRUE(same_bits(a.reward, b.reward)) << "step " << k;
      ASSERT_TRUE(same_bits(a.info.delta_e_j, b.info.delta_e_j)) << "step " << k;
      ASSERT_TRUE(same_bits(a.info.tank_level_j, b.info.tank_level_j)) << "step " << k;
      ASSERT_TRUE(same_bits(a.info.energy_spent_j, b.info.energy_spent_j)) << "step " << k;
      ASSERT_TRUE(same_bits(a.info.passivity_residual_j, b.info.passivity_residual_j)) << "step " << k;
      ASSERT_TRUE(same_bits(a.info.tau, b.info.tau)) << "step " << k;
      ASSERT_EQ(a.info.tank_depleted, b.info.tank_depleted) << "step " << k;
      EXPECT_TRUE(a.info.tank_port_spent_j.empty());
      ASSERT_EQ(b.info.tank_port_spent_j.size(), 1u);
      ASSERT_TRUE(same_bits(b.info.tank_port_spent_j[0], b.info.energy_spent_j)) << "step " << k;
      depleted = depleted || a.info.tank_depleted;
      shaped = shaped || a.info.tank_level_j < variant.tank.threshold_j + variant.tank.smooth_band_j;
    }
    // The variants must reach the regime they are about, or the comparison would prove little (a band never
    // reports a depletion: σ → 0 as the level falls to ε).
    if (variant.tank.refill_stop_j) {
      EXPECT_GT(task_of(*plain).energy_tank().refilled(), 0.0);
    } else if (variant.tank.smooth_band_j > 0.0) {
      EXPECT_TRUE(shaped);
    } else {
      EXPECT_TRUE(depleted);
    }
  }
}

stack::EnvConfig door_config(core::TankMode mode, std::vector<tank::TankPort> ports) {
  stack::EnvConfig config;
  config.name = "door";
  config.tank_mode = mode;
  config.tank.initial_energy_j = 1e6;
  config.tank_ports = std::move(ports);
  config.max_episode_steps = 150;
  return config;
}

// The scripted expert opens the door: the arm works hard, the fingers hold against their limits.
TEST(TankPortsInEnvironments, TheDoorsArmAndGripperBooksAddUpExactlyToTheTanksAtEveryStep) {
  auto env = stack::make_env(door_config(core::TankMode::off, {{"arm", 7, std::nullopt}, {"gripper", 2, std::nullopt}}));
  ASSERT_EQ(env->spec().tank_port_names, (std::vector<std::string>{"arm", "gripper"}));
  const tank::ConfiguredTank& tank = task_of(*env).energy_tank();
  ASSERT_EQ(tank.port_count(), 2u);
  auto policy = experiments::make_policy("scripted:door", env->spec(), 0);
  std::vector<double> action(env->spec().action_size);
  core::ResetResult reset = env->reset(11);
  policy->reset(11);
  std::span<const double> observation = reset.observation;
  for (int k = 0; k < 150; ++k) {
    policy->act(observation, action);
    const core::StepResult step = env->step(action);
    observation = step.observation;
    ASSERT_EQ(tank.port_books(0).spent_quanta() + tank.port_books(1).spent_quanta(), tank.books().spent_quanta())
        << "step " << k;
    ASSERT_EQ(step.info.tank_port_spent_j.size(), 2u);
    // What the logs carry is each book converted once: the ports' columns are their books, exactly.
    ASSERT_EQ(step.info.tank_port_spent_j[0], tank.port_books(0).spent_j());
    ASSERT_EQ(step.info.tank_port_spent_j[1], tank.port_books(1).spent_j());
    ASSERT_EQ(step.info.energy_spent_j, tank.books().spent_j());
  }
  EXPECT_GT(tank.port_spent(0), 1.0) << "the arm moved";
  EXPECT_GT(tank.port_spent(1), 0.0) << "the fingers' hold spends something too";
}

// Without the gate the physics is the same; each port pays its own positive work, so the ported tank spends
// at least what one tank over all nine joints does (a port absorbing energy does not pay for another's work).
TEST(TankPortsInEnvironments, WithoutTheGateTheDoorMovesTheSameAndItsPortsSpendAtLeastThePlainTank) {
  auto plain = stack::make_env(door_config(core::TankMode::off, {}));
  auto ported = stack::make_env(door_config(core::TankMode::off, {{"arm", 7, std::nullopt}, {"gripper", 2, 5.0}}));
  auto policy = experiments::make_policy("scripted:door", plain->spec(), 0);
  std::vector<double> action(plain->spec().action_size);
  std::span<const double> observation = plain->reset(4).observation;
  ported->reset(4);
  policy->reset(4);
  for (int k = 0; k < 150; ++k) {
    policy->act(observation, action);
    const core::StepResult a = plain->step(action);
    const core::StepResult b = ported->step(action);
    ASSERT_TRUE(same_bits(a.observation, b.observation)) << "step " << k;
    ASSERT_GE(b.info.energy_spent_j, a.info.energy_spent_j) << "step " << k;
    observation = a.observation;
  }
}

std::string error_of(std::vector<tank::TankPort> ports, const char* env_name = "door") {
  stack::EnvConfig config = door_config(core::TankMode::inference, std::move(ports));
  config.name = env_name;
  try {
    stack::make_env(config);
  } catch (const UserError& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(TankPortsInEnvironments, PortsThatAreNotTheTasksJointGroupsAreRefusedNamingTheProblem) {
  using P = tank::TankPort;
  EXPECT_NE(error_of({P{"arm", 6, {}}, P{"gripper", 2, {}}}).find("'arm:6': group 'arm' of environment 'door' has 7 "
                                                                  "joints (joint1, joint2"),
            std::string::npos);
  EXPECT_NE(error_of({P{"hand", 7, {}}, P{"gripper", 2, {}}}).find("no joint group of that name (its ports: "
                                                                   "arm:7,gripper:2)"),
            std::string::npos);
  EXPECT_NE(error_of({P{"gripper", 2, {}}, P{"arm", 7, {}}}).find("'gripper' is out of order"), std::string::npos);
  EXPECT_NE(error_of({P{"arm", 7, {}}}).find("leave group 'gripper'"), std::string::npos);
  EXPECT_NE(error_of({P{"arm", 7, {}}, P{"arm", 7, {}}}).find("'arm' is named twice"), std::string::npos);
  EXPECT_NE(error_of({P{"arm", 0, {}}, P{"gripper", 2, {}}}).find("'arm' has 0 dofs"), std::string::npos);
  EXPECT_NE(error_of({P{"arm", 9, {}}}, "pendulum").find("its ports: hinge:1"), std::string::npos);
  EXPECT_EQ(error_of({P{"arm", 7, 50.0}, P{"gripper", 2, {}}}), "(accepted)");
}

}  // namespace
}  // namespace etank
