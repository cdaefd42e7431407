#pragma once
// Internal to the Python module: what its binding files share — numpy arrays in and out, and the tank's keyword
// arguments (the same for EnergyTank, MultiPortTank and make_env). Each bind_* adds one group of names to _etank.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/tank_ports.hpp"

namespace etank::python {

namespace py = pybind11;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A 1-D float64 view of `value` (converted by numpy: ints, float32, lists); ValueError naming `what` otherwise.
DoubleArray as_vector(const py::handle& value, const char* what);
std::span<const double> span_of(const DoubleArray& array);
py::array_t<double> copy_of(std::span<const double> values);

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

tank::TankConfig tank_config(const TankArguments& a);
// Ports as the CLI's text ("arm:7@50,gripper:2") or as a list of (name, dofs[, power_limit_w]) tuples.
std::vector<tank::TankPort> tank_ports_of(const py::handle& ports);

void bind_tanks(py::module_& m);  // EnergyTank, MultiPortTank, UpdateRule, TaskEnergyEstimator (tank_bindings.cpp)
void bind_envs(py::module_& m);   // Env, make_env, env_names, tank_modes, asset_directory (env_bindings.cpp)
void bind_tasks(py::module_& m);  // register_task (Python callbacks), load_plugin (task_bindings.cpp)

}  // namespace etank::python
