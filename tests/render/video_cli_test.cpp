// `etank evaluate --video` end to end on the Pendulum: the clip decodes with the frames and duration asked,
// its gauge shows the tank's level before depletion and the DEPLETED mark after it, the same seed films the
// same bytes, and the results (episodes.csv, steps.csv, summary.json) are byte for byte those of the run
// without a video.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <regex>
#include <string>

#include "../cli/cli_runner.hpp"
#include "io/csv.hpp"
#include "render/frame_overlay.hpp"
#include "video_probe.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::run_etank;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

class VideoCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("etank_video_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  fs::path root_;
};

// Full torque from rest: the tank of e0 drains within the first second (the test reads when from the CSV).
const std::string kDrainingRun =
    "evaluate --env pendulum --policy constant:1 --episodes 2 --seed 11 --tank inference --tank-init 0.6 "
    "--log-steps ";
constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr double kFps = 10.0;

double column_value(const io::CsvTable& table, std::size_t row, const std::string& column) {
  return std::stod(table.rows.at(row).at(table.column(column)));
}

// Fraction of the gauge bar's middle row that is lit (fill colours are bright, the empty part is near black),
// and the mean colour over the bar.
struct GaugeReading {
  double lit_fraction = 0.0;
  double red = 0.0, green = 0.0;
};
GaugeReading read_gauge(const std::string& frame) {
  const render::PixelRect bar = render::gauge_geometry({kWidth, kHeight}).bar;
  GaugeReading reading;
  auto channel = [&](int x, int y, int c) {
    return static_cast<unsigned char>(frame[3 * (static_cast<std::size_t>(y) * kWidth + x) + c]) / 255.0;
  };
  const int row = bar.y + bar.height / 2;
  int lit = 0;
  for (int x = bar.x; x < bar.x + bar.width; ++x) lit += std::max(channel(x, row, 0), channel(x, row, 1)) > 0.45;
  reading.lit_fraction = static_cast<double>(lit) / bar.width;
  for (int y = bar.y; y < bar.y + bar.height; ++y) {
    for (int x = bar.x; x < bar.x + bar.width; ++x) {
      reading.red += channel(x, y, 0) / (bar.width * bar.height);
      reading.green += channel(x, y, 1) / (bar.width * bar.height);
    }
  }
  return reading;
}

TEST_F(VideoCli, APendulumClipShowsItsTankDrainingAndChangesNoResult) {
  const std::string video_flags = "--video-size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                                  " --video-fps " + std::to_string(kFps) + " --video ";
  const auto filmed = run_etank(kDrainingRun + "--out " + (root_ / "a").string() + " " + video_flags +
                                (root_ / "a.mp4").string());
  ASSERT_EQ(filmed.exit_code, 0) << filmed.output;
  const auto again = run_etank(kDrainingRun + "--out " + (root_ / "b").string() + " " + video_flags +
                               (root_ / "b.mp4").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const auto unfilmed = run_etank(kDrainingRun + "--out " + (root_ / "c").string());
  ASSERT_EQ(unfilmed.exit_code, 0) << unfilmed.output;

  // Rendering changes no result; the same seed films the same bytes.
  for (const char* file : {"episodes.csv", "steps.csv"})
    EXPECT_EQ(read(root_ / "a" / file), read(root_ / "c" / file)) << file;
  // summary.json records its own --out, the one argument the two runs do not share.
  const std::regex out_argument("\"out\": \"[^\"]*\"");
  EXPECT_EQ(std::regex_replace(read(root_ / "a" / "summary.json"), out_argument, "\"out\""),
            std::regex_replace(read(root_ / "c" / "summary.json"), out_argument, "\"out\""));
  EXPECT_EQ(read(root_ / "a.mp4"), read(root_ / "b.mp4"));

  // One episode filmed (the default) at kFps in simulated time: frame 0 is the reset, then one frame every
  // 1/kFps s up to the episode's end.
  const io::CsvTable episodes = io::read_csv((root_ / "a" / "episodes.csv").string());
  const int steps = static_cast<int>(column_value(episodes, 0, "steps"));
  const double control_dt_s = 0.02;
  const int expected_frames = static_cast<int>(std::floor(steps * control_dt_s * kFps + 1e-6)) + 1;
  const auto probe = testing_support::probe_video(root_ / "a.mp4");
  EXPECT_EQ(probe.width, kWidth);
  EXPECT_EQ(probe.height, kHeight);
  EXPECT_EQ(probe.frames, expected_frames);
  EXPECT_NEAR(probe.duration_s, expected_frames / kFps, 0.5 / kFps);

  // The gauge: before depletion lit to level / e0 (steps.csv's tank column at the frame's step), after it the
  // DEPLETED mark (red, nothing lit green).
  const int depletion_step = static_cast<int>(column_value(episodes, 0, "depletion_step"));
  const int steps_per_frame = static_cast<int>(std::lround(1.0 / (kFps * control_dt_s)));
  ASSERT_GT(depletion_step, 2 * steps_per_frame) << "the tank must last a few frames";
  ASSERT_LT(depletion_step, steps - 2 * steps_per_frame) << "and run dry within the episode";
  const auto frames = testing_support::decode_frames(root_ / "a.mp4", kWidth, kHeight);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(expected_frames));
  const io::CsvTable step_rows = io::read_csv((root_ / "a" / "steps.csv").string());
  const int before = depletion_step / steps_per_frame;  // frame i shows the state after step i·steps_per_frame − 1
  const int after = before + 2;
  const double level_fraction = column_value(step_rows, before * steps_per_frame - 1, "tank") / 0.6;
  ASSERT_GT(level_fraction, 0.0);
  const GaugeReading full = read_gauge(frames[0]);
  const GaugeReading draining = read_gauge(frames[before]);
  const GaugeReading depleted = read_gauge(frames[after]);
  const int bar_width = render::gauge_geometry({kWidth, kHeight}).bar.width;
  EXPECT_NEAR(full.lit_fraction, 1.0, 2.0 / bar_width);
  EXPECT_NEAR(draining.lit_fraction, level_fraction, 3.0 / bar_width);
  EXPECT_GT(full.green, full.red);            // full: green
  EXPECT_GT(depleted.red, 3.0 * depleted.green);  // depleted: the red mark
  EXPECT_LT(depleted.green, 0.5 * full.green);
}

}  // namespace
}  // namespace etank
