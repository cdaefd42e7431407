// The Door task on the base environment: spec, reset distribution, observation, reward, and exact energy
// accounting per physics step with the joint-velocity transducer (the tank is fed the TOTAL actuator torque,
// gravity compensation included).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "envs/door.hpp"
#include "envs/door_expert.hpp"
#include "stack/registry.hpp"
#include "sim/joint_velocity_transducer.hpp"
#include "sim/model.hpp"

namespace etank {
namespace {

using O = envs::DoorObservation;
using std::numbers::pi;

std::unique_ptr<sim::MujocoEnv> make_door_env(bool gate = false, double initial_energy_j = 1e6) {
  sim::PhysicsOptions options;
  options.tank.initial_energy_j = initial_energy_j;
  options.gate_enabled = gate;
  return envs::make_door(sim::find_asset(envs::kDoorAsset), options);
}

TEST(DoorEnv, SpecIsThePapersDoorOpening) {
  const auto env = make_door_env();
  const core::EnvSpec& spec = env->spec();
  EXPECT_EQ(spec.name, "door");
  EXPECT_EQ(spec.observation_size, O::size);
  EXPECT_EQ(spec.action_size, 7u);
  EXPECT_EQ(spec.joint_count, 9u);  // the finger motors are accounted too
  EXPECT_DOUBLE_EQ(spec.physics_dt_s, 0.002);
  EXPECT_DOUBLE_EQ(spec.control_dt_s, 0.02);
  EXPECT_EQ(spec.max_episode_steps, 500);
  EXPECT_GE(spec.reward_min, 0.0);
  EXPECT_EQ(spec.metric_names, (std::vector<std::string>{"hinge_angle_rad", "latch_angle_rad", "success"}));
}

TEST(DoorEnv, RegisteredAsDoor) {
  stack::EnvConfig config;
  config.name = "door";
  const auto env = stack::make_env(config);
  EXPECT_EQ(env->spec().name, "door");
  const auto names = stack::known_env_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "door"), names.end());
}

TEST(DoorEnv, ResetRandomisesTheDoorPoseAndInitialJointsWithinTheReferenceRanges) {
  auto env = make_door_env();
  const std::array<double, 7> q0 = {0.0, pi / 16, 0.0, -pi / 2 - pi / 3, 0.0, pi - 0.2, pi / 4};
  constexpr int kResets = 300;
  std::array<double, 7> sum{}, sum_squares{};
  double yaw_min = 10, yaw_max = -10;
  for (int seed = 0; seed < kResets; ++seed) {
    env->reset(seed);
    const mjData& data = env->data();
    const int mocap = env->model().body_mocapid[env->body_id("door_object")];
    const double* pos = data.mocap_pos + 3 * mocap;
    const double* quat = data.mocap_quat + 4 * mocap;
    EXPECT_GE(pos[0], 0.60 + 0.07 - 1e-12);
    EXPECT_LE(pos[0], 0.60 + 0.09 + 1e-12);
    EXPECT_GE(pos[1], -0.01 - 1e-12);
    EXPECT_LE(pos[1], 0.01 + 1e-12);
    const double yaw = 2.0 * std::atan2(quat[3], quat[0]);
    yaw_min = std::min(yaw_min, yaw);
    yaw_max = std::max(yaw_max, yaw);
    for (int j = 0; j < 7; ++j) {
      const double noise = data.qpos[j] - q0[j];
      sum[j] += noise;
      sum_squares[j] += noise * noise;
    }
    EXPECT_EQ(data.qvel[0], 0.0);
  }
  EXPECT_GE(yaw_min, -pi / 2 - 0.25 - 1e-12);
  EXPECT_LE(yaw_max, -pi / 2 + 1e-12);
  EXPECT_LT(yaw_max - yaw_min, 0.25 + 1e-12);
  EXPECT_GT(yaw_max - yaw_min, 0.2);  // the range is covered, not a constant
  for (int j = 0; j < 7; ++j) {
    const double mean = sum[j] / kResets;
    const double std_dev = std::sqrt(sum_squares[j] / kResets - mean * mean);
    EXPECT_NEAR(mean, 0.0, 4.0 * 0.02 / std::sqrt(kResets)) << "joint" << j + 1;
    EXPECT_NEAR(std_dev, 0.02, 0.004) << "joint" << j + 1;
  }
}

