// The Door MJCF against its references: Franka's modified-DH chain (computed here, independently of the
// MJCF body offsets), the reference limits and masses, and the latch: the door stays shut while the latch is
// untouched and swings once it is turned.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "envs/door.hpp"
#include "sim/model.hpp"

namespace etank {
namespace {

using std::numbers::pi;
using Matrix4 = std::array<std::array<double, 4>, 4>;

// Franka Emika Panda, modified DH (Craig): a_{i-1}, d_i, α_{i-1} per joint, then the flange.
struct DhRow {
  double a_m, d_m, alpha_rad;
};
constexpr std::array<DhRow, 7> kPandaDh = {{{0.0, 0.333, 0.0},
                                            {0.0, 0.0, -pi / 2},
                                            {0.0, 0.316, pi / 2},
                                            {0.0825, 0.0, pi / 2},
                                            {-0.0825, 0.384, -pi / 2},
                                            {0.0, 0.0, pi / 2},
                                            {0.088, 0.0, pi / 2}}};
constexpr double kFlangeDM = 0.107;

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 c{};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) c[i][j] += a[i][k] * b[k][j];
    }
  }
  return c;
}

// Craig: T_{i-1,i} = RotX(α_{i-1}) · TransX(a_{i-1}) · RotZ(θ_i) · TransZ(d_i).
Matrix4 modified_dh(double a, double d, double alpha, double theta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), ct = std::cos(theta), st = std::sin(theta);
  return {{{ct, -st, 0.0, a}, {st * ca, ct * ca, -sa, -d * sa}, {st * sa, ct * sa, ca, d * ca}, {0, 0, 0, 1}}};
}

class DoorModel : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = sim::load_model(sim::find_asset(envs::kDoorAsset));
    data_ = sim::make_data(*model_);
  }
  int id(mjtObj type, const char* name) const { return sim::require_id(*model_, type, name); }
  void set_arm(const std::array<double, 7>& q) {
    for (int i = 0; i < 7; ++i) {
      const std::string joint = "joint" + std::to_string(i + 1);
      data_->qpos[model_->jnt_qposadr[id(mjOBJ_JOINT, joint.c_str())]] = q[i];
    }
    mj_forward(model_.get(), data_.get());
  }
  // Every link frame and the flange against the DH chain, in the frame of link0.
  void expect_chain_matches_dh(const std::array<double, 7>& q) {
    set_arm(q);
    const int base = id(mjOBJ_BODY, "link0");
    Matrix4 base_inverse{};  // world → link0
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) base_inverse[i][j] = data_->xmat[9 * base + 3 * j + i];
      for (int j = 0; j < 3; ++j) base_inverse[i][3] -= base_inverse[i][j] * data_->xpos[3 * base + j];
    }
    base_inverse[3][3] = 1.0;
    Matrix4 chain = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
    for (int link = 0; link <= 7; ++link) {
      if (link < 7) {
        chain = multiply(chain, modified_dh(kPandaDh[link].a_m, kPandaDh[link].d_m, kPandaDh[link].alpha_rad, q[link]));
      } else {
        chain = multiply(chain, modified_dh(0.0, kFlangeDM, 0.0, 0.0));
      }
      // The flange is the hand body turned by -π/4 about z: compare its position and z axis.
      const std::string body_name = link < 7 ? "link" + std::to_string(link + 1) : "hand";
      const int body = id(mjOBJ_BODY, body_name.c_str());
      Matrix4 world{};
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) world[i][j] = data_->xmat[9 * body + 3 * i + j];
        world[i][3] = data_->xpos[3 * body + i];
      }
      world[3][3] = 1.0;
      const Matrix4 in_base = multiply(base_inverse, world);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(in_base[i][3], chain[i][3], 1e-9) << body_name << " position " << i;
        EXPECT_NEAR(in_base[i][2], chain[i][2], 1e-9) << body_name << " z axis " << i;
        if (link < 7) {
          EXPECT_NEAR(in_base[i][0], chain[i][0], 1e-9) << body_name << " x axis " << i;
        }
      }
      if (link == 7) {
        // hand x = flange x rotated by -π/4 about the common z axis
        for (int i = 0; i < 3; ++i) {
          const double expected = std::cos(-pi / 4) * chain[i][0] + std::sin(-pi / 4) * chain[i][1];
          EXPECT_NEAR(in_base[i][0], expected, 1e-9) << "hand x axis " << i;
        }
      }
    }
  }

  sim::ModelPtr model_;
  sim::DataPtr data_;
};

