#include "envs/door.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "io/error.hpp"
#include "sim/joint_velocity_transducer.hpp"

namespace etank::envs {
namespace {

using std::numbers::pi;

constexpr const auto& kArmJoints = kDoorArmJoints;
constexpr std::array<const char*, 2> kFingerJoints = {"finger_left", "finger_right"};
constexpr double kInitialJointNoiseRad = 0.02;
constexpr double kFingerOpenM = 0.04;
constexpr double kFingerHoldForceN = 20.0;  // outward, against the joint limit: the fixed "open" policy

// robosuite's door placement, relative to a reference point on the table top (world frame).
constexpr std::array<double, 3> kTableReferenceM = {0.60, 0.0, 0.80};
constexpr double kDoorOffsetXMinM = 0.07, kDoorOffsetXMaxM = 0.09;
constexpr double kDoorOffsetYMinM = -0.01, kDoorOffsetYMaxM = 0.01;
constexpr double kDoorYawMinRad = -pi / 2.0 - 0.25, kDoorYawMaxRad = -pi / 2.0;

sim::TaskSpec door_task() {
  sim::TaskSpec task;
  task.name = "door";
  task.observation_size = DoorObservation::size;
  task.reward_min = 0.0;
  task.reward_max = 1.0;
  task.control_dt_s = 0.02;  // 50 Hz
  task.max_episode_steps = 500;
  task.metric_names = {"hinge_angle_rad", "latch_angle_rad", "success"};
  // The tank's ports (--tank-ports arm:7,gripper:2): the arm's actuators come first in door.xml.
  task.joint_groups = {{"arm", {kArmJoints.begin(), kArmJoints.end()}},
                       {"gripper", {kFingerJoints.begin(), kFingerJoints.end()}}};
  return task;
}

sim::JointVelocityConfig door_transducer_config(const DoorOptions& options) {
  sim::JointVelocityConfig config;
  config.velocity_actuators.assign(kArmJoints.begin(), kArmJoints.end());  // actuators share the joint names
  for (const char* finger : kFingerJoints) config.held_controls.push_back({finger, kFingerHoldForceN});
  config.kp_scale = options.kp_scale;
  config.max_velocity_rad_s = 1.0;
  config.gravity_compensation = options.gravity_compensation;
  return config;
}

// Ids resolved once from the model, so a step never looks a name up.
struct DoorIds {
  std::array<int, 7> arm_qpos{}, arm_dof{};
  std::array<int, 2> finger_qpos{};
  int hinge_qpos = -1, latch_qpos = -1;
  int door_mocap = -1;
  int door_site = -1, handle_site = -1, grip_site = -1, hand_body = -1;

  explicit DoorIds(const mjModel& model) {
    for (std::size_t i = 0; i < kArmJoints.size(); ++i) {
      const int joint = sim::require_id(model, mjOBJ_JOINT, kArmJoints[i]);
      arm_qpos[i] = model.jnt_qposadr[joint];
      arm_dof[i] = model.jnt_dofadr[joint];
    }
    for (std::size_t i = 0; i < kFingerJoints.size(); ++i) {
      finger_qpos[i] = model.jnt_qposadr[sim::require_id(model, mjOBJ_JOINT, kFingerJoints[i])];
    }
    hinge_qpos = model.jnt_qposadr[sim::require_id(model, mjOBJ_JOINT, "hinge")];
    latch_qpos = model.jnt_qposadr[sim::require_id(model, mjOBJ_JOINT, "latch")];
    door_mocap = model.body_mocapid[sim::require_id(model, mjOBJ_BODY, "door_object")];
    if (door_mocap < 0) throw UserError("door model: body 'door_object' must be a mocap body (its pose is randomised)");
    door_site = sim::require_id(model, mjOBJ_SITE, "door_site");
    handle_site = sim::require_id(model, mjOBJ_SITE, "handle");
    grip_site = sim::require_id(model, mjOBJ_SITE, "grip");
    hand_body = sim::require_id(model, mjOBJ_BODY, "hand");
  }
};

class DoorEnv final : public sim::MujocoEnv {
 public:
  DoorEnv(sim::ModelPtr model, const sim::PhysicsOptions& options, const DoorOptions& door_options,
          const DoorIds& ids)
      : sim::MujocoEnv(std::move(model), door_task(), options,
                       [&door_options](const mjModel& m) {
                         return std::make_unique<sim::JointVelocityTransducer>(m, door_transducer_config(door_options));
                       }),
        ids_(ids) {}

