// etank._etank: the C++ side of the Python module — the energy tank, task-energy estimation and the
// environments by name (stack/registry), as thin bindings over the same code the CLI runs. The Gymnasium-style
// classes and the policy wrapper are Python (etank/__init__.py) on top of these.
//
// Arguments arrive as anything numpy turns into a 1-D float64 array; anything else (a 2-D array, a string, a
// scalar) is a ValueError, as are the C++ validation errors (std::invalid_argument) and etank::UserError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/env.hpp"
#include "io/error.hpp"
#include "runtime/process.hpp"
#include "sim/model.hpp"
#include "stack/registry.hpp"
#include "tank/energy_tank.hpp"
#include "tank/tank_mode.hpp"
#include "tank/task_energy.hpp"
#include "wrappers/force_field.hpp"
#include "wrappers/periodic_force_field.hpp"

namespace py = pybind11;

namespace etank::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A 1-D float64 view of `value` (converted by numpy: ints, float32, lists); ValueError naming `what` otherwise.
DoubleArray as_vector(const py::handle& value, const char* what) {
  DoubleArray array = DoubleArray::ensure(value);
  if (!array) throw py::value_error(std::string(what) + ": expected a 1-D array of numbers");
  if (array.ndim() != 1) {
    throw py::value_error(std::string(what) + ": expected a 1-D array, got " + std::to_string(array.ndim()) +
                          " dimensions");
  }
  return array;
}

std::span<const double> span_of(const DoubleArray& array) {
  return {array.data(), static_cast<std::size_t>(array.size())};
}

