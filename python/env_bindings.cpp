// The environments in Python: Env (reset/step with numpy arrays and an info dict of every joule, and frames of
// the scene through render/) as the registry composes them for the CLI, with the tank modes and force fields by
// name.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "core/env.hpp"
#include "io/error.hpp"
#include "render/scene_renderer.hpp"
#include "sim/model.hpp"
#include "sim/mujoco_env.hpp"
#include "stack/registry.hpp"
#include "core/tank_mode.hpp"
#include "wrappers/force_field.hpp"
#include "wrappers/periodic_force_field.hpp"

namespace etank::python {
namespace {

// Seeds are unsigned 64-bit integers, as in the CLI: a negative or too large one is refused, not wrapped.
std::optional<std::uint64_t> seed_of(const py::object& seed) {
  if (seed.is_none()) return std::nullopt;
  if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed)) {
    throw py::value_error("seed: expected a non-negative integer or None, got " +
                          std::string(py::str(seed.get_type().attr("__name__"))));
  }
  const unsigned long long value = PyLong_AsUnsignedLongLong(seed.ptr());
  if (value == static_cast<unsigned long long>(-1) && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error("seed " + std::string(py::str(seed)) + ": expected an integer in [0, 2^64)");
  }
  return static_cast<std::uint64_t>(value);
}

py::dict info_dict(const core::StepInfo& info, const core::EnvSpec& spec) {
  py::dict metrics;
  for (std::size_t i = 0; i < spec.metric_names.size() && i < info.metrics.size(); ++i) {
    metrics[py::str(spec.metric_names[i])] = info.metrics[i];
  }
  py::dict d;
  d["delta_e_j"] = info.delta_e_j;
  d["tank_level_j"] = info.tank_level_j;
  d["energy_spent_j"] = info.energy_spent_j;
  d["tank_depleted"] = info.tank_depleted;
  d["mech_energy_j"] = info.mech_energy_j;
  d["port_work_j"] = info.port_work_j;
  d["passivity_residual_j"] = info.passivity_residual_j;
  py::dict port_spent;  // ê of each named tank port (empty for the paper's single tank)
  for (std::size_t p = 0; p < spec.tank_port_names.size() && p < info.tank_port_spent_j.size(); ++p) {
    port_spent[py::str(spec.tank_port_names[p])] = info.tank_port_spent_j[p];
  }
  d["port_energy_spent_j"] = port_spent;
  d["q"] = copy_of(info.q);
  d["qdot"] = copy_of(info.qdot);
  d["tau"] = copy_of(info.tau);
  d["metrics"] = metrics;
  return d;
}

// What render() draws: the scene as a camera sees it, with (overlay) the tank gauge and the step's energy over
// it, as `etank evaluate --video` draws its frames.
struct RenderOptions {
  render::FrameSize size;
  std::string camera;  // SceneOptions::camera: empty for the model's first camera
  bool overlay = true;
};

// The figures of the latest reset or step that a frame's overlay shows.
struct FrameFigures {
  int step = 0;
  double energy_spent_j = 0.0;
  double tank_level_j = 0.0;
  bool tank_depleted = false;
  double torque_norm_nm = 0.0;
};

double norm(std::span<const double> values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return std::sqrt(sum);
}

render::SceneOptions scene_options(const RenderOptions& rendering) {
  render::SceneOptions scene;
  scene.size = rendering.size;
  scene.camera = rendering.camera;
  return scene;
}

const sim::MujocoEnv& mujoco_env_of(core::Env& env) {
  const auto* mujoco = dynamic_cast<const sim::MujocoEnv*>(&env.unwrapped());
  if (mujoco == nullptr) throw UserError(fmt::format("environment '{}' has no MuJoCo model to render", env.spec().name));
  return *mujoco;
}

// One environment stack (task + tank mode + wrappers) as the registry composes it for the CLI, and its renderer
// when frames are asked for.
class Env {
 public:
  Env(std::unique_ptr<core::Env> env, std::string tank_mode, std::optional<int> max_episode_steps,
      std::optional<RenderOptions> rendering)
      : env_(std::move(env)),
        mujoco_(mujoco_env_of(*env_)),
        tank_mode_(std::move(tank_mode)),
        max_episode_steps_(max_episode_steps.value_or(env_->spec().max_episode_steps)),
        rendering_(std::move(rendering)) {}

