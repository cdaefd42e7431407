// Tank modes and the wrappers around the task: time limit, Extended Termination, Extended State, registry.
#include <gtest/gtest.h>

#include <limits>

#include "stack/registry.hpp"
#include "io/error.hpp"
#include "test_support.hpp"
#include "wrappers/extended_state.hpp"
#include "wrappers/extended_termination.hpp"
#include "wrappers/force_field.hpp"

namespace etank {
namespace {

using testing_support::pendulum_config;

TEST(TankModes, TimeLimitTruncatesAfter500StepsWithoutTerminating) {
  auto env = stack::make_env(pendulum_config(core::TankMode::off, 1.0));
  env->reset(0);
  const double action[1] = {0.0};
  for (int k = 1; k <= 500; ++k) {
    const core::StepResult step = env->step(action);
    ASSERT_FALSE(step.terminated) << "step " << k;
    ASSERT_EQ(step.truncated, k == 500) << "step " << k;
  }
}

TEST(TankModes, DepletionUnderExtendedTerminationTerminates) {
  auto env = stack::make_env(pendulum_config(core::TankMode::extended_termination, 0.2));
  env->reset(0);
  const double action[1] = {1.0};
  core::StepResult step;
  int k = 0;
  for (; k < 500; ++k) {
    step = env->step(action);
    if (step.terminated || step.truncated) break;
    ASSERT_FALSE(step.info.tank_depleted) << "a depleted step must terminate";
  }
  EXPECT_TRUE(step.terminated);
  EXPECT_FALSE(step.truncated);
  EXPECT_TRUE(step.info.tank_depleted);
  EXPECT_LT(k, 499);
}

TEST(TankModes, InferenceModeGatesButDoesNotTerminate) {
  auto env = stack::make_env(pendulum_config(core::TankMode::inference, 0.2));
  env->reset(0);
  const double action[1] = {1.0};
  core::StepResult step;
  bool depleted = false;
  for (int k = 0; k < 500; ++k) {
    step = env->step(action);
    ASSERT_FALSE(step.terminated);
    if (depleted) {
      ASSERT_EQ(step.info.tau[0], 0.0);
    }
    depleted = depleted || step.info.tank_depleted;
  }
  EXPECT_TRUE(depleted);
  EXPECT_TRUE(step.truncated);
}

TEST(TankModes, ExtendedStateAppendsTheNormalisedTankLevel) {
  auto env = stack::make_env(pendulum_config(core::TankMode::extended_state, 0.5));
  ASSERT_EQ(env->spec().observation_size, 4u);
  const core::ResetResult reset = env->reset(0);
  ASSERT_EQ(reset.observation.size(), 4u);
  EXPECT_EQ(reset.observation[3], 1.0);
  const double action[1] = {1.0};
  bool saw_depletion = false;
  for (int k = 0; k < 200; ++k) {
    const core::StepResult step = env->step(action);
    ASSERT_EQ(step.observation.size(), 4u);
    ASSERT_DOUBLE_EQ(step.observation[3], step.info.tank_level_j / 0.5);
    ASSERT_FALSE(step.terminated);
    if (saw_depletion) {
      ASSERT_EQ(step.info.tau[0], 0.0) << "extended_state gates like inference";
    }
    saw_depletion = saw_depletion || step.info.tank_depleted;
  }
  EXPECT_TRUE(saw_depletion);
}

// An environment whose rewards can be negative, to check the Sec. IV guard.
class NegativeRewardEnv final : public core::Env {
 public:
  NegativeRewardEnv() {
    spec_.name = "negative";
    spec_.observation_size = 1;
    spec_.action_size = 1;
    spec_.reward_min = -1.0;
    spec_.max_episode_steps = 10;
  }
  const core::EnvSpec& spec() const override { return spec_; }
  core::ResetResult reset(std::optional<std::uint64_t>) override { return {}; }
  core::StepResult step(std::span<const double>) override { return {}; }

 private:
  core::EnvSpec spec_;
};

TEST(TankModes, ExtendedTerminationRefusesNegativeRewardsCitingThePaper) {
  try {
    wrappers::ExtendedTermination wrapped(std::make_unique<NegativeRewardEnv>());
    FAIL() << "negative rewards must be refused";
  } catch (const UserError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("non-negative"), std::string::npos) << message;
    EXPECT_NE(message.find("Sec. IV"), std::string::npos) << message;
    EXPECT_NE(message.find("negative"), std::string::npos) << message;
  }
}

TEST(Registry, UnknownEnvironmentListsTheKnownOnes) {
  stack::EnvConfig config = pendulum_config(core::TankMode::off, 1.0);
  config.name = "cartpole";
  try {
    stack::make_env(config);
    FAIL();
  } catch (const UserError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("cartpole"), std::string::npos);
    EXPECT_NE(message.find("pendulum"), std::string::npos);
  }
}

TEST(Registry, TankModesParseAndUnknownModeIsRefusedListingTheModes) {
  for (const char* name : {"off", "inference", "extended_termination", "extended_state"}) {
    EXPECT_EQ(core::to_string(core::parse_tank_mode(name)), name);
  }
  EXPECT_THROW(core::parse_tank_mode("on"), std::invalid_argument);
  EXPECT_FALSE(core::gates_torque(core::TankMode::off));
  EXPECT_TRUE(core::gates_torque(core::TankMode::extended_state));
}

TEST(Registry, BadTankConfigAndUnknownForceBodyAreUserErrors) {
  stack::EnvConfig config = pendulum_config(core::TankMode::inference, -1.0);
  EXPECT_THROW(stack::make_env(config), UserError);
  config = pendulum_config(core::TankMode::inference, 1.0);
  config.force_field = wrappers::parse_force_field("handle:0,0,1");
  EXPECT_THROW(stack::make_env(config), UserError);
}

TEST(ForceField, ParsesBodyForceAndStartStep) {
  const wrappers::ForceFieldConfig config = wrappers::parse_force_field("rod:1.5,-2,3e-1@25");
  EXPECT_EQ(config.body, "rod");
  EXPECT_EQ(config.force_n[0], 1.5);
  EXPECT_EQ(config.force_n[1], -2.0);
  EXPECT_EQ(config.force_n[2], 0.3);
  EXPECT_EQ(config.start_step, 25);
  EXPECT_EQ(wrappers::parse_force_field("rod:0,0,1").start_step, 0);
}

TEST(ForceField, MalformedSpecificationsAreUserErrors) {
  for (const char* text : {"rod", "rod:1,2", "rod:1,2,3,4", ":1,2,3", "rod:1,x,3", "rod:1,2,3@",
                           "rod:1,2,3@-1", "rod:1,2,3@2.5", "rod:nan,0,0", "rod:1,,3"}) {
    EXPECT_THROW(wrappers::parse_force_field(text), UserError) << text;
  }
}

TEST(ForceField, SwitchesOnAtTheGivenStepAndInjectsWork) {
  stack::EnvConfig config = pendulum_config(core::TankMode::off, 1.0);
  config.force_field = wrappers::parse_force_field("rod:0,5,0@10");
  auto env = stack::make_env(config);
  env->reset(0);
  const double action[1] = {0.0};
  for (int k = 0; k < 30; ++k) {
    const core::StepResult step = env->step(action);
    if (k < 10) {
      ASSERT_EQ(step.info.port_work_j, 0.0) << "step " << k;
    } else {
      ASSERT_NE(step.info.port_work_j, 0.0) << "step " << k;
    }
  }
  env->reset(0);  // the force field starts over with the episode
  EXPECT_EQ(env->step(action).info.port_work_j, 0.0);
}

}  // namespace
}  // namespace etank
