// A task of its own for the stock `etank` CLI: a two-link planar arm (reacher.xml) whose fingertip should reach
// a fixed target. Built into a plugin (a shared library) against the installed etank, loaded with
//   etank --plugin ./libreacher_task.so evaluate --env reacher --policy random --episodes 3 --out eval
//
//   reset:       shoulder ~ U(−π, π), elbow ~ U(−2, 2) [rad], at rest
//   observation: [cos q1, sin q1, cos q2, sin q2, tanh q̇1, tanh q̇2, Δx, Δy]  (Δ = fingertip − target [m])
//   reward:      1 / (1 + 10 |Δ| + 0.1 |τ|²), τ the joint torque applied over the step [N·m]: in (0, 1]
//                (non-negative, so Extended Termination is admissible)
//   metric:      distance_m = |Δ|
//   tank ports:  one, "arm", over both joints (--tank-ports arm:2)
#include <etank/envs/task_plugin.hpp>
#include <etank/io/error.hpp>
#include <etank/sim/mujoco_env.hpp>
#include <etank/sim/model.hpp>

#include <cmath>
#include <numbers>
#include <random>

#ifndef REACHER_MJCF
#error "REACHER_MJCF: the absolute path of reacher.xml (set by CMakeLists.txt)"
#endif

namespace {

using etank::sim::MujocoEnv;

etank::sim::TaskSpec reacher_spec() {
  etank::sim::TaskSpec spec;
  spec.name = "reacher";
  spec.observation_size = 8;
  spec.reward_min = 0.0;
  spec.reward_max = 1.0;
  spec.control_dt_s = 0.02;  // 50 Hz: 2 physics steps of 0.01 s
  spec.max_episode_steps = 200;
  spec.metric_names = {"distance_m"};
  spec.joint_groups = {{"arm", {"shoulder", "elbow"}}};
  return spec;
}

class ReacherEnv final : public MujocoEnv {
 public:
  ReacherEnv(etank::sim::ModelPtr model, const etank::sim::PhysicsOptions& physics)
      : MujocoEnv(std::move(model), reacher_spec(), physics,
                  [](const mjModel& m) { return std::make_unique<etank::sim::IdentityTransducer>(m.nu); }),
        fingertip_(etank::sim::require_id(this->model(), mjOBJ_SITE, "fingertip")),
        target_(etank::sim::require_id(this->model(), mjOBJ_SITE, "target")) {}

 private:
  void reset_state(mjData& data, std::mt19937_64& rng) override {
    std::uniform_real_distribution<double> shoulder(-std::numbers::pi, std::numbers::pi);
    std::uniform_real_distribution<double> elbow(-2.0, 2.0);
    data.qpos[0] = shoulder(rng);
    data.qpos[1] = elbow(rng);
  }

  void observe(const mjData& data, std::span<double> observation) const override {
    observation[0] = std::cos(data.qpos[0]);
    observation[1] = std::sin(data.qpos[0]);
    observation[2] = std::cos(data.qpos[1]);
    observation[3] = std::sin(data.qpos[1]);
    observation[4] = std::tanh(data.qvel[0]);
    observation[5] = std::tanh(data.qvel[1]);
    observation[6] = offset(data, 0);
    observation[7] = offset(data, 1);
  }

  double reward(const mjData& data, std::span<const double> mean_torque_nm) const override {
    const double effort = mean_torque_nm[0] * mean_torque_nm[0] + mean_torque_nm[1] * mean_torque_nm[1];
    return 1.0 / (1.0 + 10.0 * distance_m(data) + 0.1 * effort);
  }

  void compute_metrics(const mjData& data, std::span<double> metrics) const override {
    metrics[0] = distance_m(data);
  }

  double offset(const mjData& data, int axis) const {
    return data.site_xpos[3 * fingertip_ + axis] - data.site_xpos[3 * target_ + axis];
  }
  double distance_m(const mjData& data) const { return std::hypot(offset(data, 0), offset(data, 1)); }

  int fingertip_;
  int target_;
};

std::unique_ptr<MujocoEnv> make_reacher(const std::filesystem::path& mjcf, const etank::sim::PhysicsOptions& physics) {
  etank::sim::ModelPtr model = etank::sim::load_model(mjcf);
  if (model->nu != 2 || model->njnt != 2) {
    throw etank::UserError(mjcf.string() + " is not a reacher: it needs the two joints shoulder and elbow, "
                           "each driven by one motor");
  }
  return std::make_unique<ReacherEnv>(std::move(model), physics);
}

}  // namespace

// The plugin's entry point: its tasks, added to the registry it is handed (envs/task_plugin.hpp).
ETANK_TASK_PLUGIN(registry) {
  registry.add({.name = "reacher", .default_model = REACHER_MJCF, .make = make_reacher});
}
