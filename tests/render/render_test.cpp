// The renderer on the real Pendulum model: frames show the model, the same state gives the same bytes,
// rendering leaves the simulation's data untouched, the gauge shows level / e0 as promised and a DEPLETED
// mark once empty, forces are drawn while they act, and impossible sizes or cameras are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "io/error.hpp"
#include "render/scene_renderer.hpp"
#include "sim/mujoco_env.hpp"
#include "stack/registry.hpp"

namespace etank::render {
namespace {

using Frame = std::vector<std::uint8_t>;

struct Pendulum {
  std::unique_ptr<core::Env> env = stack::make_env(stack::EnvConfig{});
  sim::MujocoEnv& mujoco = dynamic_cast<sim::MujocoEnv&>(env->unwrapped());
};

Frame render_once(SceneRenderer& renderer, const mjData& data, const FrameOverlay& overlay = {}) {
  const auto frame = renderer.render(data, overlay);
  return Frame(frame.begin(), frame.end());
}

Rgb pixel(const Frame& frame, FrameSize size, int x, int y) {
  const std::size_t at = 3 * (static_cast<std::size_t>(y) * size.width + x);
  return {frame[at] / 255.0f, frame[at + 1] / 255.0f, frame[at + 2] / 255.0f};
}

bool near(const Rgb& a, const Rgb& b, float tolerance = 3.0f / 255.0f) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(a[i] - b[i]) > tolerance) return false;
  return true;
}

int differing_pixels(const Frame& a, const Frame& b) {
  int count = 0;
  for (std::size_t i = 0; i + 2 < a.size(); i += 3) count += std::memcmp(&a[i], &b[i], 3) != 0;
  return count;
}

TEST(SceneRenderer, FramesShowTheModelAndFollowItsState) {
  Pendulum p;
  p.env->reset(3);
  SceneRenderer renderer(p.mujoco.model(), SceneOptions{});
  EXPECT_EQ(renderer.camera_name(), "side");  // the model's first camera is the default
  const Frame hanging = render_once(renderer, p.mujoco.data());
  const std::vector<double> push(p.env->spec().action_size, 1.0);
  for (int k = 0; k < 25; ++k) p.env->step(push);
  const Frame swung = render_once(renderer, p.mujoco.data());
  // Not blank: the rod stands out from the sky behind it, and it moved.
  const Frame sky(hanging.size(), 0);
  EXPECT_GT(differing_pixels(hanging, sky), 1000);
  EXPECT_GT(differing_pixels(hanging, swung), 200);
}

TEST(SceneRenderer, TheSameStateGivesTheSameBytesInAnyRenderer) {
  Pendulum p;
  p.env->reset(5);
  FrameOverlay overlay;
  overlay.title = "policy zero, tank inference";
  overlay.lines = {{"spent", "0.1 J"}};
  overlay.gauge = TankGauge{0.4, 1.0, false};
  SceneRenderer first(p.mujoco.model(), SceneOptions{});
  SceneRenderer second(p.mujoco.model(), SceneOptions{});
  const Frame a = render_once(first, p.mujoco.data(), overlay);
  EXPECT_EQ(a, render_once(first, p.mujoco.data(), overlay));
  EXPECT_EQ(a, render_once(second, p.mujoco.data(), overlay));
}

TEST(SceneRenderer, RenderingLeavesTheSimulationsDataUntouched) {
  Pendulum p;
  p.env->reset(7);
  const double force[3] = {0.0, 0.0, 2.0}, torque[3] = {0.0, 0.0, 0.0};
  p.mujoco.set_external_wrench(p.mujoco.body_id("rod"), force, torque);
  const mjData& data = p.mujoco.data();
  const std::vector<unsigned char> before(static_cast<const unsigned char*>(data.buffer),
                                          static_cast<const unsigned char*>(data.buffer) + data.nbuffer);
  SceneRenderer renderer(p.mujoco.model(), SceneOptions{});
  render_once(renderer, data);
  EXPECT_EQ(std::memcmp(before.data(), data.buffer, before.size()), 0);
}

