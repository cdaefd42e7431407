#include "envs/door_robosuite.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "envs/door.hpp"
#include "io/error.hpp"
#include "sim/robosuite_joint_velocity.hpp"

namespace etank::envs {
namespace {

using std::numbers::pi;

constexpr const auto& kArmJoints = kDoorArmJoints;  // the same names in both models
constexpr std::array<const char*, 2> kFingerJoints = {"finger_joint1", "finger_joint2"};
constexpr std::array<double, 2> kFingerInitialM = {0.020833, -0.020833};  // PandaGripper.init_qpos
constexpr double kInitialJointNoiseRad = 0.02;                             // initialization_noise "default"

// Door.__init__: table_offset, and the UniformRandomSampler around it; the object's origin sits 0.3 m above
// the table top (its bottom_site).
constexpr std::array<double, 3> kTableTopM = {-0.2, -0.35, 0.8};
constexpr double kDoorAboveTableM = 0.3;
constexpr double kDoorOffsetXMinM = 0.07, kDoorOffsetXMaxM = 0.09;
constexpr double kDoorOffsetYMinM = -0.01, kDoorOffsetYMaxM = 0.01;
constexpr double kDoorYawMinRad = -pi / 2.0 - 0.25, kDoorYawMaxRad = -pi / 2.0;

sim::TaskSpec door_robosuite_task() {
  sim::TaskSpec task;
  task.name = "door_robosuite";
  task.observation_size = RobosuiteDoorObservation::size;
  task.reward_min = 0.0;
  task.reward_max = 1.0;
  task.control_dt_s = 0.05;  // control_freq 20
  task.max_episode_steps = 500;
  task.metric_names = {"hinge_angle_rad", "latch_angle_rad", "success"};
  task.joint_groups = {{"arm", {kArmJoints.begin(), kArmJoints.end()}},
                       {"gripper", {kFingerJoints.begin(), kFingerJoints.end()}}};
  return task;
}

sim::RobosuiteJointVelocityConfig controller_config() {
  sim::RobosuiteJointVelocityConfig config;
  config.arm_actuators.assign(kArmJoints.begin(), kArmJoints.end());  // actuators share the joint names
  config.finger_actuators = {kFingerJoints[0], kFingerJoints[1]};
  return config;
}

// Ids resolved once from the model, so a step never looks a name up.
struct RobosuiteDoorIds {
  std::array<int, 7> arm_qpos{}, arm_dof{};
  std::array<int, 2> finger_qpos{}, finger_dof{};
  int hinge_qpos = -1, latch_qpos = -1;
  int door_mocap = -1, door_body = -1, hand_body = -1;
  int handle_site = -1, eef_site = -1;

  explicit RobosuiteDoorIds(const mjModel& model) {
    for (std::size_t i = 0; i < kArmJoints.size(); ++i) {
      const int joint = sim::require_id(model, mjOBJ_JOINT, kArmJoints[i]);
      arm_qpos[i] = model.jnt_qposadr[joint];
      arm_dof[i] = model.jnt_dofadr[joint];
    }
    for (std::size_t i = 0; i < kFingerJoints.size(); ++i) {
      const int joint = sim::require_id(model, mjOBJ_JOINT, kFingerJoints[i]);
      finger_qpos[i] = model.jnt_qposadr[joint];
      finger_dof[i] = model.jnt_dofadr[joint];
    }
    hinge_qpos = model.jnt_qposadr[sim::require_id(model, mjOBJ_JOINT, "door_hinge")];
    latch_qpos = model.jnt_qposadr[sim::require_id(model, mjOBJ_JOINT, "latch_joint")];
    door_mocap = model.body_mocapid[sim::require_id(model, mjOBJ_BODY, "Door")];
    if (door_mocap < 0) throw UserError("door_robosuite model: body 'Door' must be a mocap body (its pose is randomised)");
    door_body = sim::require_id(model, mjOBJ_BODY, "door");
    hand_body = sim::require_id(model, mjOBJ_BODY, "hand");
    handle_site = sim::require_id(model, mjOBJ_SITE, "door_handle");
    eef_site = sim::require_id(model, mjOBJ_SITE, "grip_site");
  }
};

class RobosuiteDoorEnv final : public sim::MujocoEnv {
 public:
  RobosuiteDoorEnv(sim::ModelPtr model, const sim::PhysicsOptions& options, const RobosuiteDoorIds& ids)
      : sim::MujocoEnv(std::move(model), door_robosuite_task(), options,
                       [](const mjModel& m) {
                         return std::make_unique<sim::RobosuiteJointVelocityController>(m, controller_config());
                       }),
        ids_(ids) {}