 private:
  void reset_state(mjData& data, std::mt19937_64& rng) override {
    std::uniform_real_distribution<double> offset_x(kDoorOffsetXMinM, kDoorOffsetXMaxM);
    std::uniform_real_distribution<double> offset_y(kDoorOffsetYMinM, kDoorOffsetYMaxM);
    std::uniform_real_distribution<double> yaw_rad(kDoorYawMinRad, kDoorYawMaxRad);
    std::normal_distribution<double> joint_noise_rad(0.0, kInitialJointNoiseRad);
    mjtNum* door_pos = data.mocap_pos + 3 * ids_.door_mocap;
    door_pos[0] = kTableReferenceM[0] + offset_x(rng);
    door_pos[1] = kTableReferenceM[1] + offset_y(rng);
    door_pos[2] = kTableReferenceM[2];
    const double yaw = yaw_rad(rng);
    mjtNum* door_quat = data.mocap_quat + 4 * ids_.door_mocap;
    door_quat[0] = std::cos(yaw / 2.0);
    door_quat[1] = door_quat[2] = 0.0;
    door_quat[3] = std::sin(yaw / 2.0);
    for (std::size_t i = 0; i < kDoorInitialJointsRad.size(); ++i) {
      data.qpos[ids_.arm_qpos[i]] = kDoorInitialJointsRad[i] + joint_noise_rad(rng);
    }
    for (int finger : ids_.finger_qpos) data.qpos[finger] = kFingerOpenM;
  }

  void observe(const mjData& data, std::span<double> obs) const override {
    using O = DoorObservation;
    const mjtNum* door = data.site_xpos + 3 * ids_.door_site;
    const mjtNum* handle = data.site_xpos + 3 * ids_.handle_site;
    const mjtNum* grip = data.site_xpos + 3 * ids_.grip_site;
    for (int axis = 0; axis < 3; ++axis) {
      obs[O::door_pos + axis] = door[axis];
      obs[O::handle_pos + axis] = handle[axis];
      obs[O::door_to_grip + axis] = grip[axis] - door[axis];
      obs[O::handle_to_grip + axis] = grip[axis] - handle[axis];
      obs[O::grip_pos + axis] = grip[axis];
    }
    obs[O::hinge_angle] = data.qpos[ids_.hinge_qpos];
    obs[O::latch_angle] = data.qpos[ids_.latch_qpos];
    for (std::size_t i = 0; i < kArmJoints.size(); ++i) {
      obs[O::joint_sin + i] = std::sin(data.qpos[ids_.arm_qpos[i]]);
      obs[O::joint_cos + i] = std::cos(data.qpos[ids_.arm_qpos[i]]);
      obs[O::joint_velocity + i] = data.qvel[ids_.arm_dof[i]];
    }
    for (int axis = 0; axis < 4; ++axis) obs[O::grip_quat + axis] = data.xquat[4 * ids_.hand_body + axis];
    for (std::size_t i = 0; i < kFingerJoints.size(); ++i) obs[O::finger_pos + i] = data.qpos[ids_.finger_qpos[i]];
  }

  double reward(const mjData& data, std::span<const double> mean_torque_nm) const override {
    (void)mean_torque_nm;
    const double distance_m = mju_dist3(data.site_xpos + 3 * ids_.handle_site, data.site_xpos + 3 * ids_.grip_site);
    return door_reward(data.qpos[ids_.hinge_qpos], data.qpos[ids_.latch_qpos], distance_m);
  }

  void compute_metrics(const mjData& data, std::span<double> metrics) const override {
    write_door_metrics(data.qpos[ids_.hinge_qpos], data.qpos[ids_.latch_qpos], metrics);
  }

  DoorIds ids_;
};

}  // namespace

std::unique_ptr<sim::MujocoEnv> make_door(const std::filesystem::path& mjcf_path,
                                          const sim::PhysicsOptions& options, const DoorOptions& door_options) {
  sim::ModelPtr model = sim::load_model(mjcf_path);
  const DoorIds ids(*model);  // throws UserError naming what a foreign model lacks
  return std::make_unique<DoorEnv>(std::move(model), options, door_options, ids);
}

}  // namespace etank::envs
