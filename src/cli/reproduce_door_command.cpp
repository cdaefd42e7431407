// `etank reproduce door`: the paper's passivization-in-inference experiment on DoorOpening (Fig. 5).
#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/validators.hpp"
#include "experiments/door_study.hpp"
#include "render/frame_overlay.hpp"

namespace etank::cli {
namespace {

struct ReproduceDoorOptions {
  std::string out;
  int episodes = 100;
  std::string policy = "scripted:door";
  std::string env = "door";
  double force_magnitude_n = 20.0;
  double force_frequency_hz = 1.0;
  std::string force_body = "hand";
  double margin = 0.0;
  unsigned long long seed = 0;
  bool overwrite = false;
  bool video = false;
  std::string video_format = "mp4";
  std::string video_size = "320x240";
  std::optional<double> video_fps;
};

std::optional<experiments::DoorStudyVideo> video_options(const ReproduceDoorOptions& o) {
  if (!o.video) return std::nullopt;
  experiments::DoorStudyVideo video;
  video.format = o.video_format;
  video.panel_size = render::parse_frame_size(o.video_size, "--video-size");
  video.fps = o.video_fps;
  return video;
}

void run(const ReproduceDoorOptions& o) {
  experiments::DoorStudyOptions options;
  options.out_dir = o.out;
  options.episodes = o.episodes;
  options.policy = o.policy;
  options.env = o.env;
  options.force.amplitude_n = o.force_magnitude_n;
  options.force.frequency_hz = o.force_frequency_hz;
  options.force.body = o.force_body;
  options.margin = o.margin;
  options.seed = o.seed;
  options.overwrite = o.overwrite;
  options.video = video_options(o);
  const experiments::DoorStudyResult result = experiments::run_door_study(options);
  for (const auto& c : result.conditions) {
    fmt::print("{:<16} success {:>3}/{}  mean energy spent {:8.3f} J  depletions {:>3}\n", c.name, c.successes,
               c.episodes, c.mean_energy_spent_j, c.depletions);
  }
  fmt::print("figure: {}\nsummary: {}\n", (options.out_dir / "fig5_energy.png").string(),
             (options.out_dir / "summary.md").string());
  if (options.video) fmt::print("video: {}\n", (options.out_dir / ("door_field." + options.video->format)).string());
}

}  // namespace

void add_reproduce_door_command(CLI::App& reproduce) {
  auto* cmd = reproduce.add_subcommand("door",
                                       "Fig. 5: a third-party agent on DoorOpening, with and without the "
                                       "tank at e*, nominal and under a force field");
  auto o = std::make_shared<ReproduceDoorOptions>();
  cmd->add_option("--out", o->out, "Results directory (must be new or empty unless --overwrite)")->required();
  cmd->add_option("--episodes", o->episodes, "Episodes for e* and per condition (the paper: 100)")
      ->capture_default_str();
  cmd->add_option("--policy", o->policy, "The agent: scripted:door, a trained run, a TorchScript file")
      ->capture_default_str();
  cmd->add_option("--env", o->env,
                  "The Door task: door, or door_robosuite (robosuite v1.0's, for robosuite-benchmark's agents)")
      ->capture_default_str();
  cmd->add_option("--force-magnitude", o->force_magnitude_n, "Amplitude A of the field A·sin(2πft)·z on the hand [N]")
      ->capture_default_str();
  cmd->add_option("--force-frequency", o->force_frequency_hz, "Frequency f of the field [Hz]")->capture_default_str();
  cmd->add_option("--force-body", o->force_body, "Body the field acts on")->capture_default_str();
  cmd->add_option("--margin", o->margin, "Tank e0 = e*·(1 + margin) (the paper: 0)")->capture_default_str();
  cmd->add_option("--seed", o->seed, "First evaluation seed (e* uses held-out seeds)")
      ->capture_default_str()
      ->check(seed_value());
  cmd->add_flag("--overwrite", o->overwrite, "Replace an existing results directory");
  auto* video = cmd->add_flag("--video", o->video,
                              "Also write DIR/door_field.mp4: phi_inf|inf,d beside phi_inf|e*,d on the first seed");
  cmd->add_option("--video-format", o->video_format, "mp4 or gif")
      ->capture_default_str()
      ->check(CLI::IsMember({"mp4", "gif"}))
      ->needs(video);
  cmd->add_option("--video-size", o->video_size, "Size WIDTHxHEIGHT of each panel in pixels (at most 640x480)")
      ->capture_default_str()
      ->needs(video);
  cmd->add_option("--video-fps", o->video_fps, "Frames per second of simulated time (default: the agent's 50)")
      ->needs(video);
  cmd->callback([o] { run(*o); });
}

}  // namespace etank::cli
