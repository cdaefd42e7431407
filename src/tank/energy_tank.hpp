#pragma once
// The discrete-time virtual energy tank of Zanella et al., "Learning passive policies with virtual energy
// tanks in robotics" (the "energy sampling approach", Sec. III).
//
// Pure C++: no MuJoCo, no torch, no allocation in the per-step calls (gate, update), so that a real robot's
// torque loop can link this file alone.
//
// Model. The tank holds a level e_k [J]. Over one sampling interval [kT, (k+1)T) the controller holds a
// joint torque w_k [N·m or N] constant, and the joints move from q_k to q_{k+1} [rad or m]. Then
//   Δe_{k+1} = w_kᵀ (q_{k+1} − q_k)                         (eq:defek)  — exact, not an estimate, for any T
//   Δe_{k+1} = max(0, w_kᵀ (q_{k+1} − q_k))                 (eq:deltaenergy) — no refill
//   e_{k+1}  = e_k − Δe_{k+1}                                (eq:etank_update)
//   w̄_k = w_k if e_k > ε, else 0                             (eq:tanksCheck)
//   ê_k  = Σ_{l<k} energy that left the tank                  (energy spent; task energy e* = ê_N)
//
// Choice at equality: eq:tanksCheck is ambiguous at e_k == ε; etank counts e_k <= ε as depleted (the torque
// is zeroed), which is the side that keeps the passivity guarantee.
//
// Overshoot: the gate acts at the start of an interval, so the interval in which depletion happens may
// take the level below ε (even below zero) by at most that interval's energy. The level is not clamped:
// level = e0 − spent + refilled holds exactly at every step, which is what the passivity check relies on.
#include <optional>
#include <span>
#include <string_view>

namespace etank::tank {

enum class UpdateRule {
  no_refill,  // eq:deltaenergy: negative power never refills the tank (the paper's choice)
  exact,      // eq:defek: negative power refills the tank, up to max_energy_j if set
};

std::string_view to_string(UpdateRule rule);
// Parses "no_refill" or "exact"; throws std::invalid_argument naming the accepted values.
UpdateRule parse_update_rule(std::string_view text);

struct TankConfig {
  double initial_energy_j = 1.0;         // e0 [J], finite, > threshold_j
  double threshold_j = 0.0;              // ε [J], finite, >= 0
  UpdateRule rule = UpdateRule::no_refill;
  std::optional<double> max_energy_j;    // e_max [J]: saturation of refills; exact rule only, >= e0
};

// Throws std::invalid_argument with a message naming the field and its value when the config is unusable:
// negative or non-finite energies, e0 <= ε (the tank would start depleted), e_max < e0, or e_max given with
// the no_refill rule (where the level can never rise, so a bound would be meaningless).
void validate(const TankConfig& config);

class EnergyTank {
 public:
  explicit EnergyTank(const TankConfig& config);  // validates

  // eq:tanksCheck. Writes w̄ into w_bar (w while level > ε, zeros once level <= ε) and returns whether the
  // torque passed. w and w_bar may alias. Throws std::invalid_argument on size mismatch or non-finite w.
  bool gate(std::span<const double> w, std::span<double> w_bar) const;

  // Accounts one interval in which the torque w [N·m] was held constant while the joints moved from
  // q_before to q_after. Returns the energy that left the tank in this interval [J] (negative for an
  // accepted refill under the exact rule). Throws on size mismatch or non-finite input.
  double update(std::span<const double> w, std::span<const double> q_before,
                std::span<const double> q_after);

  // As update(), with the displacement Δq = q_after − q_before given directly (e.g. from
  // mj_differentiatePos, which handles quaternion joints).
  double update_with_displacement(std::span<const double> w, std::span<const double> displacement);

  double level() const { return level_j_; }       // e_k [J]
  double spent() const { return spent_j_; }       // ê_k [J]: sum of the energy that left the tank
  double refilled() const { return refilled_j_; } // sum of accepted refills [J] (always 0 for no_refill)
  bool depleted() const { return level_j_ <= config_.threshold_j; }
  const TankConfig& config() const { return config_; }

  // Back to e0, nothing spent: call at every episode reset.
  void reset();

 private:
  double account(double power_work_j);  // applies the update rule to wᵀΔq

  TankConfig config_;
  double level_j_;
  double spent_j_ = 0.0;
  double refilled_j_ = 0.0;
};

}  // namespace etank::tank
