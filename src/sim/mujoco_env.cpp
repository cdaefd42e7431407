#include "sim/mujoco_env.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include "io/error.hpp"

namespace etank::sim {
namespace {

int whole_substeps(const mjModel& model, double control_dt_s, const std::string& name) {
  const double physics_dt_s = model.opt.timestep;
  const double ratio = control_dt_s / physics_dt_s;
  const long rounded = std::lround(ratio);
  if (!(physics_dt_s > 0.0) || rounded < 1 || std::abs(ratio - static_cast<double>(rounded)) > 1e-9) {
    throw UserError(
        fmt::format("environment '{}': control period {} s is not a whole number of physics "
                    "timesteps ({} s)",
                    name, control_dt_s, physics_dt_s));
  }
  return static_cast<int>(rounded);
}

// A non-finite observation or reward would be stored in a replay buffer or averaged into a figure without a
// trace, so it stops the episode here, naming the quantity and the simulated time.
void require_finite_outputs(const std::string& env_name, double time_s, std::span<const double> observation,
                            double reward) {
  for (std::size_t i = 0; i < observation.size(); ++i) {
    if (!std::isfinite(observation[i])) {
      throw UserError(fmt::format("environment '{}': observation component {} is {} at t = {} s", env_name, i,
                                  observation[i], time_s));
    }
  }
  if (!std::isfinite(reward)) {
    throw UserError(fmt::format("environment '{}': reward is {} at t = {} s", env_name, reward, time_s));
  }
}

}  // namespace

MujocoEnv::MujocoEnv(ModelPtr model, TaskSpec task, PhysicsOptions options,
                     const TransducerFactory& make_transducer)
    : model_(std::move(model)),
      gate_enabled_(options.gate_enabled),
      // The tank's tick is the physics step: the recharge, if any, is P_in·timestep per substep.
      tank_(options.tank, options.tank_ports, model_->opt.timestep),
      monitor_(options.passivity_tolerance_j) {
  assert(model_ != nullptr);
  // The passivity check needs MuJoCo's own E = potential + kinetic energy, whatever the MJCF says.
  model_->opt.enableflags |= mjENBL_ENERGY;
  data_ = make_data(*model_);
  collect_accounted_joints();
  if (!options.tank_ports.empty()) check_tank_ports(options.tank_ports, task);
  transducer_ = make_transducer(*model_);
  assert(transducer_ != nullptr);

  substeps_ = whole_substeps(*model_, task.control_dt_s, task.name);
  spec_.name = task.name;
  spec_.observation_size = task.observation_size;
  spec_.action_size = transducer_->action_size();
  spec_.reward_min = task.reward_min;
  spec_.reward_max = task.reward_max;
  spec_.physics_dt_s = model_->opt.timestep;
  spec_.control_dt_s = task.control_dt_s;
  spec_.max_episode_steps = task.max_episode_steps;
  spec_.joint_count = accounted_dofs_.size();
  spec_.metric_names = std::move(task.metric_names);
  for (std::size_t i = 0; i < tank_.port_count(); ++i) spec_.tank_port_names.push_back(tank_.port(i).name);
  port_spent_j_.resize(tank_.port_count());

  const std::size_t joints = accounted_dofs_.size();
  wrenched_bodies_.reserve(model_->nbody);
  qpos_start_.resize(model_->nq);
  body_com_start_.resize(3 * model_->nbody);
  body_quat_start_.resize(4 * model_->nbody);
  displacement_.resize(model_->nv);
  for (auto* buffer : {&substep_dq_, &substep_tau_, &gate_tau_, &gate_qdot_, &gate_factor_, &tau_sum_, &tau_mean_,
                       &q_, &qdot_})
    buffer->resize(joints);
  shaped_gate_ = gate_enabled_ && (options.tank.smooth_band_j > 0.0 || tank_.has_power_limit());
  if (shaped_gate_) check_shaped_gate_actuators();
  observation_.resize(spec_.observation_size);
  metrics_.resize(spec_.metric_names.size());
  write_check_.resize(std::max(observation_.size(), metrics_.size()) + kWriteGuard);
}

int MujocoEnv::body_id(std::string_view name) const { return require_id(*model_, mjOBJ_BODY, name); }

void MujocoEnv::set_external_wrench(int body, const double (&force_n)[3], const double (&torque_nm)[3]) {
  assert(body > 0 && body < model_->nbody);  // body 0 is the world
  mjtNum* wrench = data_->xfrc_applied + 6 * body;
  std::copy(force_n, force_n + 3, wrench);
  std::copy(torque_nm, torque_nm + 3, wrench + 3);
  if (std::find(wrenched_bodies_.begin(), wrenched_bodies_.end(), body) == wrenched_bodies_.end()) {
    wrenched_bodies_.push_back(body);  // capacity reserved: no allocation
  }
}

void MujocoEnv::clear_external_wrenches() {
  mju_zero(data_->xfrc_applied, 6 * model_->nbody);
  wrenched_bodies_.clear();
}

core::ResetResult MujocoEnv::reset(std::optional<std::uint64_t> seed) {
  if (seed) rng_.seed(*seed);
  mj_resetData(model_.get(), data_.get());
  clear_external_wrenches();
  reset_state(*data_, rng_);
  mj_forward(model_.get(), data_.get());
  transducer_->reset();
  tank_.reset();
  monitor_.reset();
  storage_j_ = mechanical_energy_j() + tank_.level_change_j();
  std::fill(tau_sum_.begin(), tau_sum_.end(), 0.0);
  std::fill(tau_mean_.begin(), tau_mean_.end(), 0.0);
  check_task_writes();
  observe(*data_, observation_);
  require_finite_outputs(spec_.name, data_->time, observation_, 0.0);
  core::ResetResult result;
  result.observation = observation_;
  result.info = make_info(0.0, 0.0, core::StepInfo::kNotAvailable);
  return result;
}

core::StepResult MujocoEnv::step(std::span<const double> action) {
  check_action(action);
  begin_step(*data_);
  std::fill(tau_sum_.begin(), tau_sum_.end(), 0.0);
  double delta_e_j = 0.0;
  double port_work_j = 0.0;
  const double recharged_before_j = tank_.recharged();
  for (int substep = 0; substep < substeps_; ++substep) {
    run_substep(action);
    delta_e_j += substep_delta_e_j_;
    port_work_j += substep_port_work_j_;
  }
  check_simulation_healthy();
  for (std::size_t i = 0; i < tau_sum_.size(); ++i) tau_mean_[i] = tau_sum_[i] / substeps_;

  // e_k − e0 rather than e_k: the constant e0 cancels in r_k, and its rounding (2⁻¹³ J at 1e12 J) would not.
  const double storage_after_j = mechanical_energy_j() + tank_.level_change_j();
  // A recharge is work supplied to the storage through a port of its own (the charger's), not by the plant.
  const double charge_j = tank_.recharged() - recharged_before_j;
  const double residual_j = monitor_.record(storage_j_, storage_after_j, port_work_j + charge_j);
  storage_j_ = storage_after_j;

  core::StepResult result;
  observe(*data_, observation_);
  result.observation = observation_;
  result.reward = reward(*data_, tau_mean_);
  result.terminated = is_terminal(*data_);
  require_finite_outputs(spec_.name, data_->time, result.observation, result.reward);
  result.info = make_info(delta_e_j, port_work_j, residual_j);
  return result;
}

// One physics substep of the loop in the header comment.
void MujocoEnv::run_substep(std::span<const double> action) {
  std::span<double> ctrl(data_->ctrl, model_->nu);
  transducer_->compute_controls(*model_, *data_, action, ctrl);
  if (gate_enabled_) gate_controls(ctrl);
  save_substep_start();
  integrate_substep();

  mj_differentiatePos(model_.get(), displacement_.data(), 1.0, qpos_start_.data(), data_->qpos);
  for (std::size_t i = 0; i < accounted_dofs_.size(); ++i) {
    substep_dq_[i] = displacement_[accounted_dofs_[i]];
    tau_sum_[i] += substep_tau_[i];
  }
  const tank::TankUpdate booked = tank_.update_with_displacement(substep_tau_, substep_dq_);
  if (tank::is_fault(booked.status)) [[unlikely]] {
    refuse_tank_fault("update with the applied torques", booked.status, {substep_tau_, "applied torque"},
                      {substep_dq_, "displacement"});
  }
  substep_delta_e_j_ = booked.energy_j;
  substep_port_work_j_ = substep_port_work_j();
  end_substep(substep_tau_, substep_dq_);
}

// The tank fails closed and never throws (tank/tick_status.hpp); the environment is where a fault becomes the
// error a user sees, naming the environment, the time and the first non-finite entry.
void MujocoEnv::refuse_tank_fault(std::string_view call, tank::TickStatus status, TankInput first,
                                  TankInput second) const {
  std::string culprit;
  for (const TankInput& input : {first, second}) {
    const auto bad = std::find_if(input.values.begin(), input.values.end(), [](double v) { return !std::isfinite(v); });
    if (bad != input.values.end()) {
      culprit = fmt::format(" ({}[{}] is {})", input.name, bad - input.values.begin(), *bad);
      break;
    }
  }
  throw UserError(fmt::format("environment '{}': the energy tank refused the {} at t = {} s: {}{}", spec_.name,
                              call, data_->time, tank::describe(status), culprit));
}

void MujocoEnv::gate_controls(std::span<double> ctrl) {
  if (!shaped_gate_) {
    // The paper's switch: all or nothing, bit for bit as it always was.
    const tank::TickStatus gated = tank_.gate(ctrl, ctrl);
    // In place: on a fault the controls are already +0.0, so the message can name the vector only.
    if (tank::is_fault(gated)) [[unlikely]] refuse_tank_fault("gate of the actuator controls", gated, {}, {});
    return;
  }
  // MuJoCo clamps the control (ctrlrange) and the force (forcerange) after the gate, which would undo the
  // scaling of a saturated control. So each control is first replaced by the one that gives the same force
  // with nothing clamped; the torque it applies to its joint is gear · gain · control, and scaling the
  // control by α scales the joint torque by α exactly.
  std::fill(gate_tau_.begin(), gate_tau_.end(), 0.0);
  for (int a = 0; a < model_->nu; ++a) {
    const double gain = model_->actuator_gainprm[a * mjNGAIN];
    double control = ctrl[a];
    if (model_->actuator_ctrllimited[a]) {
      control = std::clamp(control, model_->actuator_ctrlrange[2 * a], model_->actuator_ctrlrange[2 * a + 1]);
    }
    double force = gain * control;
    if (model_->actuator_forcelimited[a]) {
      force = std::clamp(force, model_->actuator_forcerange[2 * a], model_->actuator_forcerange[2 * a + 1]);
    }
    ctrl[a] = force / gain;
    gate_tau_[actuator_joint_[a]] += model_->actuator_gear[6 * a] * force;
  }
  for (std::size_t i = 0; i < accounted_dofs_.size(); ++i) gate_qdot_[i] = data_->qvel[accounted_dofs_[i]];
  // One factor per joint (a ported tank's ports may be limited differently); each control is scaled by the
  // factor of the joint it drives.
  const tank::TickStatus gated = tank_.gate_factors(gate_tau_, gate_qdot_, gate_factor_);
  if (tank::is_fault(gated)) [[unlikely]] {
    std::fill(ctrl.begin(), ctrl.end(), 0.0);  // fail closed as the tank does: NaN · 0 would still be NaN
    refuse_tank_fault("gate of the joint torques", gated, {gate_tau_, "joint torque"}, {gate_qdot_, "joint velocity"});
  }
  for (int a = 0; a < model_->nu; ++a) ctrl[a] *= gate_factor_[actuator_joint_[a]];
}

void MujocoEnv::save_substep_start() {
  std::copy(data_->qpos, data_->qpos + model_->nq, qpos_start_.begin());
  for (int body : wrenched_bodies_) {
    std::copy(data_->xipos + 3 * body, data_->xipos + 3 * body + 3, body_com_start_.begin() + 3 * body);
    std::copy(data_->xquat + 4 * body, data_->xquat + 4 * body + 4, body_quat_start_.begin() + 4 * body);
  }
}

// MuJoCo's mj_step split where the torque must be read: it is the actuator force of the substep's start
// state and is held over the substep (controls are constant; bias-free motors have constant moment arms).
void MujocoEnv::integrate_substep() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  if (m->opt.integrator == mjINT_RK4) {
    mj_forwardSkip(m, d, mjSTAGE_VEL, 0);  // position/velocity stages are current: actuation onwards
    read_applied_torque();
    mj_checkAcc(m, d);
    mj_RungeKutta(m, d, 4);
  } else {
    mj_step2(m, d);  // Euler or implicit: forces evaluated once, at the start state
    read_applied_torque();
  }
  // Position and velocity stages (and MuJoCo's energy) of the new state: the next substep's start, or
  // E_{k+1} and the observation after the last substep — no extra mj_forward per step.
  mj_step1(m, d);
}