py::array_t<double> copy_of(std::span<const double> values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

tank::TankConfig tank_config(double initial_energy_j, double threshold_j, const std::string& rule,
                             std::optional<double> max_energy_j) {
  tank::TankConfig config;
  config.initial_energy_j = initial_energy_j;
  config.threshold_j = threshold_j;
  config.rule = tank::parse_update_rule(rule);  // std::invalid_argument → ValueError
  config.max_energy_j = max_energy_j;
  return config;
}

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

std::unique_ptr<Env> make_env(const std::string& name, const std::string& tank_mode, double initial_energy_j,
                              double threshold_j, const std::string& rule, std::optional<double> max_energy_j,
                              std::optional<int> max_episode_steps, std::optional<std::string> force,
                              std::optional<std::string> periodic_force, double passivity_tolerance_j,
                              std::optional<std::string> model_file) {
  stack::EnvConfig config;
  config.name = name;
  config.tank_mode = tank::parse_tank_mode(tank_mode);
  config.tank = tank_config(initial_energy_j, threshold_j, rule, max_energy_j);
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
}  // namespace etank::python

PYBIND11_MODULE(_etank, m) {
  using namespace etank;
  namespace ep = etank::python;
  m.doc() = "etank's C++ core: the energy tank and the environments (use the etank package, not this module)";

  // User errors (bad names, bad configs, missing models) are bad arguments to Python.
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const UserError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  m.def(
      "initialize_process",
      [](int blas_threads) {
        if (blas_threads < 0) throw py::value_error("blas_threads " + std::to_string(blas_threads) + ": must be >= 0");
        runtime::ProcessOptions options;
        options.blas_threads = blas_threads;
        runtime::initialize_process(options);  // built without torch here: torch's pools are not touched
      },
      py::arg("blas_threads") = 0,
      "MuJoCo's handlers (errors raise, warnings dropped, standard input never read) and, if blas_threads > 0, "
      "OpenBLAS's thread count. Called at import with blas_threads=0 (the handlers only). torch is not linked: "
      "its threads stay the host's.");

  py::enum_<tank::UpdateRule>(m, "UpdateRule")
      .value("no_refill", tank::UpdateRule::no_refill)
      .value("exact", tank::UpdateRule::exact);

  py::class_<tank::EnergyTank>(m, "EnergyTank")
      .def(py::init([](double initial_energy_j, double threshold_j, const std::string& rule,
                       std::optional<double> max_energy_j) {
             return tank::EnergyTank(ep::tank_config(initial_energy_j, threshold_j, rule, max_energy_j));
           }),
           py::kw_only(), py::arg("initial_energy_j") = 1.0, py::arg("threshold_j") = 0.0,
           py::arg("rule") = "no_refill", py::arg("max_energy_j") = py::none())
      .def(
          "gate",
          [](const tank::EnergyTank& t, const py::handle& w) {
            const ep::DoubleArray in = ep::as_vector(w, "w");
            py::array_t<double> out(in.size());
            t.gate(ep::span_of(in), std::span<double>(out.mutable_data(), static_cast<std::size_t>(out.size())));
            return out;
          },
          py::arg("w"), "w̄: w while the level is above the threshold, zeros once it is not (a new array)")
      .def(
          "update",
          [](tank::EnergyTank& t, const py::handle& w, const py::handle& q_before, const py::handle& q_after) {
            const ep::DoubleArray a = ep::as_vector(w, "w");
            const ep::DoubleArray b = ep::as_vector(q_before, "q_before");
            const ep::DoubleArray c = ep::as_vector(q_after, "q_after");
            return t.update(ep::span_of(a), ep::span_of(b), ep::span_of(c));
          },
          py::arg("w"), py::arg("q_before"), py::arg("q_after"),
          "Accounts one interval with w held constant; returns the energy that left the tank [J]")
      .def(
          "update_with_displacement",
          [](tank::EnergyTank& t, const py::handle& w, const py::handle& displacement) {
            const ep::DoubleArray a = ep::as_vector(w, "w");
            const ep::DoubleArray d = ep::as_vector(displacement, "displacement");
            return t.update_with_displacement(ep::span_of(a), ep::span_of(d));
          },
          py::arg("w"), py::arg("displacement"))
      .def_property_readonly("level", &tank::EnergyTank::level, "e_k [J]")
      .def_property_readonly("spent", &tank::EnergyTank::spent, "ê_k [J]: the energy that left the tank")
      .def_property_readonly("refilled", &tank::EnergyTank::refilled, "accepted refills [J]")
      .def_property_readonly("depleted", &tank::EnergyTank::depleted, "level <= threshold")
      .def_property_readonly("initial_energy_j", [](const tank::EnergyTank& t) { return t.config().initial_energy_j; })
      .def_property_readonly("threshold_j", [](const tank::EnergyTank& t) { return t.config().threshold_j; })
      .def_property_readonly("rule", [](const tank::EnergyTank& t) { return std::string(tank::to_string(t.config().rule)); })
      .def_property_readonly("max_energy_j", [](const tank::EnergyTank& t) { return t.config().max_energy_j; })
      .def("reset", &tank::EnergyTank::reset, "back to e0, nothing spent");

  py::class_<tank::TaskEnergyEstimator>(m, "TaskEnergyEstimator")
      .def(py::init<>())
      .def("add_episode", &tank::TaskEnergyEstimator::add_episode, py::arg("energy_spent_j"))
      .def_property_readonly("episodes", &tank::TaskEnergyEstimator::episodes)
      .def_property_readonly("task_energy_j", &tank::TaskEnergyEstimator::task_energy_j)
      .def_property_readonly("mean_j", &tank::TaskEnergyEstimator::mean_j)
      .def_property_readonly("p95_j", &tank::TaskEnergyEstimator::p95_j);
  m.def("initial_energy_above", &tank::initial_energy_above, py::arg("task_energy_j"), py::arg("relative_margin"),
        "e* · (1 + margin): a tank initialised slightly above the task energy");

  py::class_<ep::Env>(m, "Env")
      .def("reset", &ep::Env::reset, py::arg("seed") = py::none())
      .def("step", &ep::Env::step, py::arg("action"))
      .def_property_readonly("name", [](const ep::Env& e) { return e.spec().name; })
      .def_property_readonly("observation_size", [](const ep::Env& e) { return e.spec().observation_size; })
      .def_property_readonly("action_size", [](const ep::Env& e) { return e.spec().action_size; })
      .def_property_readonly("reward_range", [](const ep::Env& e) {
        return py::make_tuple(e.spec().reward_min, e.spec().reward_max);
      })
      .def_property_readonly("physics_dt_s", [](const ep::Env& e) { return e.spec().physics_dt_s; })
      .def_property_readonly("control_dt_s", [](const ep::Env& e) { return e.spec().control_dt_s; })
      .def_property_readonly("max_episode_steps", [](const ep::Env& e) { return e.spec().max_episode_steps; })
      .def_property_readonly("joint_count", [](const ep::Env& e) { return e.spec().joint_count; })
      .def_property_readonly("metric_names", [](const ep::Env& e) { return e.spec().metric_names; });

  m.def("make_env", &ep::make_env, py::kw_only(), py::arg("name"), py::arg("tank_mode"), py::arg("initial_energy_j"),
        py::arg("threshold_j"), py::arg("rule"), py::arg("max_energy_j"), py::arg("max_episode_steps"),
        py::arg("force"), py::arg("periodic_force"), py::arg("passivity_tolerance_j"), py::arg("model_file"));
  m.def("env_names", &stack::known_env_names);
  m.def("tank_modes", [] {
    std::vector<std::string> names;
    for (tank::TankMode mode : tank::kTankModes) names.emplace_back(tank::to_string(mode));
    return names;
  });
  m.def("asset_directory", [] { return sim::asset_directory().string(); },
        "where the MJCF models are read from (the installed share/etank/assets, or ETANK_ASSETS)");

  m.attr("__version__") = ETANK_VERSION;
}
