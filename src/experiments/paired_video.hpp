#pragma once
// Two rollouts on the same seed filmed side by side in one clip: the comparisons the paper makes in words
// (the unwrapped arm pumped by the force field beside the wrapped one going limp; φ∞ beside φ_e0 swinging
// up). Each panel is one episode of its own environment and policy, rendered as `etank evaluate --video`
// renders it (gauge, figures, force arrows), so the left half of a frame is the left rollout's frame.
//
// Memory: the left rollout is filmed first into an anonymous temporary file (a Door clip is 500 frames of
// 230 kB at 320x240), then the right rollout is filmed and each of its frames is joined with the left frame
// of the same index and encoded. A panel whose episode ends first holds its last frame.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "experiments/rollout_video.hpp"
#include "stack/registry.hpp"

namespace etank::experiments {

struct VideoPanel {
  stack::EnvConfig env;
  std::string policy;   // by name (experiments/policy_factory.hpp)
  VideoLabels labels;   // the panel's title line
};

struct PairedVideoOptions {
  std::filesystem::path file;              // .mp4 or .gif
  render::FrameSize panel_size{320, 240};  // each half; the clip is twice as wide
  std::optional<double> fps;               // the agent's rate when unset (the panels must share it)
  std::string camera;
  std::uint64_t seed = 0;                  // the episode seed of both panels (rollout seeding)
  bool overwrite = false;
};

struct PairedVideoResult {
  int frames = 0;
  double fps = 0.0;
};

// Films both panels and puts the clip in place (an encoder's temporary file renamed at the end: a failure
// leaves nothing). Throws UserError for an unknown policy, panels at different agent rates, and everything
// RolloutVideo refuses (extension, size, OpenGL, ffmpeg, an unwritable or taken destination).
PairedVideoResult film_side_by_side(const VideoPanel& left, const VideoPanel& right,
                                    const PairedVideoOptions& options);

}  // namespace etank::experiments