TEST(DoorEnv, SameSeedSameEpisode) {
  auto a = make_door_env();
  auto b = make_door_env();
  const auto ra = a->reset(11);
  const std::vector<double> first(ra.observation.begin(), ra.observation.end());
  const auto rb = b->reset(11);
  EXPECT_EQ(first, std::vector<double>(rb.observation.begin(), rb.observation.end()));
  const std::array<double, 7> action = {0.3, -0.2, 0.1, 0.4, -0.5, 0.2, 0.9};
  for (int k = 0; k < 20; ++k) {
    const auto sa = a->step(action);
    const std::vector<double> obs_a(sa.observation.begin(), sa.observation.end());
    const double spent_a = sa.info.energy_spent_j;
    const auto sb = b->step(action);
    ASSERT_EQ(obs_a, std::vector<double>(sb.observation.begin(), sb.observation.end()));
    ASSERT_EQ(spent_a, sb.info.energy_spent_j);
  }
}

TEST(DoorEnv, ObservationIsConsistentAndRewardNonNegative) {
  auto env = make_door_env();
  env->reset(5);
  const std::array<double, 7> action = {0.5, 0.5, -0.5, 0.5, -0.5, 0.5, -0.5};
  for (int k = 0; k < 30; ++k) {
    const auto step = env->step(action);
    const auto obs = step.observation;
    ASSERT_EQ(obs.size(), O::size);
    for (int j = 0; j < 7; ++j) {
      EXPECT_NEAR(obs[O::joint_sin + j] * obs[O::joint_sin + j] + obs[O::joint_cos + j] * obs[O::joint_cos + j], 1.0,
                  1e-12);
      EXPECT_NEAR(std::atan2(obs[O::joint_sin + j], obs[O::joint_cos + j]),
                  std::remainder(step.info.q[j], 2.0 * pi), 1e-9);
      EXPECT_EQ(obs[O::joint_velocity + j], step.info.qdot[j]);
    }
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(obs[O::handle_to_grip + axis], obs[O::grip_pos + axis] - obs[O::handle_pos + axis], 1e-12);
      EXPECT_NEAR(obs[O::door_to_grip + axis], obs[O::grip_pos + axis] - obs[O::door_pos + axis], 1e-12);
    }
    double quat_norm = 0.0;
    for (int i = 0; i < 4; ++i) quat_norm += obs[O::grip_quat + i] * obs[O::grip_quat + i];
    EXPECT_NEAR(quat_norm, 1.0, 1e-9);
    EXPECT_EQ(obs[O::hinge_angle], step.info.metrics[0]);
    EXPECT_GE(step.reward, 0.0);
    EXPECT_LE(step.reward, 1.0);
    // The shaped reward: reach term from the grip–handle distance, while the door is shut.
    const double distance = std::hypot(obs[O::handle_to_grip], obs[O::handle_to_grip + 1], obs[O::handle_to_grip + 2]);
    const double turn = std::min(0.25, 0.25 * std::abs(obs[O::latch_angle]) / (pi / 2));
    if (obs[O::hinge_angle] <= 0.3) {
      EXPECT_NEAR(step.reward, 0.25 * (1 - std::tanh(10 * distance)) + turn, 1e-12);
    }
  }
}

