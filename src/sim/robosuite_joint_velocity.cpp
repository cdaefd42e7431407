#include "sim/robosuite_joint_velocity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <utility>
#include <stdexcept>

#include "io/error.hpp"
#include "sim/model.hpp"

namespace etank::sim {
namespace {

constexpr std::string_view kController = "robosuite joint-velocity controller";

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("robosuite joint-velocity controller: {} = {} must be > 0", what, value));
  }
}

double sign(double value) { return static_cast<double>((value > 0.0) - (value < 0.0)); }

}  // namespace

RobosuiteJointVelocityController::RobosuiteJointVelocityController(const mjModel& model,
                                                                   RobosuiteJointVelocityConfig config)
    : config_(std::move(config)) {
  require_positive(config_.kp_scale, "kp_scale");
  require_positive(config_.target_velocity_rad_s, "target_velocity_rad_s");
  require_positive(config_.finger_kp_n_per_m, "finger_kp_n_per_m");
  require_positive(config_.gripper_speed, "gripper_speed");
  for (const std::string& name : config_.arm_actuators) {
    ArmJoint joint;
    joint.actuator = require_ranged_joint_motor(model, name, kController, "its torque limit");
    joint.dof = model.jnt_dofadr[model.actuator_trnid[2 * joint.actuator]];
    joint.low_nm = model.actuator_ctrlrange[2 * joint.actuator];
    joint.high_nm = model.actuator_ctrlrange[2 * joint.actuator + 1];
    joint.kp = config_.kp_scale * (joint.high_nm - joint.low_nm);
    arm_.push_back(joint);
  }
  for (std::size_t i = 0; i < fingers_.size(); ++i) {
    Finger& finger = fingers_[i];
    finger.actuator = require_ranged_joint_motor(model, config_.finger_actuators[i], kController, "its torque limit");
    const int joint = model.actuator_trnid[2 * finger.actuator];
    if (!model.jnt_limited[joint]) {
      throw UserError(fmt::format("robosuite joint-velocity controller: finger '{}' has no joint range (the span of "
                                  "its position command)",
                                  config_.finger_actuators[i]));
    }
    finger.qpos = model.jnt_qposadr[joint];
    const mjtNum* range = model.jnt_range + 2 * joint;
    finger.range_mid_m = 0.5 * (range[0] + range[1]);
    finger.range_half_m = 0.5 * (range[1] - range[0]);
    finger.low_n = model.actuator_ctrlrange[2 * finger.actuator];
    finger.high_n = model.actuator_ctrlrange[2 * finger.actuator + 1];
  }
}

void RobosuiteJointVelocityController::reset() {
  for (ArmJoint& joint : arm_) {
    joint.last_error = 0.0;
    joint.summed_error = 0.0;
    joint.error_changes.fill(0.0);
  }
  gripper_command_.fill(0.0);
  ring_position_ = 0;
  saturated_ = false;
}

// One joint of joint_vel.py's run_controller; updates the joint's memory.
double RobosuiteJointVelocityController::arm_torque(const mjData& data, ArmJoint& joint, double action) {
  const double limit = config_.target_velocity_rad_s;
  const double target_rad_s = limit * std::clamp(action, -1.0, 1.0);
  const double measured_rad_s = std::clamp(data.qvel[joint.dof], -limit, limit);
  const double error = target_rad_s - measured_rad_s;
  joint.error_changes[ring_position_] = error - joint.last_error;
  joint.last_error = error;
  if (!saturated_) joint.summed_error += error;
  // robosuite averages the ring (np.mean), always all of its entries, zeros included.
  const double mean_change =
      std::accumulate(joint.error_changes.begin(), joint.error_changes.end(), 0.0) / kDerivativeWindow;
  return joint.kp * error + config_.integral_ratio * joint.kp * joint.summed_error +
         config_.derivative_ratio * joint.kp * mean_change + data.qfrc_bias[joint.dof];
}

void RobosuiteJointVelocityController::advance_gripper_command(double action) {
  const double step = config_.gripper_speed * sign(action);
  gripper_command_[0] = std::clamp(gripper_command_[0] - step, -1.0, 1.0);
  gripper_command_[1] = std::clamp(gripper_command_[1] + step, -1.0, 1.0);
}

void RobosuiteJointVelocityController::compute_controls(const mjModel& model, const mjData& data,
                                                        std::span<const double> action, std::span<double> ctrl) {
  assert(action.size() == action_size());
  assert(ctrl.size() == static_cast<std::size_t>(model.nu));
  (void)model;
  std::fill(ctrl.begin(), ctrl.end(), 0.0);
  bool clipped = false;
  for (std::size_t i = 0; i < arm_.size(); ++i) {
    ArmJoint& joint = arm_[i];
    const double torque_nm = arm_torque(data, joint, action[i]);
    const double applied_nm = std::clamp(torque_nm, joint.low_nm, joint.high_nm);
    clipped |= applied_nm != torque_nm;
    ctrl[joint.actuator] = applied_nm;
  }
  saturated_ = clipped;
  ring_position_ = (ring_position_ + 1) % kDerivativeWindow;

  advance_gripper_command(action[arm_.size()]);
  for (std::size_t i = 0; i < fingers_.size(); ++i) {
    const Finger& finger = fingers_[i];
    const double target_m = finger.range_mid_m + finger.range_half_m * gripper_command_[i];
    const double force_n = config_.finger_kp_n_per_m * (target_m - data.qpos[finger.qpos]);
    ctrl[finger.actuator] = std::clamp(force_n, finger.low_n, finger.high_n);
  }
}

}  // namespace etank::sim
