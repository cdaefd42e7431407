#pragma once
// Frames to a video file through the `ffmpeg` program: raw RGB24 frames are streamed to its standard input
// and it writes H.264 in MP4 (libx264, one thread) or a GIF with a palette made from the clip itself. The
// file appears whole or not at all: ffmpeg writes a hidden sibling temporary file that close() syncs and
// renames over the destination (commit()); a failure or an uncommitted encoder removes it.
#include <sys/types.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>

#include "render/frame_overlay.hpp"

namespace etank::render {

enum class VideoFormat { mp4, gif };

// From the extension (.mp4 or .gif, any case); throws UserError naming the path and the accepted extensions.
VideoFormat video_format_of(const std::filesystem::path& path);

// The ffmpeg program found on PATH; throws UserError saying how to install it when there is none.
std::filesystem::path find_ffmpeg();

struct VideoSettings {
  FrameSize size;
  double fps = 50.0;
  bool overwrite = false;  // replace an existing file (at commit(), so a failure keeps the old one)
};

class VideoEncoder {
 public:
  // Checks everything before a frame is made: the format, ffmpeg, the size (MP4 needs even sides), the frame
  // rate, that the destination's directory exists and is writable and that the destination is free (or may be
  // overwritten); then starts ffmpeg. Throws UserError naming the problem and the fix.
  VideoEncoder(std::filesystem::path destination, const VideoSettings& settings);
  ~VideoEncoder();  // an uncommitted video is discarded: ffmpeg is stopped and its temporary file removed
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame, rows top-down, 3 bytes per pixel (size.width · size.height · 3 bytes). Throws UserError quoting
  // ffmpeg when it has stopped.
  void write_frame(std::span<const std::uint8_t> rgb);
  // Ends the input and waits for ffmpeg: the part that can fail (throws UserError quoting ffmpeg's error).
  void close();
  // Puts the finished file in place (closing first if needed): a rename, to be done with the results it
  // belongs to.
  void commit();

  int frames_written() const { return frames_written_; }
  const std::filesystem::path& destination() const { return destination_; }

 private:
  void start_ffmpeg(const std::filesystem::path& ffmpeg);
  int wait_for_ffmpeg();
  std::string ffmpeg_error_text();
  void discard();

  std::filesystem::path destination_;
  std::filesystem::path temp_path_;
  VideoSettings settings_;
  VideoFormat format_;
  pid_t ffmpeg_pid_ = -1;
  int frame_socket_ = -1;          // ffmpeg's standard input
  std::FILE* ffmpeg_log_ = nullptr;  // its standard error, an anonymous temporary file
  int frames_written_ = 0;
  bool closed_ = false;
  bool committed_ = false;
};

}  // namespace etank::render