  const core::EnvSpec& spec() const { return env_->spec(); }
  // The stack's time limit: the spec's is the task's own, which the TimeLimit wrapper does not rewrite.
  int max_episode_steps() const { return max_episode_steps_; }

  py::tuple reset(const py::object& seed) {
    const std::optional<std::uint64_t> s = seed_of(seed);
    const core::ResetResult r = env_->reset(s);
    remember(0, r.info);
    return py::make_tuple(copy_of(r.observation), info_dict(r.info, env_->spec()));
  }

  py::tuple step(const py::handle& action) {
    const DoubleArray a = as_vector(action, "action");
    core::StepResult r;
    {
      py::gil_scoped_release release;  // MuJoCo's substeps need no Python: other threads may run
      r = env_->step(span_of(a));
    }
    remember(figures_.step + 1, r.info);
    return py::make_tuple(copy_of(r.observation), r.reward, r.terminated, r.truncated,
                          info_dict(r.info, env_->spec()));
  }

  // The current state as an H x W x 3 uint8 array (rows top-down), a copy the next frame does not touch. The
  // renderer (an OpenGL context) is made by the first frame: environments made for frames and never rendered
  // (Stable-Baselines3's make_vec_env asks every one for rgb_array) cost nothing and need no OpenGL.
  py::array_t<std::uint8_t> render() {
    if (!rendering_) throw py::value_error("render: this environment was made without render_mode=\"rgb_array\"");
    if (!renderer_) renderer_ = std::make_unique<render::SceneRenderer>(mujoco_.model(), scene_options(*rendering_));
    const render::FrameOverlay overlay = rendering_->overlay ? frame_overlay() : render::FrameOverlay{};
    std::span<const std::uint8_t> rgb;
    {
      py::gil_scoped_release release;  // a frame takes milliseconds on the CPU renderer: other threads may run
      rgb = renderer_->render(mujoco_.data(), overlay);
    }
    const render::FrameSize size = renderer_->size();
    py::array_t<std::uint8_t> frame({size.height, size.width, 3});
    std::copy(rgb.begin(), rgb.end(), frame.mutable_data());
    return frame;
  }

 private:
  void remember(int step, const core::StepInfo& info) {
    figures_ = {step, info.energy_spent_j, info.tank_level_j, info.tank_depleted, norm(info.tau)};
  }

  // As the CLI's videos (experiments/rollout_video.cpp) without the policy, which Python does not name.
  render::FrameOverlay frame_overlay() const {
    render::FrameOverlay overlay;
    overlay.title = fmt::format("{} | tank {}", env_->spec().name, tank_mode_);
    overlay.lines = {
        {"t", fmt::format("{:.2f} s", figures_.step * env_->spec().control_dt_s)},
        {"step", fmt::format("{}", figures_.step)},
        {"spent e^_k", fmt::format("{:.4f} J", figures_.energy_spent_j)},
    };
    if (mujoco_.gate_enabled()) overlay.lines.emplace_back("tank e_k", fmt::format("{:.4f} J", figures_.tank_level_j));
    overlay.lines.emplace_back("|tau|", fmt::format("{:.3f} N.m", figures_.torque_norm_nm));
    if (mujoco_.gate_enabled()) {
      overlay.gauge = render::TankGauge{figures_.tank_level_j, mujoco_.energy_tank().config().initial_energy_j,
                                        figures_.tank_depleted};
    }
    return overlay;
  }

  std::unique_ptr<core::Env> env_;
  const sim::MujocoEnv& mujoco_;
  std::string tank_mode_;
  int max_episode_steps_;
  std::optional<RenderOptions> rendering_;
  std::unique_ptr<render::SceneRenderer> renderer_;  // made by the first frame
  FrameFigures figures_;
};