TEST(SceneRenderer, TheGaugeFillsToTheLevelAndShowsDepletion) {
  Pendulum p;
  p.env->reset(1);
  SceneRenderer renderer(p.mujoco.model(), SceneOptions{});
  const FrameSize size = renderer.size();
  const PixelRect bar = gauge_geometry(size).bar;
  const int row = bar.y + bar.height / 2;
  FrameOverlay overlay;
  overlay.gauge = TankGauge{0.3, 0.4, false};  // 75 % left
  const Frame three_quarters = render_once(renderer, p.mujoco.data(), overlay);
  const int filled_to = bar.x + static_cast<int>(0.75 * bar.width + 0.5);
  const Rgb fill = gauge_fill_colour(0.75);
  for (int x = bar.x + 1; x < filled_to - 1; ++x)
    ASSERT_TRUE(near(pixel(three_quarters, size, x, row), fill)) << "x = " << x;
  for (int x = filled_to + 1; x < bar.x + bar.width - 1; ++x)
    ASSERT_TRUE(near(pixel(three_quarters, size, x, row), kGaugeEmptyColour)) << "x = " << x;

  // Draining turns the fill from green (more green than red at 75 %) to red (at 12.5 %).
  const Rgb full_pixel = pixel(three_quarters, size, bar.x + 2, row);
  EXPECT_GT(full_pixel[1], full_pixel[0]);
  overlay.gauge = TankGauge{0.05, 0.4, false};
  const Rgb low_pixel = pixel(render_once(renderer, p.mujoco.data(), overlay), size, bar.x + 2, row);
  EXPECT_GT(low_pixel[0], low_pixel[1]);

  // Depleted: no pixel of the bar has a fill colour of any level; most are the DEPLETED mark's (with its text).
  overlay.gauge = TankGauge{-0.01, 0.4, true};
  const Frame depleted = render_once(renderer, p.mujoco.data(), overlay);
  int marked = 0, total = 0;
  for (int y = bar.y; y < bar.y + bar.height; ++y) {
    for (int x = bar.x; x < bar.x + bar.width; ++x, ++total) {
      const Rgb c = pixel(depleted, size, x, y);
      marked += near(c, kGaugeDepletedColour);
      for (int percent = 0; percent <= 100; ++percent)
        ASSERT_FALSE(near(c, gauge_fill_colour(percent / 100.0))) << "a fill colour at " << x << "," << y;
    }
  }
  EXPECT_GT(marked, total * 6 / 10);
}

TEST(SceneRenderer, AnExternalForceIsDrawnWhileItActs) {
  Pendulum p;
  p.env->reset(2);
  SceneRenderer renderer(p.mujoco.model(), SceneOptions{});
  const Frame without = render_once(renderer, p.mujoco.data());
  const double force[3] = {0.0, 3.0, 0.0}, torque[3] = {0.0, 0.0, 0.0};
  p.mujoco.set_external_wrench(p.mujoco.body_id("rod"), force, torque);
  const Frame with = render_once(renderer, p.mujoco.data());
  EXPECT_GT(differing_pixels(without, with), 300);
  p.mujoco.clear_external_wrenches();
  EXPECT_EQ(render_once(renderer, p.mujoco.data()), without);
}

TEST(SceneRenderer, RefusesASizeAboveTheOffscreenBufferAndUnknownCameras) {
  Pendulum p;
  SceneOptions too_big;
  too_big.size = {1280, 720};
  try {
    SceneRenderer renderer(p.mujoco.model(), too_big);
    FAIL() << "1280x720 accepted";
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find("offscreen buffer 640x480"), std::string::npos) << error.what();
  }
  SceneOptions unknown;
  unknown.camera = "top";
  try {
    SceneRenderer renderer(p.mujoco.model(), unknown);
    FAIL() << "camera 'top' accepted";
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find("side, free"), std::string::npos) << error.what();
  }
  SceneOptions free_camera;
  free_camera.camera = "free";
  EXPECT_EQ(SceneRenderer(p.mujoco.model(), free_camera).camera_name(), "free");
}

TEST(FrameSize, ParsesWidthByHeightAndRefusesTheRest) {
  const FrameSize size = parse_frame_size("320x240", "--video-size");
  EXPECT_EQ(size.width, 320);
  EXPECT_EQ(size.height, 240);
  for (const char* bad : {"320", "x240", "320x", "0x240", "-320x240", "320x240x2", "axb", "320 x 240"})
    EXPECT_THROW(parse_frame_size(bad, "--video-size"), UserError) << bad;
}

}  // namespace
}  // namespace etank::render