 private:
  void reset_state(mjData& data, std::mt19937_64& rng) override {
    std::uniform_real_distribution<double> offset_x(kDoorOffsetXMinM, kDoorOffsetXMaxM);
    std::uniform_real_distribution<double> offset_y(kDoorOffsetYMinM, kDoorOffsetYMaxM);
    std::uniform_real_distribution<double> yaw_rad(kDoorYawMinRad, kDoorYawMaxRad);
    std::normal_distribution<double> joint_noise_rad(0.0, kInitialJointNoiseRad);
    mjtNum* door_pos = data.mocap_pos + 3 * ids_.door_mocap;
    door_pos[0] = kTableTopM[0] + offset_x(rng);
    door_pos[1] = kTableTopM[1] + offset_y(rng);
    door_pos[2] = kTableTopM[2] + kDoorAboveTableM;
    const double yaw = yaw_rad(rng);
    mjtNum* door_quat = data.mocap_quat + 4 * ids_.door_mocap;
    door_quat[0] = std::cos(yaw / 2.0);
    door_quat[1] = door_quat[2] = 0.0;
    door_quat[3] = std::sin(yaw / 2.0);
    for (std::size_t i = 0; i < kDoorInitialJointsRad.size(); ++i) {
      data.qpos[ids_.arm_qpos[i]] = kDoorInitialJointsRad[i] + joint_noise_rad(rng);
    }
    for (std::size_t i = 0; i < kFingerJoints.size(); ++i) data.qpos[ids_.finger_qpos[i]] = kFingerInitialM[i];
  }

  void observe(const mjData& data, std::span<double> obs) const override {
    using O = RobosuiteDoorObservation;
    for (std::size_t i = 0; i < kArmJoints.size(); ++i) {
      const double q = data.qpos[ids_.arm_qpos[i]];
      obs[O::joint_sin + i] = std::sin(q);
      obs[O::joint_cos + i] = std::cos(q);
      obs[O::joint_velocity + i] = data.qvel[ids_.arm_dof[i]];
    }
    const mjtNum* eef = data.site_xpos + 3 * ids_.eef_site;
    const mjtNum* door = data.xpos + 3 * ids_.door_body;
    const mjtNum* handle = data.site_xpos + 3 * ids_.handle_site;
    for (int axis = 0; axis < 3; ++axis) {
      obs[O::eef_pos + axis] = eef[axis];
      obs[O::door_pos + axis] = door[axis];
      obs[O::handle_pos + axis] = handle[axis];
      obs[O::door_to_eef + axis] = door[axis] - eef[axis];
      obs[O::handle_to_eef + axis] = handle[axis] - eef[axis];
    }
    // MuJoCo stores (w, x, y, z); robosuite's observation converts to (x, y, z, w).
    const mjtNum* hand_quat = data.xquat + 4 * ids_.hand_body;
    for (int axis = 0; axis < 3; ++axis) obs[O::eef_quat + axis] = hand_quat[axis + 1];
    obs[O::eef_quat + 3] = hand_quat[0];
    for (std::size_t i = 0; i < kFingerJoints.size(); ++i) {
      obs[O::finger_qpos + i] = data.qpos[ids_.finger_qpos[i]];
      obs[O::finger_qvel + i] = data.qvel[ids_.finger_dof[i]];
    }
    obs[O::hinge_angle] = data.qpos[ids_.hinge_qpos];
    obs[O::latch_angle] = data.qpos[ids_.latch_qpos];
  }

  double reward(const mjData& data, std::span<const double> mean_torque_nm) const override {
    (void)mean_torque_nm;
    const double distance_m = mju_dist3(data.site_xpos + 3 * ids_.handle_site, data.site_xpos + 3 * ids_.eef_site);
    return door_reward(data.qpos[ids_.hinge_qpos], data.qpos[ids_.latch_qpos], distance_m);
  }

  void compute_metrics(const mjData& data, std::span<double> metrics) const override {
    write_door_metrics(data.qpos[ids_.hinge_qpos], data.qpos[ids_.latch_qpos], metrics);
  }

  RobosuiteDoorIds ids_;
};

}  // namespace

std::unique_ptr<sim::MujocoEnv> make_door_robosuite(const std::filesystem::path& mjcf_path,
                                                    const sim::PhysicsOptions& options) {
  sim::ModelPtr model = sim::load_model(mjcf_path);
  const RobosuiteDoorIds ids(*model);  // throws UserError naming what a foreign model lacks
  return std::make_unique<RobosuiteDoorEnv>(std::move(model), options, ids);
}

}  // namespace etank::envs
