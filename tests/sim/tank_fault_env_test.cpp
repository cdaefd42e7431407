// The environment is where a tank fault becomes the error a user sees: the tank's tick never throws and
// fails closed (tank/tick_status.hpp), the base environment raises a UserError naming the environment, the
// call, the time and the first non-finite entry, and reset() reopens the tank.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "io/error.hpp"
#include "sim/model.hpp"
#include "sim/mujoco_env.hpp"

namespace etank::sim {
namespace {

// Actuator controls from the action, until the controller "glitches": from substep `glitch_at` on, NaN.
class GlitchingTransducer final : public Transducer {
 public:
  explicit GlitchingTransducer(int glitch_at) : glitch_at_(glitch_at) {}
  std::size_t action_size() const override { return 1; }
  void compute_controls(const mjModel&, const mjData&, std::span<const double> action,
                        std::span<double> ctrl) override {
    ctrl[0] = substep_++ >= glitch_at_ ? std::numeric_limits<double>::quiet_NaN() : action[0];
  }

 private:
  int glitch_at_;
  int substep_ = 0;
};

// The pendulum's model behind the smallest task the base accepts.
class GlitchEnv final : public MujocoEnv {
 public:
  GlitchEnv(PhysicsOptions options, int glitch_at)
      : MujocoEnv(load_model(find_asset("pendulum.xml")), task(), options,
                  [glitch_at](const mjModel&) { return std::make_unique<GlitchingTransducer>(glitch_at); }) {}

 private:
  static TaskSpec task() {
    TaskSpec spec;
    spec.name = "glitch";
    spec.observation_size = 1;
    spec.control_dt_s = 0.02;
    spec.max_episode_steps = 100;
    return spec;
  }
  void reset_state(mjData&, std::mt19937_64&) override {}
  void observe(const mjData& data, std::span<double> observation) const override { observation[0] = data.qpos[0]; }
  double reward(const mjData&, std::span<const double>) const override { return 0.0; }
  void compute_metrics(const mjData&, std::span<double>) const override {}
};

std::string step_error(MujocoEnv& env) {
  const double action[1] = {0.5};
  try {
    for (int step = 0; step < 10; ++step) env.step(action);
  } catch (const UserError& error) {
    return error.what();
  }
  return "";
}

TEST(TankFaultEnv, ANonFiniteControlIsAUserErrorAndTheTankFailedClosed) {
  PhysicsOptions options;
  options.gate_enabled = true;
  options.tank.initial_energy_j = 100.0;
  GlitchEnv env(options, /*glitch_at=*/7);
  env.reset(0);
  const std::string error = step_error(env);
  EXPECT_NE(error.find("environment 'glitch'"), std::string::npos) << error;
  // The gate works in place: the bad control is already +0.0 when the environment raises, so the message
  // names the vector, not the entry.
  EXPECT_NE(error.find("energy tank refused the gate of the actuator controls"), std::string::npos) << error;
  EXPECT_NE(error.find("not finite"), std::string::npos) << error;
  EXPECT_EQ(env.energy_tank().fault(), tank::TickStatus::fault_nonfinite_torque);
  // The tank zeroed the control it refused before the environment raised: nothing bad reached MuJoCo.
  EXPECT_EQ(env.data().ctrl[0], 0.0);
  EXPECT_FALSE(std::signbit(env.data().ctrl[0]));

  env.reset(0);
  EXPECT_EQ(env.energy_tank().fault(), tank::TickStatus::ok) << "reset() reopens the tank";
  EXPECT_EQ(env.energy_tank().fault_count(), 1u);
}

TEST(TankFaultEnv, AShapedGateRefusesANonFiniteControlToo) {
  PhysicsOptions options;
  options.gate_enabled = true;
  options.tank.initial_energy_j = 100.0;
  options.tank.power_limit_w = 10.0;  // the gate scales by gate_factors on the joint torques
  GlitchEnv env(options, /*glitch_at=*/3);
  env.reset(0);
  const std::string error = step_error(env);
  EXPECT_NE(error.find("environment 'glitch'"), std::string::npos) << error;
  EXPECT_NE(error.find("energy tank refused the gate of the joint torques"), std::string::npos) << error;
  EXPECT_NE(error.find("joint torque[0] is nan"), std::string::npos) << error;
  EXPECT_EQ(env.energy_tank().fault(), tank::TickStatus::fault_nonfinite_torque);
  EXPECT_EQ(env.data().ctrl[0], 0.0);
  EXPECT_FALSE(std::signbit(env.data().ctrl[0]));
}

}  // namespace
}  // namespace etank::sim
