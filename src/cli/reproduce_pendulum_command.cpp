// `etank reproduce pendulum`: the paper's Pendulum study (Fig. 6) in one command.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/launcher_options.hpp"
#include "experiments/pendulum_study.hpp"
#include "experiments/study_video.hpp"
#include "render/frame_overlay.hpp"
#include "io/install_location.hpp"

namespace etank::cli {
namespace {

struct ReproduceOptions {
  std::string profile = "quick";
  std::string seeds;  // default: the profile's (paper: 0,7,11,17,29)
  std::string agents;
  std::string config;
  std::string out;
  std::vector<std::string> overrides;  // appended to the profile's own, recorded in study.json
  double margin = 0.0;
  LauncherFlags launch;
  bool video = false;
  std::string video_format = "mp4";
  std::string video_size = "320x240";
};

std::filesystem::path default_config(const std::string& name) {
  if (const char* dir = std::getenv("ETANK_CONFIGS")) return std::filesystem::path(dir) / name;
  // An installed etank reads the presets installed with it (<prefix>/share/etank/configs).
  if (auto installed = io::data_directory_near_program(ETANK_INSTALLED_CONFIGS_FROM_BIN)) return *installed / name;
  return std::filesystem::path(ETANK_CONFIG_DIR) / name;
}

// The command that runs this study again, with every setting spelled out: what `etank status` offers to resume.
std::vector<std::string> resume_command(const ReproduceOptions& o, const experiments::PendulumStudyOptions& p) {
  std::vector<std::string> args{"reproduce", "pendulum", "--profile", o.profile, "--seeds", o.seeds.empty() ? p.profile.default_seeds : o.seeds,
                                "--config", std::filesystem::absolute(p.config_path).string(), "--out",
                                std::filesystem::absolute(p.out_dir).string()};
  if (!o.agents.empty()) args.insert(args.end(), {"--agents", o.agents});
  for (const auto& s : o.overrides) args.insert(args.end(), {"--set", s});
  if (o.margin != 0.0) args.insert(args.end(), {"--margin", fmt::format("{}", o.margin)});
  const auto launch = launcher_arguments(o.launch);
  args.insert(args.end(), launch.begin(), launch.end());
  return args;
}

void run(const ReproduceOptions& o) {
  experiments::PendulumStudyOptions options;
  options.profile = experiments::pendulum_profile(o.profile);
  options.profile.overrides.insert(options.profile.overrides.end(), o.overrides.begin(), o.overrides.end());
  options.seeds = experiments::parse_seed_list(o.seeds.empty() ? options.profile.default_seeds : o.seeds);
  options.agents = experiments::parse_agent_list(o.agents);
  options.config_path = o.config.empty() ? default_config("pendulum.yaml") : std::filesystem::path(o.config);
  options.out_dir = o.out;
  options.margin = o.margin;
  options.command = resume_command(o, options);
  std::optional<experiments::StudyVideoOptions> video;
  if (o.video) {
    video.emplace();
    video->format = o.video_format;
    video->panel_size = render::parse_frame_size(o.video_size, "--video-size");
    experiments::check_study_video(*video);  // before hours of training, not after
  }
  auto launcher = make_launcher(o.launch);
  if (experiments::run_pendulum_study(options, *launcher) == experiments::LaunchOutcome::submitted) {
    if (video) fmt::print("video: not made yet; the study was submitted (--wait makes it when the study ends)\n");
    return;
  }
  fmt::print("figures: {}\nsummary: {}\n", (options.out_dir / "figures").string(),
             (options.out_dir / "summary.md").string());
  if (video) {
    const auto clip = experiments::film_pendulum_study(options.out_dir, options.seeds.front(), *video);
    fmt::print("video: {} (seed {}, {} frames)\n", experiments::study_video_path(options.out_dir, *video).string(),
               options.seeds.front(), clip.frames);
  }
}

}  // namespace

void add_reproduce_pendulum_command(CLI::App& reproduce) {
  auto* cmd = reproduce.add_subcommand("pendulum", "Fig. 6: train φ∞ and φ_e0, measure e*, compare in inference");
  auto o = std::make_shared<ReproduceOptions>();
  cmd->add_option("--profile", o->profile,
                  "quick (minutes, the README's main job), paper (Table I, hours) or smoke (seconds)")
      ->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "Comma-separated seeds (default: paper 0,7,11,17,29; quick 0,7,11; smoke 0,1)");
  cmd->add_option("--agents", o->agents, "Extra agents: phi_e0_state adds the Extended State variant");
  cmd->add_option("--config", o->config, "Training config (default: configs/pendulum.yaml)");
  cmd->add_option("--out", o->out, "Study directory (re-running resumes it)")->required();
  cmd->add_option("--set", o->overrides,
                  "Override a training config value for every run, after the profile's: section.key=value "
                  "(repeatable; recorded in study.json, so a resumed study must repeat it)");
  cmd->add_option("--margin", o->margin, "e0 = e*(φ∞)·(1 + margin) for φ_e0 (the paper: 0)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  add_launcher_options(cmd, o->launch);
  auto* video = cmd->add_flag("--video", o->video,
                              "Also write DIR/figures/swing_up.mp4: phi_inf beside phi_e0 of the first seed");
  cmd->add_option("--video-format", o->video_format, "mp4 or gif")
      ->capture_default_str()
      ->check(CLI::IsMember({"mp4", "gif"}))
      ->needs(video);
  cmd->add_option("--video-size", o->video_size, "Size WIDTHxHEIGHT of each panel in pixels")
      ->capture_default_str()
      ->needs(video);
  cmd->callback([o] { run(*o); });
}

}  // namespace etank::cli
