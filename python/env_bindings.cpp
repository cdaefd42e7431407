// The environments in Python: Env (reset/step with numpy arrays and an info dict of every joule) as the registry
// composes them for the CLI, with the tank modes and force fields by name.
#include <pybind11/stl.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "core/env.hpp"
#include "sim/model.hpp"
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

// One environment stack (task + tank mode + wrappers) as the registry composes it for the CLI.
class Env {
 public:
  explicit Env(std::unique_ptr<core::Env> env) : env_(std::move(env)) {}

  const core::EnvSpec& spec() const { return env_->spec(); }

  py::tuple reset(const py::object& seed) {
    const std::optional<std::uint64_t> s = seed_of(seed);
    const core::ResetResult r = env_->reset(s);
    return py::make_tuple(copy_of(r.observation), info_dict(r.info, env_->spec()));
  }

  py::tuple step(const py::handle& action) {
    const DoubleArray a = as_vector(action, "action");
    core::StepResult r;
    {
      py::gil_scoped_release release;  // MuJoCo's substeps need no Python: other threads may run
      r = env_->step(span_of(a));
    }
    return py::make_tuple(copy_of(r.observation), r.reward, r.terminated, r.truncated,
                          info_dict(r.info, env_->spec()));
  }

 private:
  std::unique_ptr<core::Env> env_;
};

std::unique_ptr<Env> make_env(const std::string& name, const std::string& tank_mode, const TankArguments& tank,
                              const py::object& tank_ports, std::optional<int> max_episode_steps,
                              std::optional<std::string> force, std::optional<std::string> periodic_force,
                              double passivity_tolerance_j, std::optional<std::string> model_file) {
  stack::EnvConfig config;
  config.name = name;
  config.tank_mode = core::parse_tank_mode(tank_mode);
  config.tank = tank_config(tank);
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
  return std::make_unique<Env>(stack::make_env(config));
}

}  // namespace

void bind_envs(py::module_& m) {
  py::class_<Env>(m, "Env")
      .def("reset", &Env::reset, py::arg("seed") = py::none())
      .def("step", &Env::step, py::arg("action"))
      .def_property_readonly("name", [](const Env& e) { return e.spec().name; })
      .def_property_readonly("observation_size", [](const Env& e) { return e.spec().observation_size; })
      .def_property_readonly("action_size", [](const Env& e) { return e.spec().action_size; })
      .def_property_readonly("reward_range", [](const Env& e) {
        return py::make_tuple(e.spec().reward_min, e.spec().reward_max);
      })
      .def_property_readonly("physics_dt_s", [](const Env& e) { return e.spec().physics_dt_s; })
      .def_property_readonly("control_dt_s", [](const Env& e) { return e.spec().control_dt_s; })
      .def_property_readonly("max_episode_steps", [](const Env& e) { return e.spec().max_episode_steps; })
      .def_property_readonly("joint_count", [](const Env& e) { return e.spec().joint_count; })
      .def_property_readonly("metric_names", [](const Env& e) { return e.spec().metric_names; })
      .def_property_readonly("tank_port_names", [](const Env& e) { return e.spec().tank_port_names; });

  m.def(
      "make_env",
      [](const std::string& name, const std::string& tank_mode, double initial_energy_j, double threshold_j,
         const std::string& rule, std::optional<double> max_energy_j, double smooth_band_j,
         const std::string& smooth_profile, std::optional<double> power_limit_w, std::optional<double> refill_stop_j,
         const py::object& tank_ports, std::optional<int> max_episode_steps, std::optional<std::string> force,
         std::optional<std::string> periodic_force, double passivity_tolerance_j,
         std::optional<std::string> model_file) {
        return make_env(name, tank_mode,
                            {initial_energy_j, threshold_j, rule, max_energy_j, smooth_band_j, smooth_profile,
                             power_limit_w, refill_stop_j},
                            tank_ports, max_episode_steps, std::move(force), std::move(periodic_force),
                            passivity_tolerance_j, std::move(model_file));
      },
      py::kw_only(), py::arg("name"), py::arg("tank_mode"), py::arg("initial_energy_j"), py::arg("threshold_j"),
      py::arg("rule"), py::arg("max_energy_j"), py::arg("smooth_band_j"), py::arg("smooth_profile"),
      py::arg("power_limit_w"), py::arg("refill_stop_j"), py::arg("tank_ports"), py::arg("max_episode_steps"),
      py::arg("force"), py::arg("periodic_force"), py::arg("passivity_tolerance_j"), py::arg("model_file"));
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
