// door_robosuite: robosuite v1.0's Door for robosuite-benchmark's agents. The observation against a state
// computed by hand from MuJoCo's data (order, frames, signs, the quaternion as x y z w), the controller's law
// on its first substep by hand, the 8th action component driving the gripper, determinism, and the energy
// books: the tank is fed every actuator's torque of every physics step, and the passivity residual closes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "envs/door_robosuite.hpp"
#include "sim/model.hpp"
#include "sim/robosuite_joint_velocity.hpp"
#include "stack/registry.hpp"

namespace etank {
namespace {

using O = envs::RobosuiteDoorObservation;
using std::numbers::pi;

constexpr int kArmJoints = 7;
constexpr int kSubsteps = 25;
const std::array<double, 8> kSomeAction = {0.3, -0.2, 0.1, 0.4, -0.5, 0.2, 0.9, 1.0};

std::unique_ptr<sim::MujocoEnv> make_env(double initial_energy_j = 1e6) {
  sim::PhysicsOptions options;
  options.tank.initial_energy_j = initial_energy_j;
  return envs::make_door_robosuite(sim::find_asset(envs::kDoorRobosuiteAsset), options);
}

sim::RobosuiteJointVelocityConfig controller_config() {
  sim::RobosuiteJointVelocityConfig config;
  for (int i = 1; i <= kArmJoints; ++i) config.arm_actuators.push_back("joint" + std::to_string(i));
  config.finger_actuators = {"finger_joint1", "finger_joint2"};
  return config;
}

// A raw MuJoCo copy of the environment's current state, forwarded.
struct RawCopy {
  sim::ModelPtr model = sim::load_model(sim::find_asset(envs::kDoorRobosuiteAsset));
  sim::DataPtr data = sim::make_data(*model);

