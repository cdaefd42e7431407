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
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

#include "core/env.hpp"
#include "io/error.hpp"
#include "runtime/process.hpp"
#include "sim/model.hpp"
#include "stack/registry.hpp"
#include "tank/energy_tank.hpp"
#include "tank/multi_port_tank.hpp"
#include "tank/tank_ports.hpp"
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

// Every field of tank::TankConfig, as keyword arguments (validated by the tank: std::invalid_argument →
// ValueError naming the field).
struct TankArguments {
  double initial_energy_j = 1.0;
  double threshold_j = 0.0;
  std::string rule = "no_refill";
  std::optional<double> max_energy_j;
  double smooth_band_j = 0.0;
  std::string smooth_profile = "cosine";
  std::optional<double> power_limit_w;
  std::optional<double> refill_stop_j;
};

tank::TankConfig tank_config(const TankArguments& a) {
  tank::TankConfig config;
  config.initial_energy_j = a.initial_energy_j;
  config.threshold_j = a.threshold_j;
  config.rule = tank::parse_update_rule(a.rule);  // std::invalid_argument → ValueError
  config.max_energy_j = a.max_energy_j;
  config.smooth_band_j = a.smooth_band_j;
  config.smooth_profile = tank::parse_gate_profile(a.smooth_profile);
  config.power_limit_w = a.power_limit_w;
  config.refill_stop_j = a.refill_stop_j;
  return config;
}

// Ports as the CLI's text ("arm:7@50,gripper:2") or as a list of (name, dofs[, power_limit_w]) tuples.
std::vector<tank::TankPort> tank_ports_of(const py::handle& ports) {
  if (py::isinstance<py::str>(ports)) return tank::parse_tank_ports(ports.cast<std::string>());
  if (!py::isinstance<py::sequence>(ports)) {
    throw py::value_error("ports: expected the text NAME:DOFS[@WATTS],... or a list of (name, dofs[, power_limit_w])");
  }
  std::vector<tank::TankPort> result;
  for (const py::handle item : ports) {
    const py::tuple fields = py::tuple(py::reinterpret_borrow<py::object>(item));
    if (fields.size() < 2 || fields.size() > 3 || !py::isinstance<py::str>(fields[0]) ||
        !py::isinstance<py::int_>(fields[1]) || py::isinstance<py::bool_>(fields[1])) {
      throw py::value_error("ports: each port is (name, dofs) or (name, dofs, power_limit_w), got " +
                            std::string(py::repr(item)));
    }
    const long long dofs = fields[1].cast<long long>();
    if (dofs < 1) throw py::value_error("ports: port " + fields[0].cast<std::string>() + " has dofs " +
                                        std::to_string(dofs) + " (must be >= 1)");
    tank::TankPort port{fields[0].cast<std::string>(), static_cast<std::size_t>(dofs), std::nullopt};
    if (fields.size() == 3 && !fields[2].is_none()) port.power_limit_w = fields[2].cast<double>();
    result.push_back(std::move(port));
  }
  tank::validate_ports(result);  // std::invalid_argument → ValueError naming the port
  return result;
}

// The gate of either tank kind: with q̇ when given (needed, and used, by a power limit).
template <typename Tank>
py::array_t<double> gated(const Tank& t, bool needs_velocity, const py::handle& w, const py::handle& qdot) {
  const DoubleArray in = as_vector(w, "w");
  py::array_t<double> out(in.size());
  const std::span<double> w_bar(out.mutable_data(), static_cast<std::size_t>(out.size()));
  if (qdot.is_none()) {
    if (needs_velocity) throw py::value_error("gate: this tank has a power limit: pass qdot, the joint velocities");
    t.gate(span_of(in), w_bar);
  } else {
    const DoubleArray v = as_vector(qdot, "qdot");
    t.gate(span_of(in), span_of(v), w_bar);
  }
  return out;
}

// update_with_displacement(w, Δq) of either tank kind.
template <typename Tank>
double updated_with_displacement(Tank& t, const py::handle& w, const py::handle& displacement) {
  const DoubleArray a = as_vector(w, "w");
  const DoubleArray d = as_vector(displacement, "displacement");
  return t.update_with_displacement(span_of(a), span_of(d));
}

