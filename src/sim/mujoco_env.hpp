#pragma once
// The one loop the data travels, shared by every MuJoCo task. Per agent step (control_dt):
//
//   for each physics substep (physics_dt):
//     transducer: action → actuator controls, from the state at the substep start
//     tank gate (eq:tanksCheck): zero controls once the tank is depleted (if gating is enabled)
//     MuJoCo: actuation, dynamics, integration (RK4 or the Euler family)
//     tank update (eq:defek/eq:deltaenergy) with the joint torque MuJoCo applied during the substep
//       (qfrc_actuator: gear and force limits included) and the displacement over that same substep
//     port work W of the external wrenches (xfrc_applied) over the substep
//   observation, reward, metrics, mechanical energy E (MuJoCo's potential + kinetic), passivity residual
//     r_k = (E_{k+1} + e_{k+1}) − (E_k + e_k) − W_k  (eq:passivityEnvDisc), with e_k − e0 from the tank's
//     exact books, so r_k does not carry the rounding of a level near a large e0
//
// The tank lives here, so ê is measured even without gating (--tank off, the way e* is estimated); it is
// reset to e0 at every reset(). It is the paper's single tank, or a tank of named ports when
// PhysicsOptions::tank_ports names the task's joint groups (TaskSpec::joint_groups: the Door's arm and
// gripper): each port books its slice of the joints, all share one level, and StepInfo reports each port's ê. A task (envs/pendulum.cpp, envs/door.cpp) only says what is special to it:
// its spec, reset distribution, observation, reward, metrics and termination.
//
// A task's declared sizes are checked against what it writes at every reset(): observe must write exactly
// TaskSpec::observation_size values and compute_metrics one per metric name, no fewer (a component left
// unwritten) and no more (past the end: caught by a guard after the buffer); otherwise reset() throws UserError
// naming the task, the method and the counts. (Costs one extra observe and compute_metrics per reset.)
//
// Actuator requirements (checked at construction, UserError otherwise): every actuator drives one hinge or
// slide joint directly (joint transmission), has no activation dynamics and no bias term, so that zero
// control means zero torque (what the gate relies on) and qfrc_actuator is held constant over the substep.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/env.hpp"
#include "sim/model.hpp"
#include "sim/transducer.hpp"
#include "tank/configured_tank.hpp"
#include "tank/passivity_monitor.hpp"

namespace etank::sim {

// A named set of the task's actuated joints (by MJCF joint name) that a tank port may account alone, e.g.
// the Door's arm and gripper. A task's groups are consecutive slices of its accounted joints, in order.
struct JointGroup {
  std::string name;
  std::vector<std::string> joints;
};

// What a task says about itself; the base adds physics_dt_s, action_size and joint_count.
struct TaskSpec {
  std::string name;
  std::size_t observation_size = 0;
  double reward_min = 0.0;
  double reward_max = 1.0;
  double control_dt_s = 0.02;  // must be a whole number of physics timesteps
  int max_episode_steps = 0;
  std::vector<std::string> metric_names;
  std::vector<JointGroup> joint_groups;  // what tank ports may name; a task without groups takes no ports
};

struct PhysicsOptions {
  tank::TankConfig tank;
  // Named ports of the tank (empty: the paper's single tank): each must name the task's joint groups, all of
  // them, in the task's order, with the group's joint count as its dofs (UserError otherwise).
  std::vector<tank::TankPort> tank_ports;
  bool gate_enabled = false;            // eq:tanksCheck on (inference, extended_*) or off (e* estimation)
  double passivity_tolerance_j = 1e-6;  // a step with r_k above this counts as a violation
};

using TransducerFactory = std::function<std::unique_ptr<Transducer>(const mjModel&)>;

class MujocoEnv : public core::Env {
 public:
  const core::EnvSpec& spec() const override { return spec_; }
  core::ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) final;
  core::StepResult step(std::span<const double> action) final;

