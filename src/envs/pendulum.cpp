#include "envs/pendulum.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "io/error.hpp"

namespace etank::envs {
namespace {

constexpr double kInitialAngleMeanRad = -std::numbers::pi / 2.0;  // hanging down
constexpr double kInitialAngleStdRad = 0.05 * std::numbers::pi;

sim::TaskSpec pendulum_task() {
  sim::TaskSpec task;
  task.name = "pendulum";
  task.observation_size = 3;
  task.reward_min = 0.0;  // the reward is in (0, 1]: Extended Termination is admissible
  task.reward_max = 1.0;
  task.control_dt_s = 0.02;  // 50 Hz
  task.max_episode_steps = 500;
  task.metric_names = {"position_error"};
  task.joint_groups = {{"hinge", {"hinge"}}};  // one port over the one joint (--tank-ports hinge:1)
  return task;
}

class PendulumEnv final : public sim::MujocoEnv {
 public:
  PendulumEnv(sim::ModelPtr model, const sim::PhysicsOptions& options, int hinge_qpos, int hinge_dof)
      : sim::MujocoEnv(std::move(model), pendulum_task(), options,
                       [](const mjModel& m) { return std::make_unique<sim::IdentityTransducer>(m.nu); }),
        hinge_qpos_(hinge_qpos),
        hinge_dof_(hinge_dof) {}

 private:
  void reset_state(mjData& data, std::mt19937_64& rng) override {
    std::normal_distribution<double> initial_angle_rad(kInitialAngleMeanRad, kInitialAngleStdRad);
    data.qpos[hinge_qpos_] = initial_angle_rad(rng);
    data.qvel[hinge_dof_] = 0.0;
  }

  void observe(const mjData& data, std::span<double> observation) const override {
    const double beta_rad = data.qpos[hinge_qpos_];
    observation[0] = std::sin(beta_rad);
    observation[1] = std::cos(beta_rad);
    observation[2] = std::tanh(data.qvel[hinge_dof_]);
  }

  double reward(const mjData& data, std::span<const double> mean_torque_nm) const override {
    const double sin_beta = std::sin(data.qpos[hinge_qpos_]);
    const double tanh_rate = std::tanh(data.qvel[hinge_dof_]);
    return 1.0 /
           (1.0 + std::abs(sin_beta - 1.0) + 0.1 * std::abs(tanh_rate) + 0.01 * std::abs(mean_torque_nm[0]));
  }

  void compute_metrics(const mjData& data, std::span<double> metrics) const override {
    metrics[0] = 1.0 - std::sin(data.qpos[hinge_qpos_]);  // position error d
  }

  int hinge_qpos_;
  int hinge_dof_;
};

}  // namespace

std::unique_ptr<sim::MujocoEnv> make_pendulum(const std::filesystem::path& mjcf_path,
                                              const sim::PhysicsOptions& options) {
  sim::ModelPtr model = sim::load_model(mjcf_path);
  const int hinge = sim::require_id(*model, mjOBJ_JOINT, "hinge");
  if (model->jnt_type[hinge] != mjJNT_HINGE || model->nu != 1 || model->actuator_trnid[0] != hinge) {
    throw UserError(
        fmt::format("'{}' is not a pendulum model: it needs a hinge joint 'hinge' driven by "
                    "exactly one actuator (found {} actuators)",
                    mjcf_path.string(), model->nu));
  }
  const int qpos = model->jnt_qposadr[hinge];
  const int dof = model->jnt_dofadr[hinge];
  return std::make_unique<PendulumEnv>(std::move(model), options, qpos, dof);
}

}  // namespace etank::envs