// update(w, q_before, q_after) of either tank kind, through the displacement.
template <typename Tank>
double updated(Tank& t, const py::handle& w, const py::handle& q_before, const py::handle& q_after) {
  const DoubleArray a = as_vector(w, "w");
  const DoubleArray b = as_vector(q_before, "q_before");
  const DoubleArray c = as_vector(q_after, "q_after");
  if (b.size() != a.size() || c.size() != a.size()) {
    throw py::value_error("update: w, q_before and q_after have " + std::to_string(a.size()) + ", " +
                          std::to_string(b.size()) + " and " + std::to_string(c.size()) + " entries");
  }
  std::vector<double> displacement(static_cast<std::size_t>(a.size()));
  for (std::size_t i = 0; i < displacement.size(); ++i) displacement[i] = c.data()[i] - b.data()[i];
  return t.update_with_displacement(span_of(a), displacement);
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
  config.tank_mode = tank::parse_tank_mode(tank_mode);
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

  // The tank's keyword arguments, shared by EnergyTank and MultiPortTank.
  const auto tank_arguments = [](double initial_energy_j, double threshold_j, std::string rule,
                                 std::optional<double> max_energy_j, double smooth_band_j, std::string smooth_profile,
                                 std::optional<double> power_limit_w, std::optional<double> refill_stop_j) {
    return ep::tank_config({initial_energy_j, threshold_j, std::move(rule), max_energy_j, smooth_band_j,
                            std::move(smooth_profile), power_limit_w, refill_stop_j});
  };
  const auto config_properties = [](auto& cls) {
    using Tank = typename std::remove_reference_t<decltype(cls)>::type;
    cls.def_property_readonly("level", &Tank::level, "e_k [J]")
        .def_property_readonly("spent", &Tank::spent, "ê_k [J]: the energy that left the tank")
        .def_property_readonly("refilled", &Tank::refilled, "accepted refills [J]")
        .def_property_readonly("depleted", &Tank::depleted, "level <= threshold")
        .def_property_readonly("gate_factor", [](const Tank& t) { return t.gate_factor(); },
                               "σ(e) ∈ [0, 1]: the share of the torque the level lets through (before power limits)")
        .def_property_readonly("initial_energy_j", [](const Tank& t) { return t.config().initial_energy_j; })
        .def_property_readonly("threshold_j", [](const Tank& t) { return t.config().threshold_j; })
        .def_property_readonly("rule", [](const Tank& t) { return std::string(tank::to_string(t.config().rule)); })
        .def_property_readonly("max_energy_j", [](const Tank& t) { return t.config().max_energy_j; })
        .def_property_readonly("smooth_band_j", [](const Tank& t) { return t.config().smooth_band_j; })
        .def_property_readonly("smooth_profile",
                               [](const Tank& t) { return std::string(tank::to_string(t.config().smooth_profile)); })
        .def_property_readonly("power_limit_w", [](const Tank& t) { return t.config().power_limit_w; })
        .def_property_readonly("refill_stop_j", [](const Tank& t) { return t.config().refill_stop_j; })
        .def("reset", &Tank::reset, "back to e0, every book empty");
  };
  const char* gate_doc =
      "w̄ = α·w (a new array): α = σ(e), 1 above the band and 0 once the level is at or below the threshold, "
      "times the power limit's share when one is set (then qdot, the joint velocities at the interval's start, "
      "is required)";

  py::class_<tank::EnergyTank> energy_tank(m, "EnergyTank");
  energy_tank
      .def(py::init([tank_arguments](double initial_energy_j, double threshold_j, const std::string& rule,
                                     std::optional<double> max_energy_j, double smooth_band_j,
                                     const std::string& smooth_profile, std::optional<double> power_limit_w,
                                     std::optional<double> refill_stop_j) {
             return tank::EnergyTank(tank_arguments(initial_energy_j, threshold_j, rule, max_energy_j, smooth_band_j,
                                                    smooth_profile, power_limit_w, refill_stop_j));
           }),
           py::kw_only(), py::arg("initial_energy_j") = 1.0, py::arg("threshold_j") = 0.0,
           py::arg("rule") = "no_refill", py::arg("max_energy_j") = py::none(), py::arg("smooth_band_j") = 0.0,
           py::arg("smooth_profile") = "cosine", py::arg("power_limit_w") = py::none(),
           py::arg("refill_stop_j") = py::none())
      .def(
          "gate",
          [](const tank::EnergyTank& t, const py::handle& w, const py::handle& qdot) {
            return ep::gated(t, t.config().power_limit_w.has_value(), w, qdot);
          },
          py::arg("w"), py::arg("qdot") = py::none(), gate_doc)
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
      .def("update_with_displacement", &ep::updated_with_displacement<tank::EnergyTank>, py::arg("w"),
           py::arg("displacement"));
  config_properties(energy_tank);

  py::class_<tank::MultiPortTank> multi_port_tank(m, "MultiPortTank");
  multi_port_tank
      .def(py::init([tank_arguments](const py::handle& ports, double initial_energy_j, double threshold_j,
                                     const std::string& rule, std::optional<double> max_energy_j,
                                     double smooth_band_j, const std::string& smooth_profile,
                                     std::optional<double> power_limit_w, std::optional<double> refill_stop_j) {
             return tank::MultiPortTank(tank_arguments(initial_energy_j, threshold_j, rule, max_energy_j,
                                                       smooth_band_j, smooth_profile, power_limit_w, refill_stop_j),
                                        ep::tank_ports_of(ports));
           }),
           py::arg("ports"), py::kw_only(), py::arg("initial_energy_j") = 1.0, py::arg("threshold_j") = 0.0,
           py::arg("rule") = "no_refill", py::arg("max_energy_j") = py::none(), py::arg("smooth_band_j") = 0.0,
           py::arg("smooth_profile") = "cosine", py::arg("power_limit_w") = py::none(),
           py::arg("refill_stop_j") = py::none(),
           "Several named ports sharing one level: ports as the CLI's text ('arm:7@50,gripper:2') or a list of "
           "(name, dofs[, power_limit_w]); the torque vector is the ports' slices in order. power_limit_w "
           "bounds their sum.")
      .def(
          "gate",
          [](const tank::MultiPortTank& t, const py::handle& w, const py::handle& qdot) {
            bool limited = t.config().power_limit_w.has_value();
            for (std::size_t p = 0; p < t.port_count(); ++p) limited = limited || t.port(p).power_limit_w;
            return ep::gated(t, limited, w, qdot);
          },
          py::arg("w"), py::arg("qdot") = py::none(), gate_doc)
      .def("update", &ep::updated<tank::MultiPortTank>, py::arg("w"), py::arg("q_before"), py::arg("q_after"),
           "Accounts one interval with w held constant, each port's slice in its own books and the tank's; "
           "returns the net energy that left the tank [J]")
      .def("update_with_displacement", &ep::updated_with_displacement<tank::MultiPortTank>, py::arg("w"),
           py::arg("displacement"))
      .def_property_readonly("dofs", &tank::MultiPortTank::dofs, "the torque vector's size: the ports' dofs summed")
      .def_property_readonly("port_names", [](const tank::MultiPortTank& t) {
        std::vector<std::string> names;
        for (std::size_t p = 0; p < t.port_count(); ++p) names.push_back(t.port(p).name);
        return names;
      })
      .def_property_readonly("port_spent", [](const tank::MultiPortTank& t) {
        py::dict spent;
        for (std::size_t p = 0; p < t.port_count(); ++p) spent[py::str(t.port(p).name)] = t.port_spent(p);
        return spent;
      }, "ê of each port [J], by name: they add up to spent")
      .def_property_readonly("ports", [](const tank::MultiPortTank& t) {
        std::vector<tank::TankPort> ports;
        for (std::size_t p = 0; p < t.port_count(); ++p) ports.push_back(t.port(p));
        return tank::to_string(ports);
      }, "the ports in the CLI's text form");
  config_properties(multi_port_tank);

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
      .def_property_readonly("metric_names", [](const ep::Env& e) { return e.spec().metric_names; })
      .def_property_readonly("tank_port_names", [](const ep::Env& e) { return e.spec().tank_port_names; });

  m.def(
      "make_env",
      [](const std::string& name, const std::string& tank_mode, double initial_energy_j, double threshold_j,
         const std::string& rule, std::optional<double> max_energy_j, double smooth_band_j,
         const std::string& smooth_profile, std::optional<double> power_limit_w, std::optional<double> refill_stop_j,
         const py::object& tank_ports, std::optional<int> max_episode_steps, std::optional<std::string> force,
         std::optional<std::string> periodic_force, double passivity_tolerance_j,
         std::optional<std::string> model_file) {
        return ep::make_env(name, tank_mode,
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
    for (tank::TankMode mode : tank::kTankModes) names.emplace_back(tank::to_string(mode));
    return names;
  });
  m.def("asset_directory", [] { return sim::asset_directory().string(); },
        "where the MJCF models are read from (the installed share/etank/assets, or ETANK_ASSETS)");

  m.attr("__version__") = ETANK_VERSION;
}