TEST_F(DoorModel, LoadsWithTheReferenceTimestepJointsAndLimits) {
  EXPECT_DOUBLE_EQ(model_->opt.timestep, 0.002);
  EXPECT_TRUE(model_->opt.enableflags & mjENBL_ENERGY);
  EXPECT_EQ(model_->nu, 9);  // 7 arm motors + 2 finger motors
  const std::array<std::array<double, 2>, 7> ranges = {{{-2.8973, 2.8973},
                                                        {-1.7628, 1.7628},
                                                        {-2.8973, 2.8973},
                                                        {-3.0718, -0.0698},
                                                        {-2.8973, 2.8973},
                                                        {-0.0175, 3.7525},
                                                        {-2.8973, 2.8973}}};
  const std::array<double, 7> torque_limits = {87, 87, 87, 87, 12, 12, 12};
  const std::array<double, 7> masses = {4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 0.735522};
  for (int i = 0; i < 7; ++i) {
    const std::string name = "joint" + std::to_string(i + 1);
    const int joint = id(mjOBJ_JOINT, name.c_str());
    EXPECT_TRUE(model_->jnt_limited[joint]) << name;
    EXPECT_DOUBLE_EQ(model_->jnt_range[2 * joint], ranges[i][0]) << name;
    EXPECT_DOUBLE_EQ(model_->jnt_range[2 * joint + 1], ranges[i][1]) << name;
    const int actuator = id(mjOBJ_ACTUATOR, name.c_str());
    EXPECT_DOUBLE_EQ(model_->actuator_ctrlrange[2 * actuator], -torque_limits[i]) << name;
    EXPECT_DOUBLE_EQ(model_->actuator_ctrlrange[2 * actuator + 1], torque_limits[i]) << name;
    const std::string link = "link" + std::to_string(i + 1);
    EXPECT_DOUBLE_EQ(model_->body_mass[id(mjOBJ_BODY, link.c_str())], masses[i]) << link;
  }
  const int hinge = id(mjOBJ_JOINT, "hinge"), latch = id(mjOBJ_JOINT, "latch");
  EXPECT_DOUBLE_EQ(model_->jnt_range[2 * hinge], 0.0);
  EXPECT_DOUBLE_EQ(model_->jnt_range[2 * hinge + 1], 0.4);
  EXPECT_DOUBLE_EQ(model_->dof_damping[model_->jnt_dofadr[hinge]], 0.1);
  EXPECT_NEAR(model_->jnt_range[2 * latch], -pi / 2, 1e-9);
  EXPECT_NEAR(model_->jnt_range[2 * latch + 1], pi / 2, 1e-9);
  EXPECT_DOUBLE_EQ(model_->dof_frictionloss[model_->jnt_dofadr[latch]], 0.1);
  EXPECT_DOUBLE_EQ(model_->jnt_stiffness[latch], 1.0);
  EXPECT_DOUBLE_EQ(model_->body_mass[id(mjOBJ_BODY, "door")], 2.43);
  EXPECT_DOUBLE_EQ(model_->body_mass[id(mjOBJ_BODY, "latch")], 0.1);
  EXPECT_GE(model_->body_mocapid[id(mjOBJ_BODY, "door_object")], 0);
}

TEST_F(DoorModel, ForwardKinematicsAtQ0MatchesTheModifiedDhTable) {
  expect_chain_matches_dh({0.0, pi / 16, 0.0, -pi / 2 - pi / 3, 0.0, pi - 0.2, pi / 4});
}

TEST_F(DoorModel, ForwardKinematicsAtRandomJointsMatchesTheModifiedDhTable) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  for (int trial = 0; trial < 5; ++trial) {
    std::array<double, 7> q{};
    for (double& qi : q) qi = angle(rng);
    SCOPED_TRACE(trial);
    expect_chain_matches_dh(q);
  }
}

// Pulls the door toward the robot for 2 s with a constant torque on the latch; gravity off so that the arm,
// unactuated here, stays where it is and away from the door. Returns the hinge angle reached.
double pull_door(sim::ModelPtr& model, double latch_torque_nm) {
  model->opt.gravity[2] = 0.0;
  sim::DataPtr data = sim::make_data(*model);
  mj_forward(model.get(), data.get());
  const int door = sim::require_id(*model, mjOBJ_BODY, "door");
  const int latch = sim::require_id(*model, mjOBJ_BODY, "latch");
  const double normal[3] = {data->xmat[9 * door + 1], data->xmat[9 * door + 4], data->xmat[9 * door + 7]};
  for (int axis = 0; axis < 3; ++axis) {
    data->xfrc_applied[6 * door + axis] = -5.0 * normal[axis];            // 5 N toward the robot
    data->xfrc_applied[6 * latch + 3 + axis] = latch_torque_nm * normal[axis];  // about the latch axis
  }
  for (int step = 0; step < 1000; ++step) mj_step(model.get(), data.get());
  return data->qpos[model->jnt_qposadr[sim::require_id(*model, mjOBJ_JOINT, "hinge")]];
}

TEST_F(DoorModel, DoorStaysShutWhileTheLatchIsUntouched) {
  EXPECT_LT(pull_door(model_, 0.0), 0.01);  // only the 2 mm play between bolt and striker
}

TEST_F(DoorModel, DoorStaysShutWhenTheLatchIsTurnedTooLittle) {
  // 0.2 N·m against the 1 N·m/rad spring and 0.1 N·m friction turns the latch by ≈ 0.1 rad: not enough.
  EXPECT_LT(pull_door(model_, 0.2), 0.01);
}

TEST_F(DoorModel, DoorSwingsOnceTheLatchIsTurnedEitherWay) {
  EXPECT_GT(pull_door(model_, 0.8), envs::kDoorSuccessHingeRad);
  model_ = sim::load_model(sim::find_asset(envs::kDoorAsset));
  EXPECT_GT(pull_door(model_, -0.8), envs::kDoorSuccessHingeRad);
}

}  // namespace
}  // namespace etank
