#include "render/scene_renderer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cstring>
#include <string_view>

#include "io/error.hpp"

namespace etank::render {
namespace {

constexpr int kMaxSceneGeoms = 2000;
constexpr float kForceArrowRgba[4] = {1.0f, 0.35f, 0.0f, 1.0f};

std::string_view model_name(const mjModel& model) { return model.names; }  // MuJoCo stores it first

std::string camera_list(const mjModel& model) {
  std::string names;
  for (int id = 0; id < model.ncam; ++id) {
    const char* name = mj_id2name(&model, mjOBJ_CAMERA, id);
    names += fmt::format("{}, ", name != nullptr ? name : fmt::format("(unnamed {})", id));
  }
  return names + std::string(kFreeCamera);
}

void check_size(const mjModel& model, FrameSize size) {
  const int max_width = model.vis.global.offwidth;
  const int max_height = model.vis.global.offheight;
  if (size.width > max_width || size.height > max_height) {
    throw UserError(fmt::format(
        "video size {}x{} exceeds model '{}''s offscreen buffer {}x{}: choose at most {}x{} or raise "
        "<visual><global offwidth=… offheight=…/> in its MJCF",
        size.width, size.height, model_name(model), max_width, max_height, max_width, max_height));
  }
}

// The model's first camera by default: a task's MJCF places its default view there.
std::string choose_camera(const mjModel& model, const std::string& requested, mjvCamera& camera) {
  mjv_defaultFreeCamera(&model, &camera);
  if (requested == kFreeCamera || (requested.empty() && model.ncam == 0)) return std::string(kFreeCamera);
  const int id = requested.empty() ? 0 : mj_name2id(&model, mjOBJ_CAMERA, requested.c_str());
  if (id < 0) {
    throw UserError(fmt::format("camera '{}' is not in model '{}' (its cameras: {})", requested, model_name(model),
                                camera_list(model)));
  }
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = id;
  const char* name = mj_id2name(&model, mjOBJ_CAMERA, id);
  return name != nullptr ? std::string(name) : fmt::format("camera {}", id);
}

// mjr_* take rectangles in OpenGL's convention: origin at the bottom-left.
mjrRect to_gl(const PixelRect& rect, FrameSize size) {
  return mjrRect{rect.x, size.height - rect.y - rect.height, rect.width, rect.height};
}

int font_scale(FrameSize size) { return size.height >= 400 ? mjFONTSCALE_100 : mjFONTSCALE_50; }

// The checks come first: a refused size or camera costs no GL context.
SceneOptions checked(const mjModel& model, const SceneOptions& options) {
  check_size(model, options.size);
  return options;
}

}  // namespace

SceneRenderer::SceneRenderer(const mjModel& model, const SceneOptions& options)
    : options_(checked(model, options)) {
  camera_name_ = choose_camera(model, options_.camera, camera_);
  model_.reset(mj_copyModel(nullptr, &model));
  data_ = sim::make_data(*model_);
  mjv_defaultOption(&visual_options_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(model_.get(), &scene_, kMaxSceneGeoms);
  gl_.make_current();
  mjr_defaultContext(&context_);
  mjr_makeContext(model_.get(), &context_, font_scale(options_.size));
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  const std::size_t bytes = 3 * static_cast<std::size_t>(options_.size.width) * options_.size.height;
  bottom_up_.resize(bytes);
  frame_.resize(bytes);
}

SceneRenderer::~SceneRenderer() {
  gl_.make_current();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

std::span<const std::uint8_t> SceneRenderer::render(const mjData& data, const FrameOverlay& overlay) {
  gl_.make_current();
  mj_copyData(data_.get(), model_.get(), &data);
  mjv_updateScene(model_.get(), data_.get(), &visual_options_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (options_.force_arrows) add_force_arrows();
  scene_.flags[mjRND_SHADOW] = options_.shadows ? 1 : 0;
  scene_.flags[mjRND_REFLECTION] = options_.shadows ? 1 : 0;
  const mjrRect viewport{0, 0, options_.size.width, options_.size.height};
  mjr_render(viewport, &scene_, &context_);
  draw_overlay(overlay);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);
  const std::size_t row = 3 * static_cast<std::size_t>(options_.size.width);
  for (int y = 0; y < options_.size.height; ++y) {
    std::memcpy(frame_.data() + y * row, bottom_up_.data() + (options_.size.height - 1 - y) * row, row);
  }
  return frame_;
}

// An arrow from the body's centre of mass (where xfrc_applied acts) along the force, its length growing with
// the force as MuJoCo draws contact forces (vis.map.force per unit of mean body mass), kept visible and
// inside the scene.
void SceneRenderer::add_force_arrows() {
  const mjModel& m = *model_;
  const mjtNum extent = m.stat.extent;
  const mjtNum width = std::max(m.vis.scale.forcewidth * m.stat.meansize, 0.015 * extent);
  for (int body = 1; body < m.nbody && scene_.ngeom < scene_.maxgeom; ++body) {
    const mjtNum* force = data_->xfrc_applied + 6 * body;
    const mjtNum norm = mju_norm3(force);
    if (!(norm > 0.0)) continue;
    const mjtNum length = std::clamp(m.vis.map.force * norm / std::max(m.stat.meanmass, mjMINVAL), 0.15 * extent,
                                     0.6 * extent);
    const mjtNum* from = data_->xipos + 3 * body;
    mjvGeom* arrow = scene_.geoms + scene_.ngeom++;
    mjv_initGeom(arrow, mjGEOM_ARROW, nullptr, nullptr, nullptr, kForceArrowRgba);
    mjv_makeConnector(arrow, mjGEOM_ARROW, width, from[0], from[1], from[2], from[0] + force[0] / norm * length,
                      from[1] + force[1] / norm * length, from[2] + force[2] / norm * length);
    arrow->category = mjCAT_DECOR;
    arrow->emission = 0.4f;
  }
}

void SceneRenderer::draw_overlay(const FrameOverlay& overlay) {
  const mjrRect viewport{0, 0, options_.size.width, options_.size.height};
  if (!overlay.title.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay.title.c_str(), nullptr, &context_);
  if (!overlay.lines.empty()) {
    std::string labels, values;
    for (const auto& [label, value] : overlay.lines) {
      labels += (labels.empty() ? "" : "\n") + label;
      values += (values.empty() ? "" : "\n") + value;
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, labels.c_str(), values.c_str(), &context_);
  }
  if (overlay.gauge) draw_gauge(*overlay.gauge);
}

void SceneRenderer::draw_gauge(const TankGauge& gauge) {
  const GaugeGeometry g = gauge_geometry(options_.size);
  const FrameSize size = options_.size;
  mjr_rectangle(to_gl(g.frame, size), 0.95f, 0.95f, 0.95f, 1.0f);
  if (gauge.depleted) {
    mjr_label(to_gl(g.bar, size), mjFONT_NORMAL, "DEPLETED", kGaugeDepletedColour[0], kGaugeDepletedColour[1],
              kGaugeDepletedColour[2], 1.0f, 1.0f, 1.0f, 1.0f, &context_);
  } else {
    mjr_rectangle(to_gl(g.bar, size), kGaugeEmptyColour[0], kGaugeEmptyColour[1], kGaugeEmptyColour[2], 1.0f);
    const double fraction = gauge_fill_fraction(gauge);
    PixelRect fill = g.bar;
    fill.width = static_cast<int>(fraction * g.bar.width + 0.5);
    if (fill.width > 0) {
      const Rgb colour = gauge_fill_colour(fraction);
      mjr_rectangle(to_gl(fill, size), colour[0], colour[1], colour[2], 1.0f);
    }
  }
  // The figure beside the bar, never on it (a test reads the bar's pixels).
  const std::string text = gauge.depleted ? std::string("tank empty")
                                          : fmt::format("tank {:.0f}%", 100.0 * gauge_fill_fraction(gauge));
  PixelRect label = g.frame;
  label.x = g.frame.x + g.frame.width + g.frame.height / 2;
  label.width = size.width - label.x;
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, to_gl(label, size), text.c_str(), nullptr, &context_);
}

}  // namespace etank::render
