#pragma once
// What one torque-loop call of a tank (gate, gate_factors, update, update_with_displacement) reports. The
// calls never throw and never allocate: a real-time loop reads this value instead, as ros2_control's
// hardware interfaces return return_type::OK or ERROR.
//
// Fail-closed contract, the same for EnergyTank, MultiPortTank and ConfiguredTank:
//   ok, depleted      the call did its work (depleted: the gate passed nothing because e <= ε — the tank
//                     working as designed, not a fault)
//   fault_*           an input was unusable: the gate wrote +0.0 into every entry of its output, the update
//                     booked nothing, and the tank LATCHED the fault
//   fault_latched     the tank is closed by an earlier fault: every gate writes +0.0 and every update books
//                     nothing until reset(); the tank's fault() names the first cause
#include <cstdint>
#include <string_view>

namespace etank::tank {

/// The outcome of one tick call (contract above). Ordered: every fault compares >= fault_size_mismatch.
enum class [[nodiscard]] TickStatus : std::uint8_t {
  ok,        ///< gate: some torque passed (α > 0); update: the interval is booked
  depleted,  ///< gate only: e <= ε, so w̄ = +0.0 everywhere (not a fault, nothing latched)
  fault_size_mismatch,           ///< the vectors' sizes differ (or, ported, are not the ports' dofs)
  fault_nonfinite_torque,        ///< NaN or ±Inf in the torque w
  fault_nonfinite_velocity,      ///< NaN or ±Inf in the joint velocity q̇ (power limit)
  fault_nonfinite_position,      ///< NaN or ±Inf in q_before or q_after
  fault_nonfinite_displacement,  ///< NaN or ±Inf in the displacement Δq
  fault_overflow,  ///< finite inputs whose power or work is not finite or exceeds 2⁶² J, or books past 2⁶² J
  fault_velocity_required,  ///< the gate without q̇ on a tank with a power limit (settled at construction)
  fault_latched,            ///< refused: closed by an earlier fault until reset()
};

/// Whether the call faulted (the output is zero and the tank is, or stays, latched).
constexpr bool is_fault(TickStatus status) noexcept { return status >= TickStatus::fault_size_mismatch; }

/// The identifier's name, e.g. "fault_nonfinite_torque". Never throws, never allocates.
constexpr std::string_view to_string(TickStatus status) noexcept {
  switch (status) {
    case TickStatus::ok: return "ok";
    case TickStatus::depleted: return "depleted";
    case TickStatus::fault_size_mismatch: return "fault_size_mismatch";
    case TickStatus::fault_nonfinite_torque: return "fault_nonfinite_torque";
    case TickStatus::fault_nonfinite_velocity: return "fault_nonfinite_velocity";
    case TickStatus::fault_nonfinite_position: return "fault_nonfinite_position";
    case TickStatus::fault_nonfinite_displacement: return "fault_nonfinite_displacement";
    case TickStatus::fault_overflow: return "fault_overflow";
    case TickStatus::fault_velocity_required: return "fault_velocity_required";
    case TickStatus::fault_latched: return "fault_latched";
  }
  return "unknown";
}

/// One line for a person: what went wrong, for the error a caller raises. Never throws, never allocates.
constexpr std::string_view describe(TickStatus status) noexcept {
  switch (status) {
    case TickStatus::ok: return "ok";
    case TickStatus::depleted: return "the tank is depleted: no torque passes";
    case TickStatus::fault_size_mismatch: return "the torque and the other vectors have different sizes";
    case TickStatus::fault_nonfinite_torque: return "the torque is not finite";
    case TickStatus::fault_nonfinite_velocity: return "the joint velocity is not finite";
    case TickStatus::fault_nonfinite_position: return "a joint position (q_before or q_after) is not finite";
    case TickStatus::fault_nonfinite_displacement: return "the displacement is not finite";
    case TickStatus::fault_overflow: return "the predicted power or the actuator work overflows";
    case TickStatus::fault_velocity_required:
      return "a power limit needs the joint velocity: call the gate with q̇ (gate(w, qdot, w_bar) or gate_factors)";
    case TickStatus::fault_latched: return "the tank is closed by an earlier fault until reset()";
  }
  return "unknown tank status";
}

/// What update() and update_with_displacement() return: the status, and the energy that left the tank in the
/// interval [J] (negative for an accepted refill; 0 on a fault).
struct [[nodiscard]] TankUpdate {
  TickStatus status = TickStatus::ok;
  double energy_j = 0.0;
};

}  // namespace etank::tank
