// The tanks in Python: EnergyTank and MultiPortTank with every variant of tank/ as keyword arguments, and the
// task-energy estimator. Bad arguments are ValueErrors naming them (std::invalid_argument is translated); so
// is a tick's fault status (the C++ tick returns it and never throws): the tank has then failed closed and
// latched, and every later gate or update raises until reset().
#include <pybind11/stl.h>

#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "tank/multi_port_tank.hpp"
#include "tank/task_energy.hpp"

namespace etank::python {
namespace {

// The tank's sizes for a size mismatch's message: the ported tank's dofs, none for a plain tank.
template <typename Tank>
std::string expected_sizes(const Tank& t) {
  if constexpr (std::is_same_v<Tank, tank::MultiPortTank>) {
    return " (the ports have " + std::to_string(t.dofs()) + ")";
  } else {
    (void)t;
    return "";
  }
}

// A fault status as Python's ValueError. The tank has failed closed and latched (tank/tick_status.hpp);
// `sizes` says what did not match, for a size mismatch.
template <typename Tank>
[[noreturn]] void raise_fault(const Tank& t, const char* call, tank::TickStatus status, const std::string& sizes) {
  std::string message = std::string(call) + ": ";
  if (status == tank::TickStatus::fault_latched) {
    message += "the tank is closed by an earlier fault (" + std::string(tank::to_string(t.fault())) + ": " +
               std::string(tank::describe(t.fault())) + "); reset() reopens it";
  } else if (status == tank::TickStatus::fault_size_mismatch) {
    message += sizes + expected_sizes(t);
  } else if (status == tank::TickStatus::fault_velocity_required) {
    message += "this tank has a power limit: pass qdot, the joint velocities";
  } else {
    message += std::string(tank::describe(status));
  }
  throw py::value_error(message);
}

// The gate of either tank kind: with q̇ when given (needed, and used, by a power limit).
template <typename Tank>
py::array_t<double> gated(Tank& t, const py::handle& w, const py::handle& qdot) {
  const DoubleArray in = as_vector(w, "w");
  py::array_t<double> out(in.size());
  const std::span<double> w_bar(out.mutable_data(), static_cast<std::size_t>(out.size()));
  if (qdot.is_none()) {
    const tank::TickStatus status = t.gate(span_of(in), w_bar);
    if (tank::is_fault(status)) raise_fault(t, "gate", status, "w has " + std::to_string(in.size()) + " entries");
  } else {
    const DoubleArray v = as_vector(qdot, "qdot");
    const tank::TickStatus status = t.gate(span_of(in), span_of(v), w_bar);
    if (tank::is_fault(status)) {
      raise_fault(t, "gate", status,
                  "w has " + std::to_string(in.size()) + " entries, qdot (the joint velocity) has " +
                      std::to_string(v.size()));
    }
  }
  return out;
}

// update_with_displacement(w, Δq) of either tank kind.
template <typename Tank>
double updated_with_displacement(Tank& t, const py::handle& w, const py::handle& displacement) {
  const DoubleArray a = as_vector(w, "w");
  const DoubleArray d = as_vector(displacement, "displacement");
  const tank::TankUpdate booked = t.update_with_displacement(span_of(a), span_of(d));
  if (tank::is_fault(booked.status)) {
    raise_fault(t, "update_with_displacement", booked.status,
                "w and displacement have " + std::to_string(a.size()) + " and " + std::to_string(d.size()) +
                    " entries");
  }
  return booked.energy_j;
}

// update(w, q_before, q_after) of either tank kind.
template <typename Tank>
double updated(Tank& t, const py::handle& w, const py::handle& q_before, const py::handle& q_after) {
  const DoubleArray a = as_vector(w, "w");
  const DoubleArray b = as_vector(q_before, "q_before");
  const DoubleArray c = as_vector(q_after, "q_after");
  const tank::TankUpdate booked = t.update(span_of(a), span_of(b), span_of(c));
  if (tank::is_fault(booked.status)) {
    raise_fault(t, "update", booked.status,
                "w, q_before and q_after have " + std::to_string(a.size()) + ", " + std::to_string(b.size()) +
                    " and " + std::to_string(c.size()) + " entries");
  }
  return booked.energy_j;
}

}  // namespace

void bind_tanks(py::module_& m) {
  py::enum_<tank::UpdateRule>(m, "UpdateRule")
      .value("no_refill", tank::UpdateRule::no_refill)
      .value("exact", tank::UpdateRule::exact);

  const auto config_properties = [](auto& cls) {
    using Tank = typename std::remove_reference_t<decltype(cls)>::type;
    cls.def_property_readonly("level", &Tank::level, "e_k [J]")
        .def_property_readonly("spent", &Tank::spent, "ê_k [J]: the energy that left the tank")
        .def_property_readonly("refilled", &Tank::refilled, "accepted refills [J], the recharge included")
        .def_property_readonly("recharged", &Tank::recharged, "the recharge booked since reset() [J]")
        .def_property_readonly("depleted", &Tank::depleted, "level <= threshold")
        .def_property_readonly("gate_factor", [](const Tank& t) { return t.gate_factor(); },
                               "σ(e) ∈ [0, 1]: the share of the torque the level lets through (before power limits)")
        .def_property_readonly(
            "fault",
            [](const Tank& t) -> std::optional<std::string> {
              if (t.fault() == tank::TickStatus::ok) return std::nullopt;
              return std::string(tank::to_string(t.fault()));
            },
            "None, or the fault that closed the tank (e.g. 'fault_nonfinite_torque'): every gate and update "
            "then raises ValueError until reset()")
        .def_property_readonly("fault_count", &Tank::fault_count, "faults latched since construction")
        .def("reset", &Tank::reset, "back to e0, every book empty, a latched fault cleared");
    // Every setting, read back under its keyword (tank/tank_fields.hpp).
    tank::for_each_tank_field([&cls](const auto& setting) {
      const auto member = setting.member;
      cls.def_property_readonly(std::string(setting.key).c_str(),
                                [member](const Tank& t) { return python_value(t.config().*member); },
                                std::string(setting.help).c_str());
    });
  };
  const char* gate_doc =
      "w̄ = α·w (a new array): α = σ(e), 1 above the band and 0 once the level is at or below the threshold, "
      "times the power limit's share when one is set (then qdot, the joint velocities at the interval's start, "
      "is required)";

  py::class_<tank::EnergyTank> energy_tank(m, "EnergyTank");
  energy_tank
      .def(py::init([](double tick_period_s, const py::kwargs& settings) {
             return tank::EnergyTank(tank_config_of(settings, "EnergyTank"), tick_period_s);
           }),
           py::kw_only(), py::arg("tick_period_s") = 0.0,
           ("One tank port. tick_period_s: T [s], the interval each update accounts (needed by recharge_w only). "
            "Keywords, each a setting of the tank:\n" +
            tank_keywords_doc())
               .c_str())
      .def("gate", &gated<tank::EnergyTank>, py::arg("w"), py::arg("qdot") = py::none(), gate_doc)
      .def("update", &updated<tank::EnergyTank>, py::arg("w"), py::arg("q_before"), py::arg("q_after"),
          "Accounts one interval with w held constant; returns the energy that left the tank [J]")
      .def("update_with_displacement", &updated_with_displacement<tank::EnergyTank>, py::arg("w"),
           py::arg("displacement"));
  config_properties(energy_tank);

  py::class_<tank::MultiPortTank> multi_port_tank(m, "MultiPortTank");
  multi_port_tank
      .def(py::init([](const py::handle& ports, double tick_period_s, const py::kwargs& settings) {
             return tank::MultiPortTank(tank_config_of(settings, "MultiPortTank"), tank_ports_of(ports),
                                        tick_period_s);
           }),
           py::arg("ports"), py::kw_only(), py::arg("tick_period_s") = 0.0,
           ("Several named ports sharing one level: ports as the CLI's text ('arm:7@50,gripper:2') or a list of "
            "(name, dofs[, power_limit_w]); the torque vector is the ports' slices in order. power_limit_w "
            "bounds their sum. Keywords, each a setting of the shared tank:\n" +
            tank_keywords_doc())
               .c_str())
      .def("gate", &gated<tank::MultiPortTank>, py::arg("w"), py::arg("qdot") = py::none(), gate_doc)
      .def("update", &updated<tank::MultiPortTank>, py::arg("w"), py::arg("q_before"), py::arg("q_after"),
           "Accounts one interval with w held constant, each port's slice in its own books and the tank's; "
           "returns the net energy that left the tank [J]")
      .def("update_with_displacement", &updated_with_displacement<tank::MultiPortTank>, py::arg("w"),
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
  m.def("tank_fields", &tank_field_list,
        "The tank's settings, one dict each: key (the keyword, and the YAML key under tank:), flag (the CLI's), "
        "unit, help, kind ('number', 'optional number', 'choice') and default");
  m.def("initial_energy_above", &tank::initial_energy_above, py::arg("task_energy_j"), py::arg("relative_margin"),
        "e* · (1 + margin): a tank initialised slightly above the task energy");
}

}  // namespace etank::python
