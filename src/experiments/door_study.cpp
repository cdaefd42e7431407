#include "experiments/door_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "envs/door.hpp"
#include "experiments/door_report.hpp"
#include "experiments/paired_video.hpp"
#include "experiments/policy_factory.hpp"
#include "experiments/rollout.hpp"
#include "io/error.hpp"
#include "io/output_dir.hpp"
#include "render/scene_renderer.hpp"
#include "render/video_encoder.hpp"
#include "tank/task_energy.hpp"
#include "stack/registry.hpp"

namespace etank::experiments {

namespace {

struct Condition {
  const char* name;
  bool tank;
  bool field;
};
constexpr std::array<Condition, 4> kConditions = {{{"phi_inf", false, false},
                                                   {"phi_estar", true, false},
                                                   {"phi_inf_field", false, true},
                                                   {"phi_estar_field", true, true}}};

void validate(const DoorStudyOptions& options) {
  if (options.episodes < 1) throw UserError(fmt::format("--episodes {}: must be at least 1", options.episodes));
  if (!std::isfinite(options.margin) || options.margin < 0.0) {
    throw UserError(fmt::format("--margin {}: must be finite and >= 0", options.margin));
  }
  if (!std::isfinite(options.force.amplitude_n) || options.force.amplitude_n < 0.0) {
    throw UserError(fmt::format("--force-magnitude {}: must be a finite force >= 0 N", options.force.amplitude_n));
  }
  if (!std::isfinite(options.force.frequency_hz) || options.force.frequency_hz < 0.0) {
    throw UserError(fmt::format("--force-frequency {}: must be finite and >= 0 Hz", options.force.frequency_hz));
  }
}

// The Door with the tank gating (inference) or only measuring (off), and the periodic field δ or not.
stack::EnvConfig door_env_config(bool gate, double initial_energy_j, bool field, const DoorStudyOptions& options) {
  stack::EnvConfig config;
  config.name = options.env;
  config.tank.initial_energy_j = initial_energy_j;
  config.tank_mode = gate ? core::TankMode::inference : core::TankMode::off;
  config.passivity_tolerance_j = options.passivity_tolerance_j;
  if (field) config.periodic_force = options.force;
  return config;
}

std::unique_ptr<core::Env> make_door_stack(bool gate, double initial_energy_j, bool field,
                                           const DoorStudyOptions& options) {
  return stack::make_env(door_env_config(gate, initial_energy_j, field, options));
}

std::filesystem::path video_name(const DoorStudyVideo& video) { return "door_field." + video.format; }

// Refuses a bad video request before minutes of rollouts: the extension, ffmpeg, OpenGL and the frame size
// against the Door's offscreen buffer.
void check_video(const DoorStudyVideo& video, core::Env& door) {
  render::video_format_of(video_name(video));
  render::find_ffmpeg();
  const auto& mujoco = dynamic_cast<const sim::MujocoEnv&>(door.unwrapped());
  render::SceneOptions scene;
  scene.size = video.panel_size;
  render::SceneRenderer probe(mujoco.model(), scene);
}

// Step 4: φ∞|∞,δ beside φ∞|e*,δ, episode 0 of the evaluation seeds, into the staging directory.
void film_field_conditions(const DoorStudyOptions& options, double initial_energy_j,
                           const std::filesystem::path& dir) {
  const VideoPanel left{door_env_config(false, std::max(1.0, initial_energy_j), true, options), options.policy,
                        {"phi_inf|inf,d", "off"}};  // short: the title shares the frame's top line
  const VideoPanel right{door_env_config(true, initial_energy_j, true, options), options.policy,
                         {"phi_inf|e*,d", "e0 = e*"}};
  PairedVideoOptions video;
  video.file = dir / video_name(*options.video);
  video.panel_size = options.video->panel_size;
  video.fps = options.video->fps;
  video.seed = options.seed;
  const PairedVideoResult clip = film_side_by_side(left, right, video);
  fmt::print("video: {} frames at {:.4g} frames/s\n", clip.frames, clip.fps);
}

// Keeps ê_k of every step (the figure), the largest hinge angle (success) and the residual violations.
class DoorStepSink final : public StepSink {
 public:
  DoorStepSink(int episodes, std::size_t hinge_metric, double tolerance_j)
      : energy_curves_(episodes), max_hinge_rad_(episodes, 0.0), hinge_metric_(hinge_metric), tolerance_j_(tolerance_j) {}
  void on_step(const StepRecord& record) override {
    const core::StepInfo& info = *record.info;
    energy_curves_[record.episode].push_back(info.energy_spent_j);
    max_hinge_rad_[record.episode] = std::max(max_hinge_rad_[record.episode], info.metrics[hinge_metric_]);
    if (info.passivity_residual_j > tolerance_j_) ++violations_;
  }
  std::vector<std::vector<double>> energy_curves_;
  std::vector<double> max_hinge_rad_;
  long violations_ = 0;