  // The environment port (the paper's s-environment): a wrench held on a body until changed or reset,
  // as MuJoCo's xfrc_applied — world frame, acting at the body's centre of mass. Its work over each substep
  // is F·Δx_com + T·Δθ (exact for a constant wrench; Δθ exact for rotation about a fixed axis).
  void set_external_wrench(int body_id, const double (&force_n)[3], const double (&torque_nm)[3]);
  void clear_external_wrenches();
  int body_id(std::string_view name) const;  // throws UserError listing the bodies

  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }
  const tank::ConfiguredTank& energy_tank() const { return tank_; }
  const tank::PassivityMonitor& passivity_monitor() const { return monitor_; }
  bool gate_enabled() const { return gate_enabled_; }
  std::span<const int> accounted_dofs() const { return accounted_dofs_; }
  double mechanical_energy_j() const { return data_->energy[0] + data_->energy[1]; }

 protected:
  MujocoEnv(ModelPtr model, TaskSpec task, PhysicsOptions options, const TransducerFactory& make_transducer);

  // After mj_resetData: write the episode's initial qpos/qvel (the base then runs mj_forward).
  virtual void reset_state(mjData& data, std::mt19937_64& rng) = 0;
  virtual void observe(const mjData& data, std::span<double> observation) const = 0;
  // Reward of the step that led to `data`; mean_torque_nm is the joint torque applied during it.
  virtual double reward(const mjData& data, std::span<const double> mean_torque_nm) const = 0;
  virtual void compute_metrics(const mjData& data, std::span<double> metrics) const = 0;
  virtual bool is_terminal(const mjData& data) const {
    (void)data;
    return false;
  }
  // Bookkeeping a task does at the physics rate or across a step (e.g. the Cheetah's forward velocity and
  // positive power); both do nothing unless a task overrides them. begin_step sees the state the agent step
  // starts from; end_substep runs after each substep's tank update with the torque MuJoCo applied to each
  // accounted joint during the substep and that joint's displacement over it (τ_i·Δq_i is the exact work of
  // the held torque, what the tank books).
  virtual void begin_step(const mjData& data) { (void)data; }
  virtual void end_substep(std::span<const double> joint_torque, std::span<const double> joint_displacement) {
    (void)joint_torque;
    (void)joint_displacement;
  }

 private:
  void collect_accounted_joints();
  void check_tank_ports(const std::vector<tank::TankPort>& ports, const TaskSpec& task) const;
  void read_applied_torque();
  void check_action(std::span<const double> action) const;
  void run_substep(std::span<const double> action);
  void gate_controls(std::span<double> ctrl);  // the tank's factor applied to the actuator controls
  // A tank fault as a UserError naming the call, the time and the first non-finite entry of its inputs.
  struct TankInput {
    std::span<const double> values;
    std::string_view name;
  };
  [[noreturn, gnu::cold]] void refuse_tank_fault(std::string_view call, tank::TickStatus status, TankInput first,
                                                 TankInput second) const;
  void check_shaped_gate_actuators() const;
  void check_task_writes();  // observe and compute_metrics against the spec's sizes (mujoco_env_checks.cpp)
  void integrate_substep();  // leaves MuJoCo's position/velocity stages computed for the new state
  double substep_port_work_j() const;
  void save_substep_start();
  void check_simulation_healthy() const;
  core::StepInfo make_info(double delta_e_j, double port_work_j, double residual_j);

  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<Transducer> transducer_;
  core::EnvSpec spec_;
  int substeps_ = 1;
  bool gate_enabled_;
  tank::ConfiguredTank tank_;  // the plain tank, or one of named ports (one seam: tank/configured_tank.hpp)
  tank::PassivityMonitor monitor_;
  std::mt19937_64 rng_{0};

  std::vector<int> accounted_dofs_;   // dof index of each accounted joint
  std::vector<int> accounted_qpos_;   // qpos index of each accounted joint
  std::vector<int> actuator_joint_;   // index in accounted_dofs_ of each actuator's joint
  bool shaped_gate_ = false;          // smooth band or power limit: the gate scales rather than switches
  std::vector<int> wrenched_bodies_;  // bodies with a non-zero xfrc_applied (capacity nbody)
  double storage_j_ = 0.0;            // 𝓔_k = E_k + e_k at the start of the current step

  // Per-step buffers, sized once: a step allocates nothing.
  std::vector<double> qpos_start_;       // nq, at the substep start
  std::vector<double> body_com_start_;   // 3·nbody
  std::vector<double> body_quat_start_;  // 4·nbody
  std::vector<double> displacement_;     // nv, over the substep
  std::vector<double> substep_dq_;       // accounted joints
  std::vector<double> substep_tau_;      // accounted joints [N·m or N]
  std::vector<double> gate_tau_;         // accounted joints: torque the controls would apply, before the gate
  std::vector<double> gate_qdot_;        // accounted joints: velocity at the substep's start
  std::vector<double> gate_factor_;      // accounted joints: the tank's factor for each joint's torque
  std::vector<double> port_spent_j_;     // the tank's ports: ê of each
  std::vector<double> tau_sum_;
  std::vector<double> tau_mean_;
  std::vector<double> q_;
  std::vector<double> qdot_;
  std::vector<double> observation_;
  std::vector<double> metrics_;
  static constexpr std::size_t kWriteGuard = 16;  // entries after a declared size that must stay untouched
  std::vector<double> write_check_;  // larger of the two sizes + a guard: what a task writes, checked at reset
  double substep_delta_e_j_ = 0.0;
  double substep_port_work_j_ = 0.0;
};

}  // namespace etank::sim
