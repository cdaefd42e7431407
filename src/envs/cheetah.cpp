#include "envs/cheetah.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "io/error.hpp"

namespace etank::envs {
namespace {

// Gymnasium HalfCheetah-v5's defaults (half_cheetah_v5.py).
constexpr double kControlPeriodS = 0.05;  // frame_skip 5 × timestep 0.01
constexpr int kEpisodeSteps = 1000;       // max_episode_steps of the registration
constexpr double kForwardRewardWeight = 1.0;
constexpr double kControlCostWeight = 0.1;
constexpr double kResetNoiseScale = 0.1;  // qpos + U(−s, s), qvel + s · N(0, 1)
constexpr std::size_t kJointsPerLeg = 3;       // back:3, front:3

enum Metric : std::size_t { kForwardVelocity, kPositivePower, kMetricCount };

sim::TaskSpec cheetah_task(const mjModel& model) {
  sim::TaskSpec task;
  task.name = "cheetah";
  task.observation_size = static_cast<std::size_t>(model.nq - 1 + model.nv);  // root x left out
  // ẋ has no bound either way: a negative reward is always possible, so Extended Termination is refused.
  task.reward_min = -std::numeric_limits<double>::infinity();
  task.reward_max = std::numeric_limits<double>::infinity();
  task.control_dt_s = kControlPeriodS;
  task.max_episode_steps = kEpisodeSteps;
  task.metric_names = {"forward_velocity_m_s", "positive_power_w"};
  // The tank's ports (--tank-ports back:3,front:3): one per leg, in actuator order.
  task.joint_groups = {{"back", {kCheetahLegJoints.begin(), kCheetahLegJoints.begin() + kJointsPerLeg}},
                       {"front", {kCheetahLegJoints.begin() + kJointsPerLeg, kCheetahLegJoints.end()}}};
  return task;
}

// Joint torque per unit of control of each motor (gear × gain), in actuator order = accounted joint order.
using TorquePerControl = std::array<double, kCheetahLegJoints.size()>;

class CheetahEnv final : public sim::MujocoEnv {
 public:
  CheetahEnv(sim::ModelPtr model, sim::TaskSpec task, const sim::PhysicsOptions& options,
             const TorquePerControl& torque_per_control)
      : sim::MujocoEnv(std::move(model), std::move(task), options,
                       [](const mjModel& m) { return std::make_unique<sim::IdentityTransducer>(m.nu); }),
        torque_per_control_(torque_per_control) {}

 private:
  // Root x is the first coordinate (make_cheetah checks): qpos[0], qvel[0].
  void reset_state(mjData& data, std::mt19937_64& rng) override {
    std::uniform_real_distribution<double> position_noise(-kResetNoiseScale, kResetNoiseScale);
    std::normal_distribution<double> velocity_noise(0.0, kResetNoiseScale);
    for (int i = 0; i < model().nq; ++i) data.qpos[i] += position_noise(rng);
    for (int i = 0; i < model().nv; ++i) data.qvel[i] += velocity_noise(rng);
    step_start_x_m_ = data.qpos[0];
    step_positive_work_j_ = 0.0;
  }

  void begin_step(const mjData& data) override {
    step_start_x_m_ = data.qpos[0];
    step_positive_work_j_ = 0.0;
  }

  // Joint by joint: the work of a joint absorbing energy does not offset another's (unlike the tank's books).
  void end_substep(std::span<const double> joint_torque, std::span<const double> joint_displacement) override {
    for (std::size_t i = 0; i < joint_torque.size(); ++i) {
      step_positive_work_j_ += std::max(0.0, joint_torque[i] * joint_displacement[i]);
    }
  }

  void observe(const mjData& data, std::span<double> observation) const override {
    const int nq = model().nq;
    std::copy(data.qpos + 1, data.qpos + nq, observation.begin());
    std::copy(data.qvel, data.qvel + model().nv, observation.begin() + (nq - 1));
  }

  double reward(const mjData& data, std::span<const double> mean_torque_nm) const override {
    double control_norm_squared = 0.0;
    for (std::size_t i = 0; i < mean_torque_nm.size(); ++i) {
      const double control = mean_torque_nm[i] / torque_per_control_[i];
      control_norm_squared += control * control;
    }
    return kForwardRewardWeight * forward_velocity_m_s(data) - kControlCostWeight * control_norm_squared;
  }

  void compute_metrics(const mjData& data, std::span<double> metrics) const override {
    metrics[kForwardVelocity] = forward_velocity_m_s(data);
    metrics[kPositivePower] = step_positive_work_j_ / kControlPeriodS;
  }

  // Gymnasium's x_velocity: the displacement of root x over the step, over the step's duration (0 at reset).
  double forward_velocity_m_s(const mjData& data) const { return (data.qpos[0] - step_start_x_m_) / kControlPeriodS; }

  TorquePerControl torque_per_control_;
  double step_start_x_m_ = 0.0;
  double step_positive_work_j_ = 0.0;  // Σ over the step's substeps of Σ_i max(0, τ_i Δq_i)
};

void require_root_x_first(const mjModel& model, const std::filesystem::path& mjcf_path) {
  const int root_x = sim::require_id(model, mjOBJ_JOINT, "rootx");
  if (model.jnt_type[root_x] != mjJNT_SLIDE || model.jnt_qposadr[root_x] != 0 || model.jnt_dofadr[root_x] != 0) {
    throw UserError(fmt::format("'{}' is not a cheetah model: joint 'rootx' must be a slide joint and the model's "
                                "first coordinate (the observation leaves it out)",
                                mjcf_path.string()));
  }
}

TorquePerControl require_leg_motors(const mjModel& model, const std::filesystem::path& mjcf_path) {
  if (model.nu != static_cast<int>(kCheetahLegJoints.size())) {
    throw UserError(fmt::format("'{}' is not a cheetah model: it needs 6 actuators, one per leg joint ({}), found {}",
                                mjcf_path.string(), fmt::join(kCheetahLegJoints, ", "), model.nu));
  }
  TorquePerControl torque_per_control{};
  for (int a = 0; a < model.nu; ++a) {
    const int joint = sim::require_id(model, mjOBJ_JOINT, kCheetahLegJoints[a]);
    torque_per_control[a] = model.actuator_gear[6 * a] * model.actuator_gainprm[a * mjNGAIN];
    if (model.actuator_trnid[2 * a] != joint || model.actuator_gaintype[a] != mjGAIN_FIXED ||
        torque_per_control[a] == 0.0) {
      throw UserError(fmt::format("'{}' is not a cheetah model: actuator {} must be a motor with a non-zero gear "
                                  "driving joint '{}' (the legs' joints in order: {})",
                                  mjcf_path.string(), a, kCheetahLegJoints[a], fmt::join(kCheetahLegJoints, ", ")));
    }
  }
  return torque_per_control;
}

}  // namespace

std::unique_ptr<sim::MujocoEnv> make_cheetah(const std::filesystem::path& mjcf_path,
                                             const sim::PhysicsOptions& options) {
  sim::ModelPtr model = sim::load_model(mjcf_path);
  require_root_x_first(*model, mjcf_path);
  const TorquePerControl torque_per_control = require_leg_motors(*model, mjcf_path);
  sim::TaskSpec task = cheetah_task(*model);
  return std::make_unique<CheetahEnv>(std::move(model), std::move(task), options, torque_per_control);
}

}  // namespace etank::envs
