#include "sim/joint_velocity_transducer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include "io/error.hpp"
#include "sim/model.hpp"

namespace etank::sim {

double gravity_compensation_torque(const mjModel& model, const mjData& data, int joint) {
  const int body = model.jnt_bodyid[joint];
  const double mass_kg = model.body_subtreemass[body];
  const mjtNum* axis = data.xaxis + 3 * joint;
  mjtNum weight_n[3];
  mju_scl3(weight_n, model.opt.gravity, mass_kg);
  if (model.jnt_type[joint] == mjJNT_SLIDE) return -mju_dot3(axis, weight_n);
  mjtNum lever_m[3], moment_nm[3];
  mju_sub3(lever_m, data.subtree_com + 3 * body, data.xanchor + 3 * joint);
  mju_cross(moment_nm, lever_m, weight_n);
  return -mju_dot3(axis, moment_nm);
}

JointVelocityTransducer::JointVelocityTransducer(const mjModel& model, JointVelocityConfig config)
    : held_ctrl_(model.nu, 0.0),
      max_velocity_rad_s_(config.max_velocity_rad_s),
      gravity_compensation_(config.gravity_compensation) {
  if (!(config.kp_scale > 0.0) || !std::isfinite(config.kp_scale)) {
    throw std::invalid_argument(fmt::format("joint-velocity transducer: kp_scale = {} must be > 0",
                                            config.kp_scale));
  }
  if (!(config.max_velocity_rad_s > 0.0) || !std::isfinite(config.max_velocity_rad_s)) {
    throw std::invalid_argument(fmt::format("joint-velocity transducer: max_velocity_rad_s = {} must be > 0",
                                            config.max_velocity_rad_s));
  }
  for (const std::string& name : config.velocity_actuators) {
    const int actuator =
        require_ranged_joint_motor(model, name, "joint-velocity transducer", "the torque limit that scales kp");
    const int joint = model.actuator_trnid[2 * actuator];
    velocity_actuators_.push_back({actuator, model.jnt_dofadr[joint], joint});
    const double range_width = model.actuator_ctrlrange[2 * actuator + 1] - model.actuator_ctrlrange[2 * actuator];
    kp_.push_back(config.kp_scale * range_width);
  }
  for (const HeldControl& held : config.held_controls) {
    held_ctrl_[require_id(model, mjOBJ_ACTUATOR, held.actuator)] = held.control;
  }
  for (const VelocityActuator& driven : velocity_actuators_) held_ctrl_[driven.actuator] = 0.0;
}

void JointVelocityTransducer::compute_controls(const mjModel& model, const mjData& data,
                                               std::span<const double> action, std::span<double> ctrl) {
  assert(action.size() == velocity_actuators_.size());
  assert(ctrl.size() == static_cast<std::size_t>(model.nu));
  std::copy(held_ctrl_.begin(), held_ctrl_.end(), ctrl.begin());
  for (std::size_t i = 0; i < velocity_actuators_.size(); ++i) {
    const VelocityActuator& driven = velocity_actuators_[i];
    const double target_rad_s = max_velocity_rad_s_ * std::clamp(action[i], -1.0, 1.0);
    double torque_nm = kp_[i] * (target_rad_s - data.qvel[driven.dof]);
    if (gravity_compensation_) torque_nm += gravity_compensation_torque(model, data, driven.joint);
    const mjtNum* range = model.actuator_ctrlrange + 2 * driven.actuator;
    ctrl[driven.actuator] = std::clamp(torque_nm, range[0], range[1]);
  }
}

}  // namespace etank::sim
