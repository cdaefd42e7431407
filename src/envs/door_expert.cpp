#include "envs/door_expert.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "envs/door.hpp"

namespace etank::envs {
namespace {

using O = DoorObservation;

constexpr const auto& kArmJoints = kDoorArmJoints;
constexpr const auto& kRestPostureRad = kDoorInitialJointsRad;  // the expert's posture target is the start pose
constexpr int kJoint6 = 5;  // its range [-0.0175, 3.7525] rad crosses ±π: sin/cos alone are ambiguous

// Waypoint geometry [m] relative to the lever's grip point, and tolerances.
constexpr double kApproachHeightM = 0.10;
constexpr double kPressForceN = 6.0;         // palm on the lever: ≈ (1 N·m/rad · 0.36 rad + 0.1 N·m) / 0.12 m
constexpr double kPullForceN = 4.0;          // finger on the lever, toward the robot
constexpr double kAssumedKpScale = 0.03;     // the controller's kp (scaled by torque range), as the paper's
constexpr double kApproachToleranceM = 0.012;
constexpr double kApproachToleranceRad = 0.08;
constexpr double kLatchTurnedRad = 0.33;     // bolt clears the striker beyond ≈ 0.27 rad
constexpr double kLatchSlippedRad = 0.15;
constexpr double kBoltClearHingeRad = 0.08;  // beyond this the bolt has passed the striker
constexpr double kPullLeadRad = 0.2;         // target angle ahead of the door along its circle
constexpr double kPullMaxHingeRad = 0.38;    // stay off the 0.4 rad hinge limit
constexpr double kHoldHingeRad = 0.34;       // open (success is 0.3 rad): hold still from here

// Task-space gains and limits.
constexpr double kPositionGainPerS = 4.0;
constexpr double kMaxLinearSpeedMPerS = 0.25;
constexpr double kOrientationGainPerS = 3.0;
constexpr double kMaxAngularSpeedRadPerS = 1.0;
constexpr double kDampingLambda = 0.05;      // damped least squares
constexpr double kPostureGainPerS = 0.5;     // null-space pull toward the rest posture

void clip_norm(double* v, double max_norm) {
  const double norm = mju_norm3(v);
  if (norm > max_norm) mju_scl3(v, v, max_norm / norm);
}

}  // namespace

struct DoorExpert::DoorFrame {
  double hinge[3];     // point on the hinge axis at latch height
  double ex[3];        // along the door, hinge → latch is −ex
  double ey[3];        // door normal, away from the robot
  double grip_rest[3]; // the lever's grip point with the latch at rest
  double hinge_rad;
  double latch_rad;
};

DoorExpert::DoorExpert(const std::filesystem::path& mjcf_path)
    : model_(sim::load_model(mjcf_path)), data_(sim::make_data(*model_)) {
  for (std::size_t i = 0; i < kArmJoints.size(); ++i) {
    const int joint = sim::require_id(*model_, mjOBJ_JOINT, kArmJoints[i]);
    arm_qpos_[i] = model_->jnt_qposadr[joint];
    arm_dof_[i] = model_->jnt_dofadr[joint];
  }
  grip_site_ = sim::require_id(*model_, mjOBJ_SITE, "grip");
  const int latch_body = sim::require_id(*model_, mjOBJ_BODY, "latch");
  const int handle_site = sim::require_id(*model_, mjOBJ_SITE, "handle");
  latch_from_hinge_m_ = model_->body_pos[3 * latch_body];            // latch body in the door body frame
  lever_grip_radius_m_ = model_->site_pos[3 * handle_site];          // handle site in the latch frame
  lever_offset_m_ = model_->site_pos[3 * handle_site + 1] + model_->body_pos[3 * latch_body + 1];
  for (std::size_t i = 0; i < kArmJoints.size(); ++i) {
    const int actuator = sim::require_id(*model_, mjOBJ_ACTUATOR, kArmJoints[i]);
    kp_[i] = kAssumedKpScale * (model_->actuator_ctrlrange[2 * actuator + 1] - model_->actuator_ctrlrange[2 * actuator]);
  }
  site_jacp_.resize(3 * model_->nv);
  site_jacr_.resize(3 * model_->nv);
}

void DoorExpert::reset(std::uint64_t episode_seed) {
  (void)episode_seed;  // deterministic
  phase_ = Phase::approach;
  phase_steps_ = 0;
  finger_axis_chosen_ = false;
}

// The door's yaw is recovered from the horizontal door → handle vector: in the door frame the handle sits
// at (latch_from_hinge + r cos θ_latch, lever_offset), so its direction is the door yaw plus a known angle.
DoorExpert::DoorFrame DoorExpert::door_frame(std::span<const double> obs) const {
  DoorFrame door{};
  for (int axis = 0; axis < 3; ++axis) door.hinge[axis] = obs[O::door_pos + axis];
  door.hinge_rad = obs[O::hinge_angle];
  door.latch_rad = obs[O::latch_angle];
  const double vx = obs[O::handle_pos] - door.hinge[0];
  const double vy = obs[O::handle_pos + 1] - door.hinge[1];
  const double handle_along_m = latch_from_hinge_m_ + lever_grip_radius_m_ * std::cos(door.latch_rad);
  const double yaw = std::atan2(vy, vx) - std::atan2(lever_offset_m_, handle_along_m);
  door.ex[0] = std::cos(yaw), door.ex[1] = std::sin(yaw), door.ex[2] = 0.0;
  door.ey[0] = -std::sin(yaw), door.ey[1] = std::cos(yaw), door.ey[2] = 0.0;
  const double rest_along_m = latch_from_hinge_m_ + lever_grip_radius_m_;
  for (int axis = 0; axis < 3; ++axis) {
    door.grip_rest[axis] = door.hinge[axis] + rest_along_m * door.ex[axis] + lever_offset_m_ * door.ey[axis];
  }
  return door;
}

void DoorExpert::update_phase(std::span<const double> obs, const DoorFrame& door) {
  const Phase before = phase_;
  if (phase_ == Phase::approach) {
    double target[3], error[3];
    tcp_target(door, target);
    mju_sub3(error, target, obs.data() + O::grip_pos);
    if (mju_norm3(error) < kApproachToleranceM && orientation_error_rad_ < kApproachToleranceRad) {
      phase_ = Phase::press;
    }
  } else if (phase_ == Phase::press) {
    if (door.latch_rad > kLatchTurnedRad) phase_ = Phase::pull;
  } else if (phase_ == Phase::pull) {
    if (door.latch_rad < kLatchSlippedRad && door.hinge_rad < kBoltClearHingeRad) {
      phase_ = Phase::press;  // the lever slipped out before the bolt passed the striker
    } else if (door.hinge_rad > kHoldHingeRad) {
      phase_ = Phase::hold;
      mju_copy3(hold_tcp_m_, data_->site_xpos + 3 * grip_site_);
    }
  }
  phase_steps_ = phase_ == before ? phase_steps_ + 1 : 0;
}

// TCP position target. While pressing and pulling only its horizontal part is tracked: vertically the
// expert pushes down (see linear_velocity).
void DoorExpert::tcp_target(const DoorFrame& door, double (&target_m)[3]) const {
  mju_copy3(target_m, door.grip_rest);
  if (phase_ == Phase::hold) {
    mju_copy3(target_m, hold_tcp_m_);
  } else if (phase_ == Phase::approach) {
    target_m[2] += kApproachHeightM;
  } else if (phase_ == Phase::pull) {
    // Along the circle about the hinge axis, a little ahead of the door.
    const double lead_rad = std::clamp(kPullMaxHingeRad - door.hinge_rad, 0.0, kPullLeadRad);
    const double rx = door.grip_rest[0] - door.hinge[0];
    const double ry = door.grip_rest[1] - door.hinge[1];
    target_m[0] = door.hinge[0] + std::cos(lead_rad) * rx - std::sin(lead_rad) * ry;
    target_m[1] = door.hinge[1] + std::sin(lead_rad) * rx + std::cos(lead_rad) * ry;
  }
}

void DoorExpert::linear_velocity(const DoorFrame& door, double (&velocity_m_s)[3]) const {
  double target[3];
  tcp_target(door, target);
  mju_sub3(velocity_m_s, target, data_->site_xpos + 3 * grip_site_);
  if (phase_ == Phase::press || phase_ == Phase::pull) velocity_m_s[2] = 0.0;  // it pushes (contact_force)
  mju_scl3(velocity_m_s, velocity_m_s, kPositionGainPerS);
  clip_norm(velocity_m_s, kMaxLinearSpeedMPerS);
}

// The force the TCP should exert on the lever: the palm presses it down, and while pulling the finger
// behind it pulls toward the robot.
void DoorExpert::contact_force(const DoorFrame& door, double (&force_n)[3]) const {
  force_n[0] = force_n[1] = force_n[2] = 0.0;
  if (phase_ == Phase::approach || phase_ == Phase::hold) return;
  // Once the bolt has passed the striker the latch may return: no more pressing (the palm would follow the
  // lever down and off it).
  if (phase_ == Phase::press || door.hinge_rad < kBoltClearHingeRad) force_n[2] = -kPressForceN;
  if (phase_ == Phase::pull) {
    force_n[0] = -kPullForceN * door.ey[0];
    force_n[1] = -kPullForceN * door.ey[1];
  }
}

void DoorExpert::act(std::span<const double> obs, std::span<double> action) {
  assert(obs.size() == O::size && action.size() == 7);
  // The arm's kinematics from the observed joint angles.
  for (std::size_t i = 0; i < arm_qpos_.size(); ++i) {
    double q = std::atan2(obs[O::joint_sin + i], obs[O::joint_cos + i]);
    if (i == kJoint6 && q < -0.5) q += 2.0 * std::numbers::pi;
    data_->qpos[arm_qpos_[i]] = q;
  }
  mj_kinematics(model_.get(), data_.get());
  mj_comPos(model_.get(), data_.get());

  const DoorFrame door = door_frame(obs);
  const mjtNum* hand = data_->site_xmat + 9 * grip_site_;  // columns are the hand's axes
  if (!finger_axis_chosen_) {
    // Fingers are symmetric: track whichever of ±(door normal) the finger axis is closer to.
    const double dot = hand[1] * door.ey[0] + hand[4] * door.ey[1] + hand[7] * door.ey[2];
    finger_axis_sign_ = dot >= 0.0 ? 1.0 : -1.0;
    finger_axis_chosen_ = true;
  }

  // Orientation error (sum of column cross products) toward fingers down, finger axis along the normal.
  double desired[3][3];
  mju_scl3(desired[1], door.ey, finger_axis_sign_);
  desired[2][0] = 0.0, desired[2][1] = 0.0, desired[2][2] = -1.0;
  mju_cross(desired[0], desired[1], desired[2]);
  double twist[6] = {0, 0, 0, 0, 0, 0};
  for (int column = 0; column < 3; ++column) {
    const double current[3] = {hand[column], hand[3 + column], hand[6 + column]};
    double cross[3];
    mju_cross(cross, current, desired[column]);
    for (int axis = 0; axis < 3; ++axis) twist[3 + axis] += 0.5 * cross[axis];
  }
  orientation_error_rad_ = std::asin(std::min(1.0, mju_norm3(twist + 3)));

  update_phase(obs, door);
  double linear[3], force[3];
  linear_velocity(door, linear);
  mju_copy3(twist, linear);
  mju_scl3(twist + 3, twist + 3, kOrientationGainPerS);
  clip_norm(twist + 3, kMaxAngularSpeedRadPerS);
  contact_force(door, force);
  solve_joint_velocities(twist, force, action);
}

// q̇ = J⁺ twist + (I − J⁺J) k (q_rest − q) + K⁻¹ Jᵀ F, J⁺ = Jᵀ(JJᵀ + λ²I)⁻¹, K = diag(kp).
// The last term is force control through the velocity loop: where contact stalls the arm (q̇ ≈ 0), the
// controller's torque kp · q̇_d is Jᵀ F, the torque that exerts F at the TCP without a spurious moment.
// The sum is scaled into [-1, 1] as a whole, so saturation keeps its direction.
void DoorExpert::solve_joint_velocities(const double (&twist)[6], const double (&force_n)[3],
                                        std::span<double> action) {
  const int nv = model_->nv;
  mj_jacSite(model_.get(), data_.get(), site_jacp_.data(), site_jacr_.data(), grip_site_);
  for (int row = 0; row < 3; ++row) {
    for (std::size_t j = 0; j < arm_dof_.size(); ++j) {
      jacobian_[row * 7 + j] = site_jacp_[row * nv + arm_dof_[j]];
      jacobian_[(row + 3) * 7 + j] = site_jacr_[row * nv + arm_dof_[j]];
    }
  }
  double gram[36];
  mju_mulMatMatT(gram, jacobian_.data(), jacobian_.data(), 6, 7, 6);
  for (int i = 0; i < 6; ++i) gram[7 * i] += kDampingLambda * kDampingLambda;
  mju_cholFactor(gram, 6, 0.0);

  // Null-space posture term z − J⁺(J z), and the task term J⁺ twist: J⁺ (twist − J z) + z.
  double posture[7], jz[6], rhs[6], y[6], qdot[7];
  for (std::size_t i = 0; i < 7; ++i) posture[i] = kPostureGainPerS * (kRestPostureRad[i] - data_->qpos[arm_qpos_[i]]);
  mju_mulMatVec(jz, jacobian_.data(), posture, 6, 7);
  for (int i = 0; i < 6; ++i) rhs[i] = twist[i] - jz[i];
  mju_cholSolve(y, gram, rhs, 6);
  mju_mulMatTVec(qdot, jacobian_.data(), y, 6, 7);
  double joint_torque_nm[7];
  mju_mulMatTVec(joint_torque_nm, jacobian_.data(), force_n, 3, 7);  // linear rows only
  double largest = 1.0;
  for (int i = 0; i < 7; ++i) {
    qdot[i] += posture[i] + joint_torque_nm[i] / kp_[i];
    largest = std::max(largest, std::abs(qdot[i]));
  }
  for (int i = 0; i < 7; ++i) action[i] = qdot[i] / largest;  // 1 rad/s per unit action
}

}  // namespace etank::envs