 private:
  std::size_t hinge_metric_;
  double tolerance_j_;
};

std::size_t hinge_metric_index(const core::EnvSpec& spec) {
  const auto it = std::find(spec.metric_names.begin(), spec.metric_names.end(), "hinge_angle_rad");
  if (it == spec.metric_names.end()) throw std::logic_error("door environment without hinge_angle_rad metric");
  return static_cast<std::size_t>(it - spec.metric_names.begin());
}

struct ConditionRun {
  DoorConditionSummary summary;
  RolloutResult rollout;
  std::vector<std::vector<double>> energy_curves;
};

ConditionRun run_condition(const Condition& condition, double initial_energy_j, std::uint64_t seed,
                           const DoorStudyOptions& options) {
  // Without the gate the level is irrelevant (ê is measured either way); any e0 above ε will do.
  const double e0 = condition.tank ? initial_energy_j : std::max(1.0, initial_energy_j);
  std::unique_ptr<core::Env> env = make_door_stack(condition.tank, e0, condition.field, options);
  std::unique_ptr<core::Policy> policy = make_policy(options.policy, env->spec(), seed);
  DoorStepSink sink(options.episodes, hinge_metric_index(env->spec()), options.passivity_tolerance_j);
  RolloutOptions rollout_options;
  rollout_options.episodes = options.episodes;
  rollout_options.seed = seed;
  rollout_options.policy_name = options.policy;
  rollout_options.step_sink = &sink;
  rollout_options.on_episode_done = [&condition](const EpisodeRecord& record, int total) {
    if ((record.episode + 1) % 25 == 0 || record.episode + 1 == total) {
      fmt::print("  {:<16} {:>4}/{} episodes\n", condition.name, record.episode + 1, total);
      std::fflush(stdout);
    }
  };
  ConditionRun run;
  run.rollout = run_rollout(*env, *policy, rollout_options);
  run.energy_curves = std::move(sink.energy_curves_);

  DoorConditionSummary& s = run.summary;
  s.name = condition.name;
  s.tank = condition.tank;
  s.field = condition.field;
  s.episodes = options.episodes;
  const RolloutSummary totals = summarize(run.rollout);
  s.mean_energy_spent_j = totals.mean_energy_spent_j;
  s.max_energy_spent_j = totals.task_energy_j;
  s.depletions = totals.depletions;
  s.max_passivity_residual_j = totals.max_passivity_residual_j;
  s.passivity_violations = sink.violations_;
  s.mean_return = totals.mean_return;
  double depletion_steps = 0.0, hinge_sum = 0.0;
  for (std::size_t i = 0; i < run.rollout.episodes.size(); ++i) {
    const EpisodeRecord& record = run.rollout.episodes[i];
    if (record.depleted) depletion_steps += record.depletion_step;
    hinge_sum += sink.max_hinge_rad_[i];
    if (sink.max_hinge_rad_[i] > envs::kDoorSuccessHingeRad) ++s.successes;
  }
  s.mean_depletion_step = s.depletions > 0 ? depletion_steps / s.depletions : -1.0;
  s.mean_max_hinge_rad = hinge_sum / options.episodes;
  return run;
}

}  // namespace

DoorStudyResult run_door_study(const DoorStudyOptions& options) {
  validate(options);
  const auto started = std::chrono::steady_clock::now();
  io::StagedOutputDir out(options.out_dir, options.overwrite);  // refuse a used DIR before any work
  double control_dt_s = 0.0;
  {
    // Fail fast on an unknown policy or force body, before minutes of rollouts.
    const std::unique_ptr<core::Env> probe = make_door_stack(true, 1.0, true, options);
    const auto& metrics = probe->spec().metric_names;
    if (std::find(metrics.begin(), metrics.end(), "hinge_angle_rad") == metrics.end()) {
      throw UserError(fmt::format("--env {}: not a Door task (the study needs its hinge_angle_rad metric)", options.env));
    }
    make_policy(options.policy, probe->spec(), options.seed);
    control_dt_s = probe->spec().control_dt_s;
    if (options.video) check_video(*options.video, *probe);
  }

  // 1. e* from nominal episodes without the gate, on seeds the evaluation does not use.
  fmt::print("e*: {} nominal episodes of {} without the tank\n", options.episodes, options.policy);
  const ConditionRun estimate = run_condition(kConditions[0], 1.0, options.seed + kEstimateSeedOffset, options);
  tank::TaskEnergyEstimator estimator;
  for (const EpisodeRecord& record : estimate.rollout.episodes) estimator.add_episode(record.energy_spent_j);
  DoorStudyResult result;
  result.control_dt_s = control_dt_s;
  result.task_energy_j = estimator.task_energy_j();
  if (!(result.task_energy_j > 0.0)) {
    throw UserError(fmt::format("policy '{}' spent no energy in {} nominal episodes: e* = 0 leaves nothing to "
                                "budget", options.policy, options.episodes));
  }
  result.initial_energy_j = tank::initial_energy_above(result.task_energy_j, options.margin);
  fmt::print("e* = {:.3f} J, tank e0 = {:.3f} J\n", result.task_energy_j, result.initial_energy_j);

  // 2. The four conditions on the same evaluation seeds.
  std::array<ConditionRun, 4> runs;
  for (std::size_t c = 0; c < kConditions.size(); ++c) {
    runs[c] = run_condition(kConditions[c], result.initial_energy_j, options.seed, options);
    result.conditions[c] = runs[c].summary;
  }
  const auto finished = std::chrono::steady_clock::now();
  result.wall_s = std::chrono::duration<double>(finished - started).count();

  // 3. Files, all in the staging directory until commit.
  DoorReportInput report{options, result, {}, {}, estimate.rollout};
  for (std::size_t c = 0; c < runs.size(); ++c) {
    report.rollouts[c] = &runs[c].rollout;
    report.energy_curves[c] = &runs[c].energy_curves;
  }
  write_door_report(out.staging(), report);
  if (options.video) film_field_conditions(options, result.initial_energy_j, out.staging());
  out.commit();
  return result;
}

}  // namespace etank::experiments
