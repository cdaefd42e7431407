// The joint-velocity transducer: kp scaled by the torque range, exact gravity compensation (MuJoCo's
// qfrc_bias at zero velocity), torque limits, held controls, and bad configurations.
#include <gtest/gtest.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "envs/door.hpp"
#include "io/error.hpp"
#include "sim/joint_velocity_transducer.hpp"
#include "sim/model.hpp"

namespace etank {
namespace {

std::vector<std::string> arm_actuators() {
  std::vector<std::string> names;
  for (int i = 1; i <= 7; ++i) names.push_back("joint" + std::to_string(i));
  return names;
}

class JointVelocityTransducerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = sim::load_model(sim::find_asset(envs::kDoorAsset));
    data_ = sim::make_data(*model_);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> angle(-1.0, 1.0), speed(-0.5, 0.5);
    for (int j = 0; j < 7; ++j) {
      data_->qpos[j] = angle(rng) + (j == 3 ? -1.6 : 0.0) + (j == 5 ? 1.6 : 0.0);  // inside joint 4/6 ranges
      data_->qvel[j] = speed(rng);
    }
    mj_forward(model_.get(), data_.get());
  }
  int dof(int arm_joint) const {
    const std::string name = "joint" + std::to_string(arm_joint + 1);
    return model_->jnt_dofadr[sim::require_id(*model_, mjOBJ_JOINT, name)];
  }
  sim::JointVelocityConfig config() const {
    sim::JointVelocityConfig c;
    c.velocity_actuators = arm_actuators();
    c.held_controls = {{"finger_left", 20.0}, {"finger_right", 20.0}};
    return c;
  }

  sim::ModelPtr model_;
  sim::DataPtr data_;
};

