// `etank evaluate`: runs a policy in an environment for N episodes, with the tank in any of its modes, and
// writes episodes.csv, summary.json (and steps.csv with --log-steps) into a directory that appears complete
// or not at all; with --video, a clip of the first episodes with the tank gauge (experiments/rollout_video),
// put in place together with the results. The video options are not part of summary.json's arguments: the
// results of a run are the same with and without a video, files included.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/env_options.hpp"
#include "cli/validators.hpp"
#include "config/train_config.hpp"
#include "experiments/policy_factory.hpp"
#include "experiments/rollout.hpp"
#include "experiments/rollout_files.hpp"
#include "experiments/rollout_video.hpp"
#include "render/frame_overlay.hpp"
#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/output_dir.hpp"
#include "runtime/interrupt.hpp"
#include "stack/registry.hpp"
#include "core/tank_mode.hpp"

namespace etank::cli {
namespace {

struct EvaluateOptions {
  EnvOptions env;
  std::string policy = "zero";
  int episodes = 10;
  std::uint64_t seed = 0;
  std::string out;
  bool log_steps = false;
  bool overwrite = false;
  bool env_from_run = false;
  std::optional<std::string> video;
  int video_episodes = 1;
  std::string video_size = "640x480";
  std::optional<double> video_fps;
  std::string camera;
};

// Checked before anything is written; the renderer and encoder check the rest (size against the model's
// buffer, camera, OpenGL, ffmpeg, the path).
std::optional<experiments::VideoOptions> video_options(const EvaluateOptions& o) {
  if (!o.video) return std::nullopt;
  experiments::VideoOptions video;
  video.file = *o.video;
  if (o.video_episodes < 1 || o.video_episodes > o.episodes) {
    throw UserError(fmt::format("--video-episodes {} must be between 1 and --episodes ({})", o.video_episodes,
                                o.episodes));
  }
  video.episodes = o.video_episodes;
  video.size = render::parse_frame_size(o.video_size, "--video-size");
  video.fps = o.video_fps;
  video.camera = o.camera;
  video.overwrite = o.overwrite;
  return video;
}

nlohmann::json arguments_json(const EvaluateOptions& o) {
  nlohmann::json json = to_json(o.env);
  json["policy"] = o.policy;
  json["episodes"] = o.episodes;
  json["seed"] = o.seed;
  json["out"] = o.out;
  json["log_steps"] = o.log_steps;
  json["env_from_run"] = o.env_from_run;
  return json;
}

bool is_environment_flag(const std::string& name) {
  for (const char* prefix : {"--env", "--tank", "--force", "--passivity"})
    if (name.starts_with(prefix) && name != "--env-from-run") return true;
  return false;
}

// --env-from-run: the environment the policy's training run trained in (its config.yaml: task, tank and its
// ports, force fields, power penalty, episode length of its evaluations), Extended State included: a policy
// trained with the tank level in its observation needs it there in inference too.
stack::EnvConfig environment_of(const EvaluateOptions& o, const CLI::App& command) {
  if (!o.env_from_run) return to_env_config(o.env);
  for (const CLI::Option* option : command.get_options()) {
    if (option->count() > 0 && is_environment_flag(option->get_name()))
      throw UserError(fmt::format("--env-from-run takes the environment from the run's config.yaml: {} conflicts "
                                  "with it", option->get_name()));
  }
  const std::filesystem::path file = std::filesystem::path(o.policy) / "config.yaml";
  if (!std::filesystem::exists(file))
    throw UserError(fmt::format("--env-from-run: --policy {} is not a training run directory (no config.yaml)",
                                o.policy));
  const config::TrainConfig run = config::load_train_config(file.string());
  return stack::env_config_of(run, run.evaluation.episode_steps);
}

// A one-line bar redrawn in place on a terminal; one plain line per episode otherwise (logs, pipes).
// With the tank off its level is e0 minus what was spent, a meaningless figure near the default 1e12 J: the
// line then shows the energy spent only.
std::function<void(const experiments::EpisodeRecord&, int)> progress_reporter(bool tank_gates) {
  const bool terminal = ::isatty(::fileno(stdout)) != 0;
  return [terminal, tank_gates](const experiments::EpisodeRecord& e, int total) {
    const int done = e.episode + 1;
    if (terminal) {
      const int width = 30;
      const int filled = done * width / total;
      fmt::print("\r[{}{}] {}/{} episodes", std::string(filled, '#'), std::string(width - filled, ' '), done, total);
      if (done == total) fmt::print("\n");
    } else {
      const std::string tank = tank_gates
                                   ? fmt::format(", tank {:.4f} J{}", e.tank_final_j, e.depleted ? " (depleted)" : "")
                                   : std::string();
      fmt::print("episode {}/{}: return {:.4f}, steps {}, energy spent {:.4f} J{}\n", done, total, e.return_sum,
                 e.steps, e.energy_spent_j, tank);
    }
    std::fflush(stdout);
  };
}

void run_evaluate(const EvaluateOptions& o, const CLI::App& command) {
  if (o.episodes < 1) throw UserError(fmt::format("--episodes {} must be at least 1", o.episodes));
  // Everything that can be refused is checked before the output directory is touched.
  const stack::EnvConfig config = environment_of(o, command);
  std::unique_ptr<core::Env> env = stack::make_env(config);
  std::unique_ptr<core::Policy> policy = experiments::make_policy(o.policy, env->spec(), o.seed);
  std::optional<experiments::RolloutVideo> video;
  if (const auto options = video_options(o)) video.emplace(*env, *options, experiments::VideoLabels{o.policy, std::string(core::to_string(config.tank_mode))});
  io::StagedOutputDir out(o.out, o.overwrite);

  // Written as the episodes run; a failed write (a full disk) is seen at the next episode's end, where stopping
  // is safe, with its cause.
  std::optional<io::AtomicOutputFile> steps_file;
  std::optional<experiments::StepsCsvSink> steps_sink;
  if (o.log_steps) {
    steps_file.emplace(out.staging() / "steps.csv");
    steps_sink.emplace(steps_file->stream(), env->spec());
  }
  experiments::RolloutOptions rollout;
  rollout.episodes = o.episodes;
  rollout.seed = o.seed;
  rollout.policy_name = o.policy;
  std::vector<experiments::StepSink*> sinks;
  if (steps_sink) sinks.push_back(&*steps_sink);
  if (video) sinks.push_back(&*video);
  experiments::StepSinks all_sinks(sinks);
  rollout.step_sink = sinks.empty() ? nullptr : &all_sinks;
  const auto report_progress = progress_reporter(core::gates_torque(config.tank_mode));
  rollout.on_episode_done = [&](const experiments::EpisodeRecord& episode, int total) {
    if (steps_file) steps_file->throw_if_failed();
    report_progress(episode, total);
  };
  rollout.stop_requested = runtime::interrupt_requested;  // Ctrl-C: the staged output directory is discarded
  const experiments::RolloutResult result = experiments::run_rollout(*env, *policy, rollout);

  if (steps_file) steps_file->commit();
  std::ostringstream episodes_csv;
  experiments::write_episodes_csv(episodes_csv, result);
  io::write_file_atomic(out.staging() / "episodes.csv", episodes_csv.str());
  const nlohmann::json summary = experiments::summary_json(result, arguments_json(o));
  io::write_file_atomic(out.staging() / "summary.json", summary.dump(2) + "\n");
  if (video) video->close();  // ffmpeg's failure leaves neither the results nor the video
  out.commit();
  if (video) video->commit();

  // The largest ê_N is a task energy e* only when nothing was gated; with the gate it is bounded by e0 (plus at
  // most one interval's energy: the gate acts at the start of an interval).
  const double max_spent_j = summary["task_energy_estimate_j"].get<double>();
  const std::string energy = core::gates_torque(config.tank_mode)
                                 ? fmt::format("max energy spent {:.4f} J (gated: not a task energy), {} depleted",
                                               max_spent_j, summary["depletions"].get<int>())
                                 : fmt::format("task energy e* (max energy spent) {:.4f} J", max_spent_j);
  fmt::print("{} episodes of '{}' on {} (tank {}): mean return {:.4f}, {}, max passivity residual {:.3g} J → {}\n",
             o.episodes, o.policy, config.name, core::to_string(config.tank_mode), summary["mean_return"].get<double>(), energy,
             experiments::summarize(result).max_passivity_residual_j, o.out);
  if (video) {
    fmt::print("video: {} episode(s), {} frames at {:.4g} frames/s, camera {} → {}\n", o.video_episodes,
               video->frames(), video->fps(), video->camera_name(), *o.video);
  }
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("evaluate", "Run a policy for N episodes and log every joule");
  auto o = std::make_shared<EvaluateOptions>();
  add_env_options(*cmd, o->env, EnvFlagSet::evaluate);
  cmd->add_option("--policy", o->policy,
                  "zero | random | constant:V[,V...] | sine:AMPLITUDE,FREQ_HZ | scripted:door | a training run "
                  "directory (its deterministic SAC actor) | torchscript:FILE.pt")
      ->capture_default_str();
  cmd->add_option("--episodes", o->episodes, "Number of episodes")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Base seed (episode i uses a seed derived from it)")
      ->capture_default_str()
      ->check(seed_value());
  cmd->add_option("--out", o->out, "Results directory (written atomically)")->required();
  cmd->add_flag("--log-steps", o->log_steps, "Also write steps.csv, one row per agent step");
  cmd->add_flag("--env-from-run", o->env_from_run,
                "The environment the --policy run trained in (its config.yaml: task, tank, ports, force fields, "
                "penalty), instead of the environment flags");
  cmd->add_flag("--overwrite", o->overwrite, "Replace an existing results directory (and video)");
  auto* video = cmd->add_option("--video", o->video,
                                "Also film the first episodes: FILE.mp4 (H.264) or FILE.gif, with the tank gauge");
  cmd->add_option("--video-episodes", o->video_episodes, "How many episodes the video shows")
      ->capture_default_str()
      ->needs(video);
  cmd->add_option("--video-size", o->video_size, "Frame size WIDTHxHEIGHT in pixels (at most the model's "
                  "offscreen buffer)")
      ->capture_default_str()
      ->needs(video);
  cmd->add_option("--video-fps", o->video_fps, "Frames per second of simulated time (default: the agent's rate)")
      ->needs(video);
  cmd->add_option("--camera", o->camera, "A camera of the model, or 'free' (default: the model's first camera)")
      ->needs(video);
  cmd->callback([o, cmd] { run_evaluate(*o, *cmd); });
}

}  // namespace etank::cli