// The same substep loop as MujocoEnv, written out on raw MuJoCo: ctrl from the transducer at the substep
// start, mj_step2, τ = qfrc_actuator of the 9 actuated dofs, Δq over the substep.
struct RawBooks {
  std::vector<double> spent_per_step_j;  // Σ_substeps max(0, τ·Δq)
  double gravity_compensation_work_j = 0.0;  // Σ_substeps max(0, g·Δq): what the compensation alone costs
  double without_compensation_j = 0.0;       // Σ_substeps max(0, (τ − g)·Δq): books that forgot it
};

TEST(DoorEnv, TankIsFedTheTotalActuatorTorqueOfEveryPhysicsStep) {
  auto env = make_door_env();
  envs::DoorExpert expert(sim::find_asset(envs::kDoorAsset));
  const auto reset = env->reset(2);
  expert.reset(2);
  std::vector<double> observation(reset.observation.begin(), reset.observation.end());

  sim::ModelPtr model = sim::load_model(sim::find_asset(envs::kDoorAsset));
  sim::DataPtr data = sim::make_data(*model);
  const mjData& start = env->data();
  mju_copy(data->qpos, start.qpos, model->nq);
  mju_copy(data->qvel, start.qvel, model->nv);
  mju_copy(data->mocap_pos, start.mocap_pos, 3 * model->nmocap);
  mju_copy(data->mocap_quat, start.mocap_quat, 4 * model->nmocap);
  mj_forward(model.get(), data.get());
  sim::JointVelocityConfig config;
  for (int i = 1; i <= 7; ++i) config.velocity_actuators.push_back("joint" + std::to_string(i));
  config.held_controls = {{"finger_left", 20.0}, {"finger_right", 20.0}};
  sim::JointVelocityTransducer transducer(*model, config);

  RawBooks raw;
  std::vector<double> action(7), ctrl(model->nu), q_before(model->nq);
  constexpr int kSteps = 200;  // approach, then pressing the lever (contact)
  for (int k = 0; k < kSteps; ++k) {
    expert.act(observation, action);
    double spent_j = 0.0;
    for (int substep = 0; substep < 10; ++substep) {
      transducer.compute_controls(*model, *data, action, ctrl);
      double gravity_nm[9] = {};
      for (int j = 0; j < 7; ++j) gravity_nm[j] = sim::gravity_compensation_torque(*model, *data, j);
      mju_copy(data->ctrl, ctrl.data(), model->nu);
      mju_copy(q_before.data(), data->qpos, model->nq);
      mj_step2(model.get(), data.get());
      double work_j = 0.0, gravity_work_j = 0.0;
      for (int dof = 0; dof < 9; ++dof) {
        work_j += data->qfrc_actuator[dof] * (data->qpos[dof] - q_before[dof]);
        gravity_work_j += gravity_nm[dof] * (data->qpos[dof] - q_before[dof]);
      }
      spent_j += std::max(0.0, work_j);
      raw.gravity_compensation_work_j += std::max(0.0, gravity_work_j);
      raw.without_compensation_j += std::max(0.0, work_j - gravity_work_j);
      mj_step1(model.get(), data.get());
    }
    raw.spent_per_step_j.push_back(spent_j);

    const auto step = env->step(action);
    observation.assign(step.observation.begin(), step.observation.end());
    ASSERT_NEAR(step.info.delta_e_j, spent_j, 1e-12 * (1.0 + spent_j)) << "step " << k;
    for (int j = 0; j < 9; ++j) ASSERT_EQ(step.info.q[j], data->qpos[j]) << "step " << k << " joint " << j;
  }
  double total_j = 0.0;
  for (double spent : raw.spent_per_step_j) total_j += spent;
  EXPECT_NEAR(env->energy_tank().spent(), total_j, 1e-9 * total_j);
  // Lifting the arm to the handle is paid mostly by the gravity compensation, and the books include it:
  // without it the tank would have seen several joules less.
  EXPECT_GT(raw.gravity_compensation_work_j, 5.0);
  EXPECT_GT(env->energy_tank().spent() - raw.without_compensation_j, 5.0);
}

}  // namespace
}  // namespace etank
