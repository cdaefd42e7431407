#include "bindings.hpp"

#include <string>
#include <utility>

namespace etank::python {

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

std::vector<tank::TankPort> tank_ports_of(const py::handle& ports) {
  if (py::isinstance<py::str>(ports)) return tank::parse_tank_ports(ports.cast<std::string>());
  if (!py::isinstance<py::sequence>(ports)) {
    throw py::value_error("ports: expected the text NAME:DOFS[@WATTS],... or a list of (name, dofs[, power_limit_w])");
  }
  std::vector<tank::TankPort> result;
  for (const py::handle item : ports) {
    // checked before the tuple conversion, whose TypeError would name neither the port nor the expected form
    if (!py::isinstance<py::sequence>(item) || py::isinstance<py::str>(item)) {
      throw py::value_error("ports: each port is (name, dofs) or (name, dofs, power_limit_w), got " +
                            std::string(py::repr(item)));
    }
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

}  // namespace etank::python