void MujocoEnv::read_applied_torque() {
  for (std::size_t i = 0; i < accounted_dofs_.size(); ++i) {
    substep_tau_[i] = data_->qfrc_actuator[accounted_dofs_[i]];
  }
}

double MujocoEnv::substep_port_work_j() const {
  double work_j = 0.0;
  for (int body : wrenched_bodies_) {
    const mjtNum* wrench = data_->xfrc_applied + 6 * body;
    const mjtNum* com_start = body_com_start_.data() + 3 * body;
    const mjtNum* com_end = data_->xipos + 3 * body;
    for (int axis = 0; axis < 3; ++axis) work_j += wrench[axis] * (com_end[axis] - com_start[axis]);
    mjtNum rotation_local[3], rotation_world[3];
    mju_subQuat(rotation_local, data_->xquat + 4 * body, body_quat_start_.data() + 4 * body);
    mju_rotVecQuat(rotation_world, rotation_local, body_quat_start_.data() + 4 * body);
    work_j += mju_dot3(wrench + 3, rotation_world);
  }
  return work_j;
}

void MujocoEnv::check_action(std::span<const double> action) const {
  if (action.size() != spec_.action_size) {
    throw std::invalid_argument(fmt::format("environment '{}': action has {} components, expected {}",
                                            spec_.name, action.size(), spec_.action_size));
  }
  for (std::size_t i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i])) {
      throw std::invalid_argument(
          fmt::format("environment '{}': action component {} is {}", spec_.name, i, action[i]));
    }
  }
}

