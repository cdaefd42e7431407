#pragma once
// A rollout watched: a StepSink that renders the first episodes of a MuJoCo environment into a video with
// the tank gauge and the step's figures drawn over every frame (render/). It only reads the environment, so
// the rollout's numbers are the same with and without it.
//
// Timing: frames are sampled in simulated time, frame i of an episode showing the state at the first
// agent step with t ≥ i / fps (frame 0 is the reset state), so the clip plays in real time at any rate; at
// the default rate (the agent's, 1 / control_dt) every step is one frame.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <optional>
#include <string>

#include "core/env.hpp"
#include "experiments/rollout.hpp"
#include "render/scene_renderer.hpp"
#include "render/video_encoder.hpp"
#include "sim/mujoco_env.hpp"

namespace etank::experiments {

struct VideoOptions {
  std::filesystem::path file;   // .mp4 or .gif
  int episodes = 1;             // the first N episodes are filmed, one after the other
  render::FrameSize size;
  std::optional<double> fps;    // frames per second of simulated time; the agent's rate when unset
  std::string camera;           // SceneOptions::camera
  bool overwrite = false;
};

// What the title line says: the policy and the tank mode.
struct VideoLabels {
  std::string policy;
  std::string tank_mode;
};

// The figures shown over a frame of `env` after a step (or at reset, info being the reset's).
render::FrameOverlay rollout_overlay(const sim::MujocoEnv& env, const VideoLabels& labels, int episode,
                                     int step, double t_s, const core::StepInfo& info);

// The frames of the first episodes of a rollout, handed to a callback as they are made (timing above). The
// building block of RolloutVideo and of the side-by-side clips (experiments/paired_video.hpp).
class RolloutFrames final : public StepSink {
 public:
  using FrameCallback = std::function<void(std::span<const std::uint8_t> rgb)>;
  // Throws UserError when env is not a MuJoCo environment, and SceneRenderer's refusals.
  RolloutFrames(core::Env& env, const VideoOptions& options, VideoLabels labels, FrameCallback on_frame);

  void on_reset(int episode, const core::ResetResult& reset) override;
  void on_step(const StepRecord& record) override;

  double fps() const { return fps_; }
  render::FrameSize size() const { return renderer_.size(); }
  const std::string& camera_name() const { return renderer_.camera_name(); }

 private:
  void film(int episode, int step, double t_s, const core::StepInfo& info);

  const sim::MujocoEnv& env_;
  int episodes_;
  VideoLabels labels_;
  double fps_;
  render::SceneRenderer renderer_;
  FrameCallback on_frame_;
  int episode_frames_ = 0;  // frames of the current episode so far
};

class RolloutVideo final : public StepSink {
 public:
  // Checks and starts everything before the first frame (see SceneRenderer and VideoEncoder for the
  // refusals); throws UserError when env is not a MuJoCo environment.
  RolloutVideo(core::Env& env, const VideoOptions& options, VideoLabels labels);

  void on_reset(int episode, const core::ResetResult& reset) override { frames_.on_reset(episode, reset); }
  void on_step(const StepRecord& record) override { frames_.on_step(record); }

  void close() { encoder_.close(); }    // after the rollout: ffmpeg finishes (can fail)
  void commit() { encoder_.commit(); }  // then the file is put in place with the results
  int frames() const { return encoder_.frames_written(); }
  double fps() const { return frames_.fps(); }
  const std::string& camera_name() const { return frames_.camera_name(); }

 private:
  // The renderer first, as before the encoder: the environment, the extension and OpenGL are checked before
  // ffmpeg is started. The frames' callback writes into encoder_, which exists by the first frame.
  RolloutFrames frames_;
  render::VideoEncoder encoder_;
};

}  // namespace etank::experiments
