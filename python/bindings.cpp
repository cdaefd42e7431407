#include "bindings.hpp"

#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "tank/tank_fields.hpp"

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

namespace {

std::string repr_text(const py::handle& value) { return py::repr(value).cast<std::string>(); }

// One keyword's value as the setting's type; ValueError naming the keyword for a value of another kind.
void read_keyword(const char* key, const py::handle& value, double& out) {
  if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
                                            py::hasattr(value, "__float__"))) {
    throw py::value_error(std::string(key) + ": expected a number, got " + repr_text(value));
  }
  out = value.cast<double>();
}
void read_keyword(const char* key, const py::handle& value, std::optional<double>& out) {
  if (value.is_none()) {
    out.reset();
    return;
  }
  double number = 0.0;
  read_keyword(key, value, number);
  out = number;
}
template <class Choice>
  requires tank::is_tank_choice<Choice>
void read_keyword(const char* key, const py::handle& value, Choice& out) {
  if (!py::isinstance<py::str>(value)) throw py::value_error(std::string(key) + ": expected a string, got " + repr_text(value));
  try {
    tank::parse_choice(value.cast<std::string>(), out);
  } catch (const std::invalid_argument& error) {
    throw py::value_error(std::string(key) + ": " + error.what());
  }
}

template <class T>
const char* kind_of() {
  if constexpr (std::is_same_v<T, double>) return "number";
  if constexpr (std::is_same_v<T, std::optional<double>>) return "optional number";
  return "choice";
}

std::string known_keys() {
  std::string keys;
  tank::for_each_tank_field([&](const auto& setting) { keys += (keys.empty() ? "" : ", ") + std::string(setting.key); });
  return keys;
}

}  // namespace

py::object python_value(double value) { return py::float_(value); }
py::object python_value(const std::optional<double>& value) { return value ? py::object(py::float_(*value)) : py::none(); }

tank::TankConfig tank_config_of(const py::dict& keywords, const char* caller) {
  tank::TankConfig config;
  std::size_t read = 0;
  tank::for_each_tank_field([&](const auto& setting) {
    const std::string key(setting.key);
    if (!keywords.contains(key)) return;
    read_keyword(key.c_str(), keywords[py::str(key)], config.*setting.member);
    ++read;
  });
  if (read != keywords.size()) {
    for (const auto& [key, value] : keywords) {
      bool known = false;
      const std::string name = py::str(key).cast<std::string>();
      tank::for_each_tank_field([&](const auto& setting) { known = known || setting.key == name; });
      if (!known) {
        throw py::type_error(std::string(caller) + ": unexpected keyword '" + name + "' (the tank's: " + known_keys() +
                             ")");
      }
    }
  }
  tank::validate(config);  // TankConfigError → ValueError naming the setting
  return config;
}

py::list tank_field_list() {
  py::list fields;
  tank::for_each_tank_field([&](const auto& setting) {
    using Value = typename std::remove_cvref_t<decltype(setting)>::value_type;
    py::dict field;
    field["key"] = std::string(setting.key);
    field["flag"] = std::string(setting.flag);
    field["unit"] = std::string(setting.unit);
    field["help"] = std::string(setting.help);
    field["kind"] = kind_of<Value>();
    field["default"] = python_value(setting.default_value());
    fields.append(field);
  });
  return fields;
}

std::string tank_keywords_doc() {
  std::string doc;
  tank::for_each_tank_field([&](const auto& setting) {
    doc += "  " + std::string(setting.key) + (setting.unit.empty() ? "" : " [" + std::string(setting.unit) + "]") +
           " (default " + repr_text(python_value(setting.default_value())) + "): " + std::string(setting.help) + "\n";
  });
  return doc;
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
