// `etank film`: two policies on the same environment and seed, side by side in one clip
// (experiments/paired_video.hpp), e.g. φ∞ beside φ_e0 swinging the Pendulum up. The environment flags are
// evaluate's and apply to both panels; nothing but the clip is written.
#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/env_options.hpp"
#include "cli/validators.hpp"
#include "experiments/paired_video.hpp"
#include "io/error.hpp"
#include "render/frame_overlay.hpp"

namespace etank::cli {
namespace {

struct FilmOptions {
  EnvOptions env;
  std::vector<std::string> policies;
  std::vector<std::string> labels;
  std::string video;
  std::string panel_size = "320x240";
  std::optional<double> fps;
  std::string camera;
  unsigned long long seed = 0;
  bool overwrite = false;
};

void run_film(const FilmOptions& o) {
  if (o.policies.size() != 2) {
    throw UserError(fmt::format("--policy given {} time(s): give it twice, left panel then right", o.policies.size()));
  }
  if (!o.labels.empty() && o.labels.size() != 2) {
    throw UserError(fmt::format("--label given {} time(s): give it twice or not at all", o.labels.size()));
  }
  const stack::EnvConfig config = to_env_config(o.env);
  const auto label = [&](std::size_t i) { return o.labels.empty() ? o.policies[i] : o.labels[i]; };
  const experiments::VideoPanel left{config, o.policies[0], {label(0), o.env.tank_mode}};
  const experiments::VideoPanel right{config, o.policies[1], {label(1), o.env.tank_mode}};
  experiments::PairedVideoOptions video;
  video.file = o.video;
  video.panel_size = render::parse_frame_size(o.panel_size, "--video-size");
  video.fps = o.fps;
  video.camera = o.camera;
  video.seed = o.seed;
  video.overwrite = o.overwrite;
  const experiments::PairedVideoResult clip = experiments::film_side_by_side(left, right, video);
  fmt::print("{} beside {} on {} (seed {}): {} frames at {:.4g} frames/s → {}\n", label(0), label(1), o.env.env,
             o.seed, clip.frames, clip.fps, o.video);
}

}  // namespace

void add_film_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("film", "Two policies on the same seed, side by side in one video");
  auto o = std::make_shared<FilmOptions>();
  add_env_options(*cmd, o->env, EnvFlagSet::evaluate);
  cmd->add_option("--policy", o->policies, "A policy by name (as evaluate's --policy); twice: left, then right")
      ->required();
  cmd->add_option("--label", o->labels, "The panels' names in the title line (default: the policies); twice");
  cmd->add_option("--video", o->video, "The clip: FILE.mp4 (H.264) or FILE.gif")->required();
  cmd->add_option("--video-size", o->panel_size, "Size WIDTHxHEIGHT of each panel in pixels")->capture_default_str();
  cmd->add_option("--video-fps", o->fps, "Frames per second of simulated time (default: the agent's rate)");
  cmd->add_option("--camera", o->camera, "A camera of the model, or 'free' (default: the model's first camera)");
  cmd->add_option("--seed", o->seed, "The episode's seed, the same for both panels")
      ->capture_default_str()
      ->check(seed_value());
  cmd->add_flag("--overwrite", o->overwrite, "Replace an existing video");
  cmd->callback([o] { run_film(*o); });
}

}  // namespace etank::cli