std::unique_ptr<Env> make_env(const std::string& name, const std::string& tank_mode, const py::dict& tank,
                              const py::object& tank_ports, std::optional<int> max_episode_steps,
                              std::optional<std::string> force, std::optional<std::string> periodic_force,
                              double passivity_tolerance_j, std::optional<std::string> model_file,
                              const std::optional<RenderOptions>& rendering) {
  stack::EnvConfig config;
  config.name = name;
  config.tank_mode = core::parse_tank_mode(tank_mode);
  config.tank = tank_config_of(tank, "make");
  if (!tank_ports.is_none()) config.tank_ports = tank_ports_of(tank_ports);
  if (force) config.force_field = wrappers::parse_force_field(*force);
  if (periodic_force) config.periodic_force = wrappers::parse_periodic_force(*periodic_force);
  if (!(passivity_tolerance_j >= 0.0) || passivity_tolerance_j == std::numeric_limits<double>::infinity()) {
    throw py::value_error("passivity_tolerance_j " + std::to_string(passivity_tolerance_j) +
                          ": must be a finite energy >= 0 J");
  }
  config.passivity_tolerance_j = passivity_tolerance_j;
  config.max_episode_steps = max_episode_steps;
  if (model_file) config.model_file = *model_file;
  return std::make_unique<Env>(stack::make_env(config), std::string(core::to_string(config.tank_mode)),
                               max_episode_steps, rendering);
}

}  // namespace

void bind_envs(py::module_& m) {
  py::class_<Env>(m, "Env")
      .def("reset", &Env::reset, py::arg("seed") = py::none())
      .def("step", &Env::step, py::arg("action"))
      .def("render", &Env::render)
      .def_property_readonly("name", [](const Env& e) { return e.spec().name; })
      .def_property_readonly("observation_size", [](const Env& e) { return e.spec().observation_size; })
      .def_property_readonly("action_size", [](const Env& e) { return e.spec().action_size; })
      .def_property_readonly("physics_dt_s", [](const Env& e) { return e.spec().physics_dt_s; })
      .def_property_readonly("control_dt_s", [](const Env& e) { return e.spec().control_dt_s; })
      .def_property_readonly("max_episode_steps", &Env::max_episode_steps)
      .def_property_readonly("joint_count", [](const Env& e) { return e.spec().joint_count; })
      .def_property_readonly("metric_names", [](const Env& e) { return e.spec().metric_names; })
      .def_property_readonly("tank_port_names", [](const Env& e) { return e.spec().tank_port_names; });

  m.def(
      "make_env",
      [](const std::string& name, const std::string& tank_mode, const py::dict& tank, const py::object& tank_ports, std::optional<int> max_episode_steps, std::optional<std::string> force,
         std::optional<std::string> periodic_force, double passivity_tolerance_j,
         std::optional<std::string> model_file, std::optional<std::pair<int, int>> render_size,
         const std::string& camera, bool render_overlay) {
        std::optional<RenderOptions> rendering;
        if (render_size) rendering = RenderOptions{{render_size->first, render_size->second}, camera, render_overlay};
        return make_env(name, tank_mode, tank, tank_ports, max_episode_steps, std::move(force), std::move(periodic_force),
                            passivity_tolerance_j, std::move(model_file), rendering);
      },
      py::kw_only(), py::arg("name"), py::arg("tank_mode"), py::arg("tank"), py::arg("tank_ports"),
      py::arg("max_episode_steps"),
      py::arg("force"), py::arg("periodic_force"), py::arg("passivity_tolerance_j"), py::arg("model_file"),
      py::arg("render_size"), py::arg("camera"), py::arg("render_overlay"),
      "An environment stack; tank: the tank's settings by key (etank.tank_fields()); with render_size (width, height) it renders frames (render()) from `camera` "
      "(empty: the model's first), with the tank gauge and the step's energy over them if render_overlay.");
  m.def("env_names", &stack::known_env_names);
  m.def("tank_modes", [] {
    std::vector<std::string> names;
    for (core::TankMode mode : core::kTankModes) names.emplace_back(core::to_string(mode));
    return names;
  });
  m.def("asset_directory", [] { return sim::asset_directory().string(); },
        "where the MJCF models are read from (the installed share/etank/assets, or ETANK_ASSETS)");
}

}  // namespace etank::python
