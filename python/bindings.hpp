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
#include "tank/tank_fields.hpp"
#include "tank/tank_ports.hpp"

namespace etank::python {

namespace py = pybind11;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A 1-D float64 view of `value` (converted by numpy: ints, float32, lists); ValueError naming `what` otherwise.
DoubleArray as_vector(const py::handle& value, const char* what);
std::span<const double> span_of(const DoubleArray& array);
py::array_t<double> copy_of(std::span<const double> values);

// The tank's settings (tank/tank_fields.hpp) from keyword arguments named by their keys: each checked for its
// kind (a number, None or a number, a choice's name: ValueError naming the keyword), then the whole by
// tank::validate (TankConfigError, a ValueError naming the setting). A keyword outside the list is a TypeError
// listing the list, as Python's own for an unexpected keyword. `caller` names the function in that message.
tank::TankConfig tank_config_of(const py::dict& keywords, const char* caller);
// The list for Python: one dict per setting, {key, flag, unit, help, kind, default} (etank.tank_fields()), kind
// "number", "optional number" or "choice".
py::list tank_field_list();
// A setting's value as Python sees it: a float, None or a float, a choice's name.
py::object python_value(double value);
py::object python_value(const std::optional<double>& value);
template <class Choice>
  requires tank::is_tank_choice<Choice>
py::object python_value(Choice value) {
  return py::str(std::string(tank::to_string(value)));
}
// "KEY [UNIT] (default D): HELP" for every setting, one per line: the keywords' part of a docstring.
std::string tank_keywords_doc();

// Ports as the CLI's text ("arm:7@50,gripper:2") or as a list of (name, dofs[, power_limit_w]) tuples.
std::vector<tank::TankPort> tank_ports_of(const py::handle& ports);

void bind_tanks(py::module_& m);  // EnergyTank, MultiPortTank, UpdateRule, TaskEnergyEstimator (tank_bindings.cpp)
void bind_envs(py::module_& m);   // Env, make_env, env_names, tank_modes, asset_directory (env_bindings.cpp)
void bind_tasks(py::module_& m);  // register_task (Python callbacks), load_plugin (task_bindings.cpp)

}  // namespace etank::python