// MuJoCo silently resets the state on NaN/huge values (and counts a warning): that would fake the energy
// books, so it is an error here — a UserError, since inputs cause it (a huge --force, an unstable model).
void MujocoEnv::check_simulation_healthy() const {
  for (int warning : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
    if (data_->warning[warning].number > 0) {
      throw UserError(
          fmt::format("environment '{}': simulation diverged at t = {} s (MuJoCo "
                      "reset a non-finite state)",
                      spec_.name, data_->time));
    }
  }
}

core::StepInfo MujocoEnv::make_info(double delta_e_j, double port_work_j, double residual_j) {
  for (std::size_t i = 0; i < accounted_dofs_.size(); ++i) {
    q_[i] = data_->qpos[accounted_qpos_[i]];
    qdot_[i] = data_->qvel[accounted_dofs_[i]];
  }
  compute_metrics(*data_, metrics_);
  core::StepInfo info;
  info.delta_e_j = delta_e_j;
  info.tank_level_j = tank_.level();
  info.energy_spent_j = tank_.spent();
  for (std::size_t i = 0; i < port_spent_j_.size(); ++i) port_spent_j_[i] = tank_.port_spent(i);
  info.tank_port_spent_j = port_spent_j_;
  info.tank_depleted = tank_.depleted();
  info.mech_energy_j = mechanical_energy_j();
  info.port_work_j = port_work_j;
  info.passivity_residual_j = residual_j;
  info.q = q_;
  info.qdot = qdot_;
  info.tau = tau_mean_;
  info.metrics = metrics_;
  return info;
}

}  // namespace etank::sim