  explicit RawCopy(const sim::MujocoEnv& env) {
    const mjData& source = env.data();
    mju_copy(data->qpos, source.qpos, model->nq);
    mju_copy(data->qvel, source.qvel, model->nv);
    mju_copy(data->mocap_pos, source.mocap_pos, 3 * model->nmocap);
    mju_copy(data->mocap_quat, source.mocap_quat, 4 * model->nmocap);
    mj_forward(model.get(), data.get());
  }
  int id(mjtObj type, const char* name) const { return sim::require_id(*model, type, name); }
  const double* site(const char* name) const { return data->site_xpos + 3 * id(mjOBJ_SITE, name); }
  double joint_qpos(const char* name) const { return data->qpos[model->jnt_qposadr[id(mjOBJ_JOINT, name)]]; }
  double joint_qvel(const char* name) const { return data->qvel[model->jnt_dofadr[id(mjOBJ_JOINT, name)]]; }
};

// The 46 values as robosuite v1.0 builds them (SingleArm.get_observations, then Door._get_observation),
// written out from MuJoCo's data independently of the environment's code.
std::vector<double> robosuite_observation(const RawCopy& raw) {
  std::vector<double> obs;
  for (int i = 1; i <= kArmJoints; ++i) obs.push_back(std::sin(raw.joint_qpos(("joint" + std::to_string(i)).c_str())));
  for (int i = 1; i <= kArmJoints; ++i) obs.push_back(std::cos(raw.joint_qpos(("joint" + std::to_string(i)).c_str())));
  for (int i = 1; i <= kArmJoints; ++i) obs.push_back(raw.joint_qvel(("joint" + std::to_string(i)).c_str()));
  const double* eef = raw.site("grip_site");
  obs.insert(obs.end(), eef, eef + 3);
  const double* wxyz = raw.data->xquat + 4 * raw.id(mjOBJ_BODY, "hand");
  obs.insert(obs.end(), {wxyz[1], wxyz[2], wxyz[3], wxyz[0]});  // T.convert_quat(..., to="xyzw")
  obs.insert(obs.end(), {raw.joint_qpos("finger_joint1"), raw.joint_qpos("finger_joint2")});
  obs.insert(obs.end(), {raw.joint_qvel("finger_joint1"), raw.joint_qvel("finger_joint2")});
  const double* door = raw.data->xpos + 3 * raw.id(mjOBJ_BODY, "door");
  const double* handle = raw.site("door_handle");
  obs.insert(obs.end(), door, door + 3);
  obs.insert(obs.end(), handle, handle + 3);
  for (int axis = 0; axis < 3; ++axis) obs.push_back(door[axis] - eef[axis]);
  for (int axis = 0; axis < 3; ++axis) obs.push_back(handle[axis] - eef[axis]);
  obs.push_back(raw.joint_qpos("door_hinge"));
  obs.push_back(raw.joint_qpos("latch_joint"));
  return obs;
}

TEST(DoorRobosuite, SpecIsTheBenchmarksDoor) {
  const auto env = make_env();
  const core::EnvSpec& spec = env->spec();
  EXPECT_EQ(spec.name, "door_robosuite");
  EXPECT_EQ(spec.observation_size, 46u);
  EXPECT_EQ(spec.action_size, 8u);
  EXPECT_EQ(spec.joint_count, 9u);  // arm and fingers, all accounted
  EXPECT_DOUBLE_EQ(spec.physics_dt_s, 0.002);
  EXPECT_DOUBLE_EQ(spec.control_dt_s, 0.05);  // 20 Hz: 25 substeps
  EXPECT_EQ(spec.max_episode_steps, 500);
  EXPECT_EQ(spec.metric_names, (std::vector<std::string>{"hinge_angle_rad", "latch_angle_rad", "success"}));
  stack::EnvConfig config;
  config.name = "door_robosuite";
  EXPECT_EQ(stack::make_env(config)->spec().name, "door_robosuite");
}

TEST(DoorRobosuite, ObservationIsRobosuitesLayoutOfTheState) {
  auto env = make_env();
  env->reset(3);
  env->step(kSomeAction);  // then velocities are non-zero and the fingers are closing: no value is trivially 0
  const auto step = env->step(kSomeAction);
  const std::vector<double> observed(step.observation.begin(), step.observation.end());
  const std::vector<double> expected = robosuite_observation(RawCopy(*env));
  ASSERT_EQ(expected.size(), O::size);
  ASSERT_EQ(observed.size(), O::size);
  for (std::size_t i = 0; i < O::size; ++i) EXPECT_NEAR(observed[i], expected[i], 1e-12) << "component " << i;
  for (int j = 0; j < kArmJoints; ++j) EXPECT_NE(observed[O::joint_velocity + j], 0.0) << "joint " << j;
  EXPECT_LT(observed[O::finger_qvel], 0.0);      // closing: finger_joint1 towards 0 …
  EXPECT_GT(observed[O::finger_qvel + 1], 0.0);  // … and finger_joint2 towards 0 from below
}

TEST(DoorRobosuite, ResetPlacesTheDoorInRobosuitesWorldFrame) {
  auto env = make_env();
  const auto reset = env->reset(7);
  const auto& obs = reset.observation;
  const RawCopy raw(*env);
  const double* door_object = raw.data->xpos + 3 * raw.id(mjOBJ_BODY, "Door");
  const double* quat = raw.data->xquat + 4 * raw.id(mjOBJ_BODY, "Door");
  EXPECT_GE(door_object[0], -0.2 + 0.07 - 1e-12);
  EXPECT_LE(door_object[0], -0.2 + 0.09 + 1e-12);
  EXPECT_GE(door_object[1], -0.35 - 0.01 - 1e-12);
  EXPECT_LE(door_object[1], -0.35 + 0.01 + 1e-12);
  EXPECT_DOUBLE_EQ(door_object[2], 1.1);
  const double yaw = 2.0 * std::atan2(quat[3], quat[0]);
  EXPECT_GE(yaw, -pi / 2 - 0.25 - 1e-12);
  EXPECT_LE(yaw, -pi / 2 + 1e-12);
  // By hand: the panel's origin is the frame's (0, 0.22, 0) plus the frame's −90° turn of (0.3, 0, 0), i.e.
  // (0, −0.08, 0) in the door object's frame (the frame quaternion is −90° about z within 8e-4 rad: 2.4e-4 m at 0.3 m).
  const double expected_door[3] = {door_object[0] + 0.08 * std::sin(yaw), door_object[1] - 0.08 * std::cos(yaw), 1.1};
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(obs[O::door_pos + axis], expected_door[axis], 3e-4);
  // The arm starts at robosuite's q0 (noise 0.02 rad), at rest, the fingers half open.
  EXPECT_NEAR(std::atan2(obs[O::joint_sin + 3], obs[O::joint_cos + 3]), -pi / 2 - pi / 3, 0.1);
  for (int j = 0; j < kArmJoints; ++j) EXPECT_EQ(obs[O::joint_velocity + j], 0.0);
  EXPECT_DOUBLE_EQ(obs[O::finger_qpos], 0.020833);
  EXPECT_DOUBLE_EQ(obs[O::finger_qpos + 1], -0.020833);
  EXPECT_NEAR(obs[O::hinge_angle], 0.0, 1e-12);
  // The gripper starts above the table top, in front of the robot, some 0.2-0.6 m from the handle.
  const double reach_m = std::hypot(obs[O::handle_to_eef], obs[O::handle_to_eef + 1], obs[O::handle_to_eef + 2]);
  EXPECT_GT(obs[O::eef_pos + 2], 0.8);
  EXPECT_GT(reach_m, 0.1);
  EXPECT_LT(reach_m, 0.8);
}

TEST(DoorRobosuite, ControllerFirstSubstepIsRobosuitesLawByHand) {
  sim::ModelPtr model = sim::load_model(sim::find_asset(envs::kDoorRobosuiteAsset));
  sim::DataPtr data = sim::make_data(*model);
  const std::array<double, 7> q = {0.1, 0.3, -0.2, -2.0, 0.1, 2.5, 0.7};
  const std::array<double, 7> qdot = {0.2, -0.9, 0.0, 0.1, 0.6, -0.3, 0.05};  // 0.9 and 0.6 exceed the clip
  for (int j = 0; j < kArmJoints; ++j) {
    data->qpos[j] = q[j];
    data->qvel[j] = qdot[j];
  }
  data->qpos[7] = 0.030;
  data->qpos[8] = -0.010;
  mj_forward(model.get(), data.get());
  sim::RobosuiteJointVelocityController controller(*model, controller_config());
  ASSERT_EQ(controller.action_size(), 8u);
  const std::array<double, 8> action = {0.5, -1.0, 2.0, 0.0, -0.2, 1.0, -0.4, -0.3};  // 2.0 is clipped to 1
  std::vector<double> ctrl(model->nu);
  controller.compute_controls(*model, *data, action, ctrl);
  for (int j = 0; j < kArmJoints; ++j) {
    const double kp = 0.03 * (j < 5 ? 160.0 : 24.0);
    EXPECT_DOUBLE_EQ(controller.kp(j), kp);
    const double target = 0.5 * std::clamp(action[j], -1.0, 1.0);
    const double error = target - std::clamp(qdot[j], -0.5, 0.5);
    // First substep: the integral holds one error, the derivative ring one change (error − 0) among 5.
    const double torque = kp * error + 0.005 * kp * error + 0.001 * kp * error / 5.0 + data->qfrc_bias[j];
    EXPECT_NEAR(ctrl[j], std::clamp(torque, j < 5 ? -80.0 : -12.0, j < 5 ? 80.0 : 12.0), 1e-12) << "joint " << j;
  }
  // Gripper: a8 < 0 opens by 0.01 per substep; finger targets mid ± half · command, servo 1e6 N/m, ±20 N.
  EXPECT_DOUBLE_EQ(controller.gripper_command(0), 0.01);
  EXPECT_DOUBLE_EQ(controller.gripper_command(1), -0.01);
  EXPECT_NEAR(ctrl[7], std::clamp(1e6 * (0.02 + 0.02 * 0.01 - 0.030), -20.0, 20.0), 1e-9);
  EXPECT_NEAR(ctrl[8], std::clamp(1e6 * (-0.02 - 0.02 * 0.01 + 0.010), -20.0, 20.0), 1e-9);
}

TEST(DoorRobosuite, EighthActionDrivesTheGripperAndResetClearsIt) {
  auto env = make_env();
  std::array<double, 8> close{};
  close[7] = 1.0;
  env->reset(1);
  double last_opening = 1.0;
  for (int k = 0; k < 12; ++k) {
    const auto step = env->step(close);
    const double opening = step.observation[O::finger_qpos] - step.observation[O::finger_qpos + 1];
    // Closed, the stiff servo (1e6 N/m) against the joint limits chatters by a fraction of a millimetre.
    EXPECT_LE(opening, last_opening + 5e-4) << "step " << k;
    last_opening = opening;
  }
  EXPECT_LT(last_opening, 0.01);  // closed within 8 steps (25 substeps × 0.01 of a 2.0 stroke), no object held
  std::array<double, 8> open{};
  open[7] = -1.0;
  for (int k = 0; k < 12; ++k) {
    const auto step = env->step(open);
    last_opening = step.observation[O::finger_qpos] - step.observation[O::finger_qpos + 1];
  }
  EXPECT_GT(last_opening, 0.075);  // both fingers at their 0.04 m limits
  // A reset starts the command from 0 again: an idle gripper then holds the fingers half open.
  env->reset(1);
  std::array<double, 8> idle{};
  for (int k = 0; k < 10; ++k) env->step(idle);
  const RawCopy raw(*env);
  EXPECT_NEAR(raw.joint_qpos("finger_joint1"), 0.02, 1e-3);
  EXPECT_NEAR(raw.joint_qpos("finger_joint2"), -0.02, 1e-3);
}

TEST(DoorRobosuite, SameSeedSameEpisode) {
  auto a = make_env();
  auto b = make_env();
  const auto ra = a->reset(11);
  const std::vector<double> first(ra.observation.begin(), ra.observation.end());
  const auto rb = b->reset(11);
  EXPECT_EQ(first, std::vector<double>(rb.observation.begin(), rb.observation.end()));
  for (int k = 0; k < 20; ++k) {
    const auto sa = a->step(kSomeAction);
    const std::vector<double> obs_a(sa.observation.begin(), sa.observation.end());
    const double spent_a = sa.info.energy_spent_j;
    const auto sb = b->step(kSomeAction);
    ASSERT_EQ(obs_a, std::vector<double>(sb.observation.begin(), sb.observation.end())) << "step " << k;
    ASSERT_EQ(spent_a, sb.info.energy_spent_j) << "step " << k;
  }
  // A second episode on the same env repeats the first (the controller's memory is cleared at reset).
  const auto again = a->reset(11);
  EXPECT_EQ(first, std::vector<double>(again.observation.begin(), again.observation.end()));
  const auto sa = a->step(kSomeAction);
  auto c = make_env();
  c->reset(11);
  const auto sc = c->step(kSomeAction);
  EXPECT_EQ(std::vector<double>(sa.observation.begin(), sa.observation.end()),
            std::vector<double>(sc.observation.begin(), sc.observation.end()));
}

// The substep loop written out on raw MuJoCo: the controller at each substep's start, mj_step2, the tank's
// Δe = Σ max(0, τ·Δq) with τ = qfrc_actuator of all 9 actuated dofs (bias compensation and fingers included).
TEST(DoorRobosuite, TankIsFedEveryActuatorsTorqueOfEveryPhysicsStep) {
  auto env = make_env();
  env->reset(2);
  RawCopy raw(*env);
  mjModel* model = raw.model.get();
  mjData* data = raw.data.get();
  sim::RobosuiteJointVelocityController controller(*model, controller_config());
  std::vector<double> ctrl(model->nu), q_before(model->nq);
  double bias_work_j = 0.0, total_j = 0.0;
  for (int k = 0; k < 40; ++k) {
    std::array<double, 8> action = kSomeAction;
    action[7] = k < 20 ? 1.0 : -1.0;
    double spent_j = 0.0;
    for (int substep = 0; substep < kSubsteps; ++substep) {
      controller.compute_controls(*model, *data, action, ctrl);
      std::array<double, 7> bias_nm{};
      for (int j = 0; j < kArmJoints; ++j) bias_nm[j] = data->qfrc_bias[j];
      mju_copy(data->ctrl, ctrl.data(), model->nu);
      mju_copy(q_before.data(), data->qpos, model->nq);
      mj_step2(model, data);
      double work_j = 0.0;
      for (int dof = 0; dof < 9; ++dof) work_j += data->qfrc_actuator[dof] * (data->qpos[dof] - q_before[dof]);
      for (int j = 0; j < kArmJoints; ++j) bias_work_j += std::abs(bias_nm[j] * (data->qpos[j] - q_before[j]));
      spent_j += std::max(0.0, work_j);
      mj_step1(model, data);
    }
    total_j += spent_j;
    const auto step = env->step(action);
    ASSERT_NEAR(step.info.delta_e_j, spent_j, 1e-12 * (1.0 + spent_j)) << "step " << k;
    for (int j = 0; j < 9; ++j) ASSERT_EQ(step.info.q[j], data->qpos[j]) << "step " << k << " joint " << j;
  }
  EXPECT_NEAR(env->energy_tank().spent(), total_j, 1e-9 * total_j);
  EXPECT_GT(bias_work_j, 1.0);  // the compensation moved real work through the books
}

TEST(DoorRobosuite, PassivityResidualClosesInFreeMotion) {
  // Away from the door (the first second's motion touches nothing), r_k = Δ(E + e) − W is MuJoCo's
  // dissipation (joint damping, the fingers' 100 N·s/m) with the sign of a loss, step by step.
  auto env = make_env();
  const auto reset = env->reset(4);
  double storage_j = reset.info.mech_energy_j;
  double level_change_j = 0.0;
  for (int k = 0; k < 20; ++k) {
    const auto step = env->step(kSomeAction);
    ASSERT_EQ(env->data().ncon, 0) << "step " << k << ": the arm touched something";
    level_change_j -= step.info.delta_e_j;  // no refills: the level only falls by Δe
    const double storage_after_j = step.info.mech_energy_j + level_change_j;
    EXPECT_NEAR(step.info.passivity_residual_j, storage_after_j - storage_j - step.info.port_work_j, 1e-9);
    EXPECT_LE(step.info.passivity_residual_j, 1e-9) << "step " << k;
    storage_j = storage_after_j;
  }
  EXPECT_LT(env->passivity_monitor().max_residual_j(), 0.0);
}

}  // namespace
}  // namespace etank
