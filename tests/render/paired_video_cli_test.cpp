// Side-by-side clips end to end (issue 16): `etank film`, `etank reproduce door --video` and
// `etank reproduce pendulum --video`. Each clip decodes with twice the panel width and the frames asked; each
// half shows its own rollout (read back from the tank gauge of its panel); a study's result files are byte
// for byte those of the same study without a video; bad requests are one-line errors that leave nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../cli/cli_runner.hpp"
#include "render/frame_overlay.hpp"
#include "video_probe.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::run_etank;

constexpr int kPanelWidth = 160;
constexpr int kPanelHeight = 120;
constexpr double kFps = 5.0;
const std::string kPanelFlags = "--video-size 160x120 --video-fps 5 ";
// Both tasks run 500 agent steps of 0.02 s: frame 0 is the reset, then one frame every 1/kFps s.
constexpr int kEpisodeFrames = 10 * 5 + 1;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

class PairedVideoCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("etank_paired_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }
  fs::path root_;
};

// Mean red and green over a panel's gauge bar (panel 0 left, 1 right) of a decoded side-by-side frame.
struct Colour {
  double red = 0.0, green = 0.0;
};
Colour gauge_colour(const std::string& frame, int panel) {
  const render::PixelRect bar = render::gauge_geometry({kPanelWidth, kPanelHeight}).bar;
  const int width = 2 * kPanelWidth;
  Colour colour;
  for (int y = bar.y; y < bar.y + bar.height; ++y) {
    for (int x = bar.x; x < bar.x + bar.width; ++x) {
      const std::size_t at = 3 * (static_cast<std::size_t>(y) * width + panel * kPanelWidth + x);
      colour.red += static_cast<unsigned char>(frame[at]) / 255.0 / (bar.width * bar.height);
      colour.green += static_cast<unsigned char>(frame[at + 1]) / 255.0 / (bar.width * bar.height);
    }
  }
  return colour;
}

void expect_side_by_side(const fs::path& clip, int frames) {
  const auto probe = testing_support::probe_video(clip);
  EXPECT_EQ(probe.width, 2 * kPanelWidth) << clip;
  EXPECT_EQ(probe.height, kPanelHeight) << clip;
  EXPECT_EQ(probe.frames, frames) << clip;
  EXPECT_NEAR(probe.duration_s, frames / kFps, 0.5 / kFps) << clip;
}

TEST_F(PairedVideoCli, FilmShowsEachPolicyInItsOwnHalf) {
  // Left: full torque, the tank of 0.6 J runs dry within the first second. Right: zero torque, it stays full.
  const fs::path clip = root_ / "pair.mp4";
  const auto filmed = run_etank("film --env pendulum --tank inference --tank-init 0.6 --policy constant:1 "
                                "--policy zero --seed 11 " + kPanelFlags + "--video " + clip.string());
  ASSERT_EQ(filmed.exit_code, 0) << filmed.output;
  expect_side_by_side(clip, kEpisodeFrames);
  const auto frames = testing_support::decode_frames(clip, 2 * kPanelWidth, kPanelHeight);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kEpisodeFrames));
  const Colour left_start = gauge_colour(frames.front(), 0), left_end = gauge_colour(frames.back(), 0);
  const Colour right_end = gauge_colour(frames.back(), 1);
  EXPECT_GT(left_start.green, left_start.red) << "both start full: green";
  EXPECT_GT(left_end.red, 3.0 * left_end.green) << "the left tank ran dry: the DEPLETED mark";
  EXPECT_GT(right_end.green, right_end.red) << "the right tank is still full";
  // The same seed films the same clip.
  const fs::path again = root_ / "again.mp4";
  ASSERT_EQ(run_etank("film --env pendulum --tank inference --tank-init 0.6 --policy constant:1 --policy zero "
                      "--seed 11 " + kPanelFlags + "--video " + again.string()).exit_code, 0);
  EXPECT_EQ(read(clip), read(again));
}

