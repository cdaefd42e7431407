#pragma once
// `etank reproduce pendulum --video`: φ∞ beside φ_e0 swinging the Pendulum up, one seed of a finished study,
// as DIR/figures/swing_up.mp4 (or .gif). Each panel is the agent's trained run as a policy on the first
// episode of the study's inference evaluation (eval/<agent>/seed_<s>/: the same seed, the tank off), so the
// clip shows the episodes whose numbers the study reports. Filmed after the study from rollouts of its own:
// the study's files are the same with and without it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "experiments/paired_video.hpp"

namespace etank::experiments {

struct StudyVideoOptions {
  std::string format = "mp4";              // mp4 or gif
  render::FrameSize panel_size{320, 240};  // each of the two panels
  std::optional<double> fps;               // the agent's 50 frames/s when unset
};

// The clip's path in a study directory.
std::filesystem::path study_video_path(const std::filesystem::path& study_dir, const StudyVideoOptions& options);

// Refuses, before hours of training, what would make the video fail at the end: the format, ffmpeg, OpenGL
// and the panel size against the Pendulum's offscreen buffer. Throws UserError naming the fix.
void check_study_video(const StudyVideoOptions& options);

// Films seed `seed` of the study in study_dir (its train/phi_inf and train/phi_e0 runs must exist); replaces
// an earlier clip. Returns what was written.
PairedVideoResult film_pendulum_study(const std::filesystem::path& study_dir, std::uint64_t seed,
                                      const StudyVideoOptions& options);

}  // namespace etank::experiments
