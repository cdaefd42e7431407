#include "experiments/rollout_video.hpp"

#include <fmt/format.h>

#include <cmath>

#include "io/error.hpp"

namespace etank::experiments {
namespace {

const sim::MujocoEnv& mujoco_env_of(core::Env& env) {
  const auto* mujoco = dynamic_cast<const sim::MujocoEnv*>(&env.unwrapped());
  if (mujoco == nullptr)
    throw UserError(fmt::format("environment '{}' has no MuJoCo model to film", env.spec().name));
  return *mujoco;
}

double norm(std::span<const double> values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return std::sqrt(sum);
}

// The largest external force acting now (the force field), or none.
std::optional<std::pair<std::string, double>> acting_force(const mjModel& model, const mjData& data) {
  std::optional<std::pair<std::string, double>> largest;
  for (int body = 1; body < model.nbody; ++body) {
    const double magnitude = mju_norm3(data.xfrc_applied + 6 * body);
    if (magnitude > 0.0 && (!largest || magnitude > largest->second)) {
      const char* name = mj_id2name(&model, mjOBJ_BODY, body);
      largest.emplace(name != nullptr ? name : fmt::format("body {}", body), magnitude);
    }
  }
  return largest;
}

// The renderer is made first (it needs OpenGL): a wrong extension is refused before that costs anything.
render::SceneOptions scene_options(const VideoOptions& options) {
  render::video_format_of(options.file);
  render::SceneOptions scene;
  scene.size = options.size;
  scene.camera = options.camera;
  return scene;
}

double frame_rate(const VideoOptions& options, const core::EnvSpec& spec) {
  return options.fps.value_or(1.0 / spec.control_dt_s);
}

}  // namespace

render::FrameOverlay rollout_overlay(const sim::MujocoEnv& env, const VideoLabels& labels, int episode, int step,
                                     double t_s, const core::StepInfo& info) {
  render::FrameOverlay overlay;
  overlay.title = fmt::format("policy {} | tank {}", labels.policy, labels.tank_mode);
  overlay.lines = {
      {"episode", fmt::format("{}", episode + 1)},
      {"t", fmt::format("{:.2f} s", t_s)},
      {"step", fmt::format("{}", step)},
      {"spent e^_k", fmt::format("{:.4f} J", info.energy_spent_j)},
  };
  if (env.gate_enabled()) overlay.lines.emplace_back("tank e_k", fmt::format("{:.4f} J", info.tank_level_j));
  overlay.lines.emplace_back("|tau|", fmt::format("{:.3f} N.m", norm(info.tau)));
  if (const auto force = acting_force(env.model(), env.data()))
    overlay.lines.emplace_back("force", fmt::format("{:.2f} N on {}", force->second, force->first));
  if (env.gate_enabled()) {
    overlay.gauge = render::TankGauge{info.tank_level_j, env.energy_tank().config().initial_energy_j,
                                      info.tank_depleted};
  }
  return overlay;
}

RolloutFrames::RolloutFrames(core::Env& env, const VideoOptions& options, VideoLabels labels,
                             FrameCallback on_frame)
    : env_(mujoco_env_of(env)),
      episodes_(options.episodes),
      labels_(std::move(labels)),
      fps_(frame_rate(options, env.spec())),
      renderer_(env_.model(), scene_options(options)),
      on_frame_(std::move(on_frame)) {}

void RolloutFrames::on_reset(int episode, const core::ResetResult& reset) {
  episode_frames_ = 0;
  if (episode < episodes_) film(episode, 0, 0.0, reset.info);
}

void RolloutFrames::on_step(const StepRecord& record) {
  if (record.episode >= episodes_) return;
  // Frame i shows the first state at or after t = i / fps (the tolerance absorbs rounding of i·dt).
  while (episode_frames_ <= record.t_s * fps_ + 1e-6) film(record.episode, record.step + 1, record.t_s, *record.info);
}

void RolloutFrames::film(int episode, int step, double t_s, const core::StepInfo& info) {
  on_frame_(renderer_.render(env_.data(), rollout_overlay(env_, labels_, episode, step, t_s, info)));
  ++episode_frames_;
}

RolloutVideo::RolloutVideo(core::Env& env, const VideoOptions& options, VideoLabels labels)
    : frames_(env, options, std::move(labels), [this](std::span<const std::uint8_t> rgb) { encoder_.write_frame(rgb); }),
      encoder_(options.file, render::VideoSettings{options.size, frames_.fps(), options.overwrite}) {}

}  // namespace etank::experiments
