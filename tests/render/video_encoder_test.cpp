// The ffmpeg encoder: files decode with the frames and duration asked, the picture is the right way up, and
// a video appears whole or not at all (refusals and abandoned encodings leave the directory as it was).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/error.hpp"
#include "render/video_encoder.hpp"
#include "video_probe.hpp"

namespace etank::render {
namespace {
namespace fs = std::filesystem;
using testing_support::decode_frames;
using testing_support::probe_video;

fs::path fresh_directory(const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("etank-video-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(path);
  fs::create_directories(path);
  return path;
}

// Top half white, bottom half black, with a grey square that moves right frame by frame.
std::vector<std::uint8_t> test_frame(FrameSize size, int index) {
  std::vector<std::uint8_t> rgb(3 * static_cast<std::size_t>(size.width) * size.height);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const bool square = y >= size.height / 4 && y < size.height / 2 && x >= 4 * index && x < 4 * index + 16;
      const std::uint8_t value = square ? 128 : (y < size.height / 2 ? 255 : 0);
      for (int c = 0; c < 3; ++c) rgb[3 * (static_cast<std::size_t>(y) * size.width + x) + c] = value;
    }
  }
  return rgb;
}

void encode(const fs::path& file, FrameSize size, double fps, int frames) {
  VideoEncoder encoder(file, VideoSettings{size, fps, false});
  for (int i = 0; i < frames; ++i) encoder.write_frame(test_frame(size, i));
  encoder.commit();
}

std::vector<std::string> entries(const fs::path& directory) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename().string());
  return names;
}

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const UserError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(VideoEncoder, Mp4HasTheFramesAndDurationAskedAndIsTheRightWayUp) {
  const fs::path dir = fresh_directory("mp4");
  const FrameSize size{96, 64};
  const int frames = 20;
  const double fps = 10.0;
  encode(dir / "clip.mp4", size, fps, frames);
  const auto probe = probe_video(dir / "clip.mp4");
  EXPECT_EQ(probe.frames, frames);
  EXPECT_NEAR(probe.duration_s, frames / fps, 0.5 / fps);
  EXPECT_EQ(probe.width, size.width);
  EXPECT_EQ(probe.height, size.height);
  const auto decoded = decode_frames(dir / "clip.mp4", size.width, size.height);
  ASSERT_EQ(decoded.size(), static_cast<std::size_t>(frames));
  const auto brightness = [&](const std::string& frame, int x, int y) {
    return static_cast<unsigned char>(frame[3 * (static_cast<std::size_t>(y) * size.width + x)]);
  };
  EXPECT_GT(brightness(decoded[0], size.width - 4, 4), 200);                // top: white
  EXPECT_LT(brightness(decoded[0], size.width - 4, size.height - 4), 55);   // bottom: black
  EXPECT_EQ(entries(dir), std::vector<std::string>{"clip.mp4"});           // no temporary file left
}

TEST(VideoEncoder, GifHasTheFramesAndDurationAsked) {
  const fs::path dir = fresh_directory("gif");
  const int frames = 12;
  const double fps = 25.0;
  encode(dir / "clip.GIF", FrameSize{81, 60}, fps, frames);
  const auto probe = probe_video(dir / "clip.GIF");
  EXPECT_EQ(probe.frames, frames);
  EXPECT_NEAR(probe.duration_s, frames / fps, 0.5 / fps);
}

TEST(VideoEncoder, AnAbandonedVideoLeavesNothing) {
  const fs::path dir = fresh_directory("abandoned");
  {
    VideoEncoder encoder(dir / "clip.mp4", VideoSettings{FrameSize{64, 48}, 10.0, false});
    for (int i = 0; i < 3; ++i) encoder.write_frame(test_frame(FrameSize{64, 48}, i));
  }
  EXPECT_TRUE(entries(dir).empty());
}

TEST(VideoEncoder, AnExistingFileIsReplacedOnlyWhenAskedAndOnlyWhenDone) {
  const fs::path dir = fresh_directory("existing");
  std::ofstream(dir / "clip.mp4") << "mine";
  const std::string refused = error_of([&] { VideoEncoder(dir / "clip.mp4", VideoSettings{}); });
  EXPECT_NE(refused.find("already exists"), std::string::npos) << refused;
  {
    VideoEncoder encoder(dir / "clip.mp4", VideoSettings{FrameSize{64, 48}, 10.0, true});
    encoder.write_frame(test_frame(FrameSize{64, 48}, 0));
  }  // abandoned: the old file stays
  EXPECT_EQ(fs::file_size(dir / "clip.mp4"), 4u);
  VideoEncoder encoder(dir / "clip.mp4", VideoSettings{FrameSize{64, 48}, 10.0, true});
  encoder.write_frame(test_frame(FrameSize{64, 48}, 0));
  encoder.commit();
  EXPECT_EQ(probe_video(dir / "clip.mp4").frames, 1);
}

TEST(VideoEncoder, RefusalsNameTheProblemAndTouchNothing) {
  const fs::path dir = fresh_directory("refusals");
  struct Case {
    fs::path file;
    VideoSettings settings;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {dir / "clip.avi", {}, "unknown extension '.avi', use .mp4 (H.264) or .gif"},
      {dir / "clip", {}, "unknown extension ''"},
      {dir / "missing" / "clip.mp4", {}, "does not exist"},
      {dir / "clip.mp4", VideoSettings{FrameSize{65, 48}, 10.0, false}, "even width and height"},
      {dir / "clip.mp4", VideoSettings{FrameSize{64, 48}, 0.0, false}, "frame rate 0"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of([&] { VideoEncoder(c.file, c.settings); });
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.file << ": " << message;
  }
  fs::create_directory(dir / "taken.mp4");
  EXPECT_NE(error_of([&] { VideoEncoder(dir / "taken.mp4", VideoSettings{}); }).find("is a directory"),
            std::string::npos);
  fs::remove(dir / "taken.mp4");
  EXPECT_TRUE(entries(dir).empty());
}

TEST(VideoEncoder, WithoutFfmpegOnPathSaysHowToInstallIt) {
  const fs::path dir = fresh_directory("no-ffmpeg");
  const std::string saved = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  ::setenv("PATH", dir.c_str(), 1);
  const std::string message = error_of([&] { VideoEncoder(dir / "clip.mp4", VideoSettings{}); });
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_NE(message.find("ffmpeg is not on PATH"), std::string::npos) << message;
  EXPECT_NE(message.find("apt-get install ffmpeg"), std::string::npos) << message;
  EXPECT_TRUE(entries(dir).empty());
}

}  // namespace
}  // namespace etank::render
