#pragma once
// Draws a MuJoCo model's state offscreen into RGB frames: the scene from a camera, every external force
// (xfrc_applied, the force fields) as an arrow on its body while it acts, and a FrameOverlay on top.
//
// Rendering only reads the simulation: the model and each state are copied before MuJoCo's visualiser sees
// them (mjv_updateScene takes a writable mjData), so a run with frames gives the same numbers as one without.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "render/frame_overlay.hpp"
#include "render/gl_context.hpp"
#include "sim/model.hpp"

namespace etank::render {

struct SceneOptions {
  FrameSize size;
  // A camera of the model by name; empty: the model's first camera, or MuJoCo's free camera (framing the
  // model from <visual><global azimuth elevation>) when it has none. "free" always names the free camera.
  std::string camera;
  bool force_arrows = true;
  // Shadows and reflections cost ~3x the frame time on the CPU (shared/reference/rendering.md).
  bool shadows = false;
};

inline constexpr std::string_view kFreeCamera = "free";

class SceneRenderer {
 public:
  // Each renderer has an OpenGL context of its own: MuJoCo's GL resources of two renderers sharing one context
  // interfere (the first renderer's sky disappeared once a second was made). Throws UserError when the size
  // exceeds the model's offscreen buffer (<visual><global offwidth offheight>), the camera does not exist
  // (listing the model's cameras) or there is no OpenGL (OffscreenGlContext).
  SceneRenderer(const mjModel& model, const SceneOptions& options);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  FrameSize size() const { return options_.size; }
  const std::string& camera_name() const { return camera_name_; }

  // The frame of `data` (a state of the model given at construction), rows top-down, 3 bytes per pixel. Valid
  // until the next call.
  std::span<const std::uint8_t> render(const mjData& data, const FrameOverlay& overlay);

 private:
  void add_force_arrows();
  void draw_overlay(const FrameOverlay& overlay);
  void draw_gauge(const TankGauge& gauge);

  SceneOptions options_;
  OffscreenGlContext gl_;
  sim::ModelPtr model_;
  sim::DataPtr data_;
  std::string camera_name_;
  mjvCamera camera_;
  mjvOption visual_options_;
  mjvScene scene_;
  mjrContext context_;
  std::vector<std::uint8_t> bottom_up_;
  std::vector<std::uint8_t> frame_;
};

}  // namespace etank::render
