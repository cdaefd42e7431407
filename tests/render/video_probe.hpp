#pragma once
// Reads a video back the way a viewer would: ffprobe's frame count and duration, and every frame decoded by
// ffmpeg to RGB24 (rows top-down).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace etank::testing_support {

struct VideoProbe {
  int frames = -1;
  double duration_s = -1.0;
  int width = -1;
  int height = -1;
};

inline std::string read_all(std::FILE* pipe) {
  std::string bytes;
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) bytes.append(buffer, n);
  return bytes;
}

inline VideoProbe probe_video(const std::filesystem::path& video) {
  const std::string command = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=nb_read_frames,width,height:format=duration -of default=noprint_wrappers=1 '" +
                              video.string() + "'";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  VideoProbe probe;
  if (pipe == nullptr) return probe;
  const std::string text = read_all(pipe);
  ::pclose(pipe);
  auto value = [&](const std::string& key) -> std::string {
    const std::size_t at = text.find(key + "=");
    if (at == std::string::npos) return "";
    const std::size_t end = text.find('\n', at);
    return text.substr(at + key.size() + 1, end - at - key.size() - 1);
  };
  try {
    probe.frames = std::stoi(value("nb_read_frames"));
    probe.duration_s = std::stod(value("duration"));
    probe.width = std::stoi(value("width"));
    probe.height = std::stoi(value("height"));
  } catch (const std::exception&) {
  }
  return probe;
}

// Every frame, each width·height·3 bytes.
inline std::vector<std::string> decode_frames(const std::filesystem::path& video, int width, int height) {
  const std::string command = "ffmpeg -v error -nostdin -i '" + video.string() + "' -f rawvideo -pix_fmt rgb24 -";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  std::vector<std::string> frames;
  if (pipe == nullptr) return frames;
  const std::string bytes = read_all(pipe);
  ::pclose(pipe);
  const std::size_t frame_bytes = 3 * static_cast<std::size_t>(width) * height;
  for (std::size_t at = 0; at + frame_bytes <= bytes.size(); at += frame_bytes)
    frames.push_back(bytes.substr(at, frame_bytes));
  return frames;
}

}  // namespace etank::testing_support