TEST_F(PairedVideoCli, DoorStudyVideoChangesNoResultAndShowsTheWrappedArmsTankEmpty) {
  const std::string study = "reproduce door --episodes 2 --seed 3 --out ";
  const auto filmed = run_etank(study + (root_ / "a").string() + " --video " + kPanelFlags);
  ASSERT_EQ(filmed.exit_code, 0) << filmed.output;
  const auto unfilmed = run_etank(study + (root_ / "b").string());
  ASSERT_EQ(unfilmed.exit_code, 0) << unfilmed.output;
  for (const char* file : {"energy_curves.csv", "phi_inf/episodes.csv", "phi_estar/episodes.csv",
                           "phi_inf_field/episodes.csv", "phi_estar_field/episodes.csv"}) {
    ASSERT_TRUE(fs::exists(root_ / "a" / file)) << file;
    EXPECT_EQ(read(root_ / "a" / file), read(root_ / "b" / file)) << file;
  }
  EXPECT_FALSE(fs::exists(root_ / "b" / "door_field.mp4"));
  const fs::path clip = root_ / "a" / "door_field.mp4";
  expect_side_by_side(clip, kEpisodeFrames);
  // φ∞|e*,δ (right) depletes in every perturbed episode (the study's design): its gauge ends red. φ∞|∞,δ
  // (left) has no tank gate and so no gauge: its bar region is the scene, not the DEPLETED mark.
  const auto frames = testing_support::decode_frames(clip, 2 * kPanelWidth, kPanelHeight);
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(kEpisodeFrames));
  const Colour right_start = gauge_colour(frames.front(), 1), right_end = gauge_colour(frames.back(), 1);
  EXPECT_GT(right_start.green, right_start.red);
  EXPECT_GT(right_end.red, 3.0 * right_end.green);
  const Colour left_end = gauge_colour(frames.back(), 0);
  EXPECT_LT(left_end.red, 3.0 * left_end.green) << "no DEPLETED mark without a tank gate";
}

TEST_F(PairedVideoCli, PendulumStudyVideoShowsBothAgents) {
  const fs::path out = root_ / "study";
  const auto result = run_etank("reproduce pendulum --profile smoke --jobs 2 --out " + out.string() +
                                " --video --video-size 160x120");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // At the agent's 50 frames/s: 501 frames of 10 s.
  const auto probe = testing_support::probe_video(out / "figures" / "swing_up.mp4");
  EXPECT_EQ(probe.width, 2 * kPanelWidth);
  EXPECT_EQ(probe.height, kPanelHeight);
  EXPECT_EQ(probe.frames, 501);
}

TEST_F(PairedVideoCli, BadRequestsAreOneLineErrorsThatLeaveNothing) {
  struct Case {
    std::string arguments;
    std::string says;
  };
  const fs::path clip = root_ / "clip.mp4";
  const Case cases[] = {
      {"film --env pendulum --policy zero --video " + clip.string(), "--policy given 1 time"},
      {"film --env pendulum --policy zero --policy nonsense:1 --video " + clip.string(), "nonsense"},
      {"film --env pendulum --policy zero --policy zero --video " + (root_ / "clip.avi").string(), ".avi"},
      {"film --env pendulum --policy zero --policy zero --video-size 4000x3000 --video " + clip.string(), "4000"},
      {"reproduce door --episodes 1 --out " + (root_ / "door").string() + " --video --video-format avi", "avi"},
      {"reproduce door --episodes 1 --out " + (root_ / "door").string() + " --video-format gif", "--video"},
      {"reproduce door --episodes 1 --out " + (root_ / "door").string() + " --video --video-size 4000x3000", "4000"},
  };
  for (const Case& c : cases) {
    const auto result = run_etank(c.arguments);
    EXPECT_EQ(result.exit_code, 2) << c.arguments << "\n" << result.output;
    EXPECT_NE(result.output.find(c.says), std::string::npos) << c.arguments << "\n" << result.output;
    EXPECT_LE(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
  }
  EXPECT_TRUE(fs::is_empty(root_)) << "nothing written";
}

}  // namespace
}  // namespace etank
