// The soft energy limit (wrappers/power_penalty.hpp) on the Pendulum: reward − λ·Δe/T, step by step.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/error.hpp"
#include "stack/registry.hpp"
#include "test_support.hpp"
#include "wrappers/power_penalty.hpp"

namespace etank {
namespace {

using testing_support::pendulum_config;

TEST(PowerPenalty, SubtractsLambdaTimesTheTanksOutflowPower) {
  constexpr double kLambda = 0.25;  // reward per W
  stack::EnvConfig plain = pendulum_config(core::TankMode::off, 1e6), penalised = plain;
  penalised.power_penalty_per_w = kLambda;
  auto a = stack::make_env(plain), b = stack::make_env(penalised);
  const double dt = a->spec().control_dt_s;
  a->reset(3);
  b->reset(3);
  const double action[1] = {0.8};
  double outflow_j = 0.0;
  for (int k = 0; k < 100; ++k) {
    const core::StepResult x = a->step(action), y = b->step(action);
    ASSERT_EQ(x.info.delta_e_j, y.info.delta_e_j) << "the penalty must not change the dynamics (step " << k << ")";
    ASSERT_DOUBLE_EQ(y.reward, x.reward - kLambda * x.info.delta_e_j / dt) << "step " << k;
    outflow_j += x.info.delta_e_j;
  }
  EXPECT_GT(outflow_j, 0.1) << "a full-torque push must draw energy, or the test checks nothing";
  EXPECT_EQ(b->spec().reward_min, -std::numeric_limits<double>::infinity());
}

TEST(PowerPenalty, ZeroIsNotWrapped) {
  auto env = stack::make_env(pendulum_config(core::TankMode::off, 1e6));
  EXPECT_EQ(dynamic_cast<wrappers::PowerPenalty*>(env.get()), nullptr);
  EXPECT_GE(env->spec().reward_min, 0.0);
}

TEST(PowerPenalty, NegativeOrNonFiniteLambdaIsRefused) {
  for (double lambda : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    stack::EnvConfig config = pendulum_config(core::TankMode::off, 1e6);
    config.power_penalty_per_w = lambda;
    EXPECT_THROW(stack::make_env(config), UserError) << lambda;
  }
}

TEST(PowerPenalty, ExtendedTerminationIsRefusedBecauseTheRewardHasNoLowerBound) {
  stack::EnvConfig config = pendulum_config(core::TankMode::extended_termination, 10.0);
  config.power_penalty_per_w = 0.01;
  try {
    stack::make_env(config);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("non-negative rewards"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace etank
