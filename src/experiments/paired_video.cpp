#include "experiments/paired_video.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "experiments/policy_factory.hpp"
#include "io/error.hpp"

namespace etank::experiments {
namespace {

// Raw RGB frames of one size in an anonymous temporary file (removed by the system when closed).
class FrameSpool {
 public:
  explicit FrameSpool(std::size_t frame_bytes) : frame_bytes_(frame_bytes), file_(std::tmpfile()) {
    if (file_ == nullptr) throw UserError(fmt::format("video: cannot create a temporary file: {}", std::strerror(errno)));
  }
  ~FrameSpool() { std::fclose(file_); }
  FrameSpool(const FrameSpool&) = delete;
  FrameSpool& operator=(const FrameSpool&) = delete;

  void append(std::span<const std::uint8_t> rgb) {
    if (std::fwrite(rgb.data(), 1, rgb.size(), file_) != rgb.size()) {
      throw UserError(fmt::format("video: cannot spool a frame to a temporary file ({}): free disk space in {}",
                                  std::strerror(errno), std::filesystem::temp_directory_path().string()));
    }
    ++frames_;
  }
  // Switches from writing to reading from the first frame.
  void rewind() {
    if (std::fflush(file_) != 0 || std::fseek(file_, 0, SEEK_SET) != 0)
      throw UserError(fmt::format("video: cannot read back the spooled frames: {}", std::strerror(errno)));
  }
  // The next frame into `rgb`; false (rgb untouched) once all have been read.
  bool next(std::vector<std::uint8_t>& rgb) {
    if (read_ == frames_) return false;
    rgb.resize(frame_bytes_);
    if (std::fread(rgb.data(), 1, frame_bytes_, file_) != frame_bytes_)
      throw UserError("video: a spooled frame could not be read back");
    ++read_;
    return true;
  }
  int frames() const { return frames_; }

 private:
  std::size_t frame_bytes_;
  std::FILE* file_;
  int frames_ = 0;
  int read_ = 0;
};

// Row by row: the left panel's row, then the right one's.
void join_side_by_side(std::span<const std::uint8_t> left, std::span<const std::uint8_t> right,
                       render::FrameSize panel, std::vector<std::uint8_t>& joined) {
  const auto row_bytes = static_cast<std::size_t>(panel.width) * 3;
  joined.resize(row_bytes * 2 * static_cast<std::size_t>(panel.height));
  for (std::size_t y = 0; y < static_cast<std::size_t>(panel.height); ++y) {
    std::copy_n(left.data() + y * row_bytes, row_bytes, joined.data() + 2 * y * row_bytes);
    std::copy_n(right.data() + y * row_bytes, row_bytes, joined.data() + (2 * y + 1) * row_bytes);
  }
}

struct PanelRun {
  std::unique_ptr<core::Env> env;
  std::unique_ptr<core::Policy> policy;
};

PanelRun make_panel(const VideoPanel& panel, std::uint64_t seed) {
  PanelRun run;
  run.env = stack::make_env(panel.env);
  run.policy = make_policy(panel.policy, run.env->spec(), seed);
  return run;
}

VideoOptions panel_video(const PairedVideoOptions& options) {
  VideoOptions video;
  video.file = options.file;
  video.size = options.panel_size;
  video.fps = options.fps;
  video.camera = options.camera;
  return video;
}

void film(PanelRun& run, const VideoPanel& panel, RolloutFrames& frames, std::uint64_t seed) {
  RolloutOptions rollout;
  rollout.episodes = 1;
  rollout.seed = seed;
  rollout.policy_name = panel.policy;
  rollout.step_sink = &frames;
  run_rollout(*run.env, *run.policy, rollout);
}

}  // namespace

PairedVideoResult film_side_by_side(const VideoPanel& left, const VideoPanel& right,
                                    const PairedVideoOptions& options) {
  // Everything is made and checked before the first frame: both environments and policies, both renderers,
  // then the encoder (which checks ffmpeg and the destination).
  PanelRun left_run = make_panel(left, options.seed);
  PanelRun right_run = make_panel(right, options.seed);
  const VideoOptions video = panel_video(options);
  const render::FrameSize panel = options.panel_size;
  const std::size_t frame_bytes = static_cast<std::size_t>(panel.width) * static_cast<std::size_t>(panel.height) * 3;

  FrameSpool spool(frame_bytes);
  RolloutFrames left_frames(*left_run.env, video, left.labels, [&spool](std::span<const std::uint8_t> rgb) { spool.append(rgb); });
  std::vector<std::uint8_t> left_frame, right_last, joined;
  render::VideoEncoder* encoder = nullptr;  // set once made; the right panel's callback encodes
  RolloutFrames right_frames(*right_run.env, video, right.labels, [&](std::span<const std::uint8_t> rgb) {
    spool.next(left_frame);  // the left panel holds its last frame once its episode is over
    right_last.assign(rgb.begin(), rgb.end());
    join_side_by_side(left_frame, right_last, panel, joined);
    encoder->write_frame(joined);
  });
  if (left_frames.fps() != right_frames.fps()) {
    throw UserError(fmt::format("video: the panels run at different rates ({} and {} frames/s): give --video-fps",
                                left_frames.fps(), right_frames.fps()));
  }
  render::VideoEncoder clip(options.file, render::VideoSettings{{2 * panel.width, panel.height}, left_frames.fps(),
                                                                options.overwrite});
  encoder = &clip;

  film(left_run, left, left_frames, options.seed);
  spool.rewind();
  film(right_run, right, right_frames, options.seed);
  while (spool.next(left_frame)) {  // the right panel's episode ended first: it holds its last frame
    join_side_by_side(left_frame, right_last, panel, joined);
    clip.write_frame(joined);
  }
  clip.commit();
  return {clip.frames_written(), left_frames.fps()};
}

}  // namespace etank::experiments
