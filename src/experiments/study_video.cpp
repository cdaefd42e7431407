#include "experiments/study_video.hpp"

#include "experiments/pendulum_study.hpp"

#include <fmt/format.h>

#include "io/error.hpp"
#include "render/scene_renderer.hpp"
#include "render/video_encoder.hpp"
#include "sim/mujoco_env.hpp"

namespace etank::experiments {
namespace {

namespace fs = std::filesystem;

stack::EnvConfig evaluation_env() {
  stack::EnvConfig config;
  config.name = "pendulum";
  config.tank_mode = core::TankMode::off;  // as the study evaluates: e* and the error without the gate
  return config;
}

fs::path trained_run(const fs::path& study_dir, const std::string& agent, std::uint64_t seed) {
  const fs::path run = study_dir / "train" / agent / fmt::format("seed_{}", seed);
  if (!fs::is_directory(run)) {
    throw UserError(fmt::format("video: no trained run {} (has the study trained seed {}?)", run.string(), seed));
  }
  return run;
}

}  // namespace

fs::path study_video_path(const fs::path& study_dir, const StudyVideoOptions& options) {
  return study_dir / "figures" / ("swing_up." + options.format);
}

void check_study_video(const StudyVideoOptions& options) {
  render::video_format_of(study_video_path("study", options));
  render::find_ffmpeg();
  const std::unique_ptr<core::Env> env = stack::make_env(evaluation_env());
  render::SceneOptions scene;
  scene.size = options.panel_size;
  render::SceneRenderer probe(dynamic_cast<const sim::MujocoEnv&>(env->unwrapped()).model(), scene);
}

PairedVideoResult film_pendulum_study(const fs::path& study_dir, std::uint64_t seed, const StudyVideoOptions& options) {
  const VideoPanel left{evaluation_env(), trained_run(study_dir, "phi_inf", seed).string(), {"phi_inf", "off"}};
  const VideoPanel right{evaluation_env(), trained_run(study_dir, "phi_e0", seed).string(), {"phi_e0", "off"}};
  PairedVideoOptions video;
  video.file = study_video_path(study_dir, options);
  video.panel_size = options.panel_size;
  video.fps = options.fps;
  video.seed = kEvaluationSeedOffset + seed;
  video.overwrite = true;  // a re-run of the study films its policies again
  return film_side_by_side(left, right, video);
}

}  // namespace etank::experiments