TEST_F(JointVelocityTransducerTest, KpIsTheScaleTimesEachActuatorsTorqueRange) {
  const sim::JointVelocityTransducer transducer(*model_, config());
  EXPECT_EQ(transducer.action_size(), 7u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(transducer.kp(i), 0.03 * 174.0, 1e-12);
  for (int i = 4; i < 7; ++i) EXPECT_NEAR(transducer.kp(i), 0.03 * 24.0, 1e-12);
}

TEST_F(JointVelocityTransducerTest, GravityCompensationEqualsTheGravityPartOfQfrcBias) {
  // Gravity part of qfrc_bias = qfrc_bias with all velocities zero (MuJoCo's recursive Newton-Euler).
  sim::DataPtr at_rest = sim::make_data(*model_);
  mju_copy(at_rest->qpos, data_->qpos, model_->nq);
  mj_forward(model_.get(), at_rest.get());
  for (int j = 0; j < 7; ++j) {
    const std::string name = "joint" + std::to_string(j + 1);
    const int joint = sim::require_id(*model_, mjOBJ_JOINT, name);
    const double expected = at_rest->qfrc_bias[dof(j)];
    EXPECT_NEAR(sim::gravity_compensation_torque(*model_, *data_, joint), expected, 1e-9 * (1.0 + std::abs(expected)))
        << name;
  }
  const int finger = sim::require_id(*model_, mjOBJ_JOINT, "finger_left");
  EXPECT_NEAR(sim::gravity_compensation_torque(*model_, *data_, finger), at_rest->qfrc_bias[model_->jnt_dofadr[finger]],
              1e-9);
}

TEST_F(JointVelocityTransducerTest, ControlIsVelocityErrorTimesKpPlusGravityWithinTheTorqueLimits) {
  sim::JointVelocityTransducer transducer(*model_, config());
  const std::array<double, 7> action = {0.5, -0.3, 0.2, 1.0, -1.0, 0.1, 0.0};
  std::vector<double> ctrl(model_->nu);
  transducer.compute_controls(*model_, *data_, action, ctrl);
  for (int j = 0; j < 7; ++j) {
    const std::string name = "joint" + std::to_string(j + 1);
    const int joint = sim::require_id(*model_, mjOBJ_JOINT, name);
    const int actuator = sim::require_id(*model_, mjOBJ_ACTUATOR, name);
    const double limit = model_->actuator_ctrlrange[2 * actuator + 1];
    const double expected = transducer.kp(j) * (action[j] - data_->qvel[dof(j)]) +
                            sim::gravity_compensation_torque(*model_, *data_, joint);
    EXPECT_NEAR(ctrl[actuator], std::clamp(expected, -limit, limit), 1e-12) << name;
  }
  EXPECT_EQ(ctrl[sim::require_id(*model_, mjOBJ_ACTUATOR, "finger_left")], 20.0);
  EXPECT_EQ(ctrl[sim::require_id(*model_, mjOBJ_ACTUATOR, "finger_right")], 20.0);
}

TEST_F(JointVelocityTransducerTest, TorqueIsClippedToTheActuatorLimit) {
  sim::JointVelocityConfig strong = config();
  strong.kp_scale = 10.0;  // kp = 1740 N·m·s/rad: any velocity error saturates
  strong.gravity_compensation = false;
  sim::JointVelocityTransducer transducer(*model_, strong);
  const std::array<double, 7> action = {1, -1, 1, -1, 1, -1, 1};
  std::vector<double> ctrl(model_->nu);
  transducer.compute_controls(*model_, *data_, action, ctrl);
  for (int j = 0; j < 7; ++j) {
    const double limit = j < 4 ? 87.0 : 12.0;
    EXPECT_EQ(std::abs(ctrl[j]), limit) << "joint" << j + 1;
    EXPECT_EQ(ctrl[j] > 0, action[j] > 0) << "joint" << j + 1;
  }
}

// With the arm at rest and zero action, gravity compensation holds it; without, it sags.
double sag_after_one_second(const mjModel& model, bool gravity_compensation) {
  sim::DataPtr data = sim::make_data(model);
  using std::numbers::pi;
  const std::array<double, 7> q0 = {0.0, pi / 16, 0.0, -pi / 2 - pi / 3, 0.0, pi - 0.2, pi / 4};
  for (int j = 0; j < 7; ++j) data->qpos[j] = q0[j];
  mj_forward(&model, data.get());
  sim::JointVelocityConfig c;
  c.velocity_actuators = arm_actuators();
  c.gravity_compensation = gravity_compensation;
  sim::JointVelocityTransducer transducer(model, c);
  const std::array<double, 7> zero{};
  std::vector<double> ctrl(model.nu);
  for (int step = 0; step < 500; ++step) {
    mj_step1(&model, data.get());
    transducer.compute_controls(model, *data, zero, ctrl);
    mju_copy(data->ctrl, ctrl.data(), model.nu);
    mj_step2(&model, data.get());
  }
  double drift = 0.0;
  for (int j = 0; j < 7; ++j) drift = std::max(drift, std::abs(data->qpos[j] - q0[j]));
  return drift;
}

TEST_F(JointVelocityTransducerTest, GravityCompensationHoldsTheArm) {
  EXPECT_LT(sag_after_one_second(*model_, true), 0.01);
  EXPECT_GT(sag_after_one_second(*model_, false), 0.1);
}

TEST_F(JointVelocityTransducerTest, RefusesUnknownActuatorsAndBadGains) {
  sim::JointVelocityConfig unknown = config();
  unknown.velocity_actuators.push_back("elbow");
  EXPECT_THROW(sim::JointVelocityTransducer(*model_, unknown), UserError);
  sim::JointVelocityConfig zero_gain = config();
  zero_gain.kp_scale = 0.0;
  EXPECT_THROW(sim::JointVelocityTransducer(*model_, zero_gain), std::invalid_argument);
  sim::JointVelocityConfig nan_speed = config();
  nan_speed.max_velocity_rad_s = std::nan("");
  EXPECT_THROW(sim::JointVelocityTransducer(*model_, nan_speed), std::invalid_argument);
}

}  // namespace
}  // namespace etank
