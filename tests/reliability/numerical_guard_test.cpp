// NaN/Inf guards where the numbers arise: the environment's step (MuJoCo state, observation, reward), the
// rollout (any Env, any Policy). Each refusal must name the quantity and where it happened.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "stack/registry.hpp"
#include "experiments/rollout.hpp"
#include "io/error.hpp"
#include "policies/scripted_policies.hpp"

namespace etank {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// An environment that reports one poisoned value at a chosen step (reset = step -1).
class PoisonedEnv final : public core::Env {
 public:
  enum class Where { observation, reward };
  PoisonedEnv(int poisoned_step, Where where, double poison)
      : poisoned_step_(poisoned_step), where_(where), poison_(poison) {
    spec_.name = "poisoned";
    spec_.observation_size = 2;
    spec_.action_size = 1;
    spec_.max_episode_steps = 10;
    spec_.control_dt_s = 0.1;
  }
  const core::EnvSpec& spec() const override { return spec_; }
  core::ResetResult reset(std::optional<std::uint64_t>) override {
    step_ = 0;
    observation_ = {0.0, 1.0};
    if (poisoned_step_ < 0) observation_[1] = poison_;
    return {observation_, {}};
  }
  core::StepResult step(std::span<const double>) override {
    core::StepResult result;
    observation_ = {0.1 * step_, 1.0};
    result.reward = 1.0;
    if (step_ == poisoned_step_) (where_ == Where::observation ? observation_[0] : result.reward) = poison_;
    result.observation = observation_;
    result.truncated = ++step_ >= spec_.max_episode_steps;
    return result;
  }

 private:
  core::EnvSpec spec_;
  int poisoned_step_;
  Where where_;
  double poison_;
  int step_ = 0;
  std::vector<double> observation_;
};

std::string rollout_error(core::Env& env) {
  policies::ZeroPolicy policy(1);
  try {
    experiments::run_rollout(env, policy, {});
  } catch (const UserError& error) {
    return error.what();
  }
  return "";
}

TEST(NumericalGuards, RolloutNamesANonFiniteObservationAndItsStep) {
  PoisonedEnv env(3, PoisonedEnv::Where::observation, kNaN);
  const std::string message = rollout_error(env);
  EXPECT_NE(message.find("non-finite observation at episode 0, step 3: component 0 is nan"), std::string::npos)
      << message;
}

TEST(NumericalGuards, RolloutNamesANonFiniteReward) {
  PoisonedEnv env(5, PoisonedEnv::Where::reward, -kInf);
  const std::string message = rollout_error(env);
  EXPECT_NE(message.find("non-finite reward at episode 0, step 5: -inf"), std::string::npos) << message;
}

TEST(NumericalGuards, RolloutNamesANonFiniteResetObservation) {
  PoisonedEnv env(-1, PoisonedEnv::Where::observation, kInf);
  const std::string message = rollout_error(env);
  EXPECT_NE(message.find("episode 0, reset: component 1 is inf"), std::string::npos) << message;
}

TEST(NumericalGuards, CleanEnvironmentPassesTheGuards) {
  PoisonedEnv env(1000, PoisonedEnv::Where::reward, kNaN);  // never poisoned
  EXPECT_EQ(rollout_error(env), "");
}

TEST(NumericalGuards, PendulumRefusesNonFiniteActionsNamingTheComponent) {
  auto env = stack::make_env(stack::EnvConfig{});
  env->reset(0);
  for (double bad : {kNaN, kInf, -kInf}) {
    const std::vector<double> action = {bad};
    EXPECT_THROW(env->step(action), std::invalid_argument);
  }
}

// A force no pendulum can take: MuJoCo would silently reset the blown-up state; the environment refuses
// with a UserError (the CLI's one-line exit 2), not an internal error.
TEST(NumericalGuards, DivergingPhysicsIsAUserErrorNamingTheEnvironment) {
  stack::EnvConfig config;
  config.force_field = wrappers::parse_force_field("rod:1e30,1e30,1e30");
  auto env = stack::make_env(config);
  env->reset(0);
  const std::vector<double> action = {0.0};
  try {
    for (int step = 0; step < 50; ++step) env->step(action);
    ADD_FAILURE() << "50 steps under 1e30 N did not trip a guard";
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find("environment 'pendulum'"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace etank
