#pragma once
// The discrete-time virtual energy tank of Zanella et al., "Learning passive policies with virtual energy
// tanks in robotics" (the "energy sampling approach", Sec. III).
//
// Pure C++: no MuJoCo, no torch, and neither an allocation nor an exception in the per-step calls (gate,
// update), so that a real robot's torque loop can link this file alone.
//
// Faults (tank/tick_status.hpp). A per-step call never throws: it returns a TickStatus. A non-finite or
// wrong-sized input fails closed — the gate writes +0.0 into every entry of w̄, the update books nothing —
// and latches: every later gate writes +0.0 and every later update books nothing until reset(). A loop that
// ignores the status therefore applies zero torque, never the bad command. Whether the gate needs q̇ (a
// power limit) is fixed by the config: the gate without q̇ on a power-limited tank is the fault
// fault_velocity_required, not an exception — a type per configuration would push the choice onto every
// caller that reads its tank from a config file (ConfiguredTank, the Python module), and the misuse shows
// on its first tick as a zero torque and a fault.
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
// level = e0 − spent + refilled holds at every step, which is what the passivity check relies on. The books
// are exact (tank/energy_books.hpp): integer quanta, so the identity has no rounding at all, and the level's
// change since e0 (level_change_j(), what a passivity check should add to the plant's energy) is as exact at
// e0 = 1e12 J as at 1 J; level() itself is e0 + level_change_j(), rounded once.
//
// Beyond the paper (all off by default, so the default tank is the paper's tank bit for bit):
//   smooth gating   w̄ = σ(e)·w with σ falling from 1 to 0 through the band [ε, ε + b], linear or cosine;
//                   b = 0 is the hard switch exactly (tank/gate_shaping.hpp)
//   power limit     at most P_max·T predicted to leave per interval of length T; the factor is chosen from
//                   the velocity at the interval's start, and the bound it gives is stated in
//                   tank/gate_shaping.hpp
//   refill rules    (exact rule) refills from dissipation are accepted whole while the level at the
//                   interval's start is below refill_stop_j and refused whole at or above it (the
//                   σ-switch of tank-based UAV and QP controllers); what is accepted is then saturated at
//                   e_max: inflow = min(offered, e_max − level), so the level never exceeds e_max.
//   recharging      a battery with a charger, with either rule: after each tick's flows the tank gains
//                   min(P_in·T, e_max − e), P_in = recharge_w [W] and e_max = max_energy_j (required), T the
//                   tick's period. The update has no dt of its own, so T is settled at construction
//                   (tick_period_s: the period the loop runs the update at, a simulator's physics step). The
//                   charge is booked as a refill, in quanta (the exact level never passes e_max), and counted
//                   apart (recharged()); update() returns the port's flow without it. Over any window of W
//                   seconds the energy that leaves through the port (ê minus the port's accepted refills) is
//                   e_start − e_end + charge <= e_max − e_end + P_in·W, and e_end >= ε − one tick's outflow
//                   (the overshoot above): <= e_max + P_in·W whenever the level stays >= 0 (ε >= the largest
//                   tick's outflow), at every instant, in training and in inference. P_in = 0: off, and the
//                   tank is the plain one bit for bit (the update takes one predicted branch more).
//   band level      inside a band σ changes every tick, so its input is on the tick's dependency chain
//                   level → σ → w̄ → wᵀΔq → level. The exact level comes out of the books' 128-bit integers
//                   (a conversion each way, ≈ 25 cycles); the band's profile therefore reads a level tracked
//                   in double beside the books: the exact level's offset from the profile's origin at the
//                   interval's start minus the interval's outflow, one subtraction on the chain (after a
//                   refill, the exact level's offset). It is within 3 ulp of the largest of the levels
//                   before and after the interval and ε + b, plus 2⁻⁶⁴ J, of level() (roundings of the level,
//                   the origin, the two subtractions, and the quantum the books round the outflow up to), and
//                   is re-anchored to the books every interval, so the difference never accumulates. The
//                   band's ends — σ = 0 at level <= ε, σ = 1 at level >= ε + b — are decided on the exact
//                   level (a predicted branch, off that chain): zero torque after depletion and b = 0 as the
//                   hard switch hold exactly as before.
// Several ports sharing one level: tank/multi_port_tank.hpp.
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "tank/detail/charger.hpp"
#include "tank/detail/fault_latch.hpp"
#include "tank/detail/level_gate.hpp"
#include "tank/energy_books.hpp"
#include "tank/gate_shaping.hpp"
#include "tank/tick_status.hpp"

namespace etank::tank {

/// How negative actuator work (energy coming back through the port) is treated.
enum class UpdateRule {
  no_refill,  ///< eq:deltaenergy: negative power never refills the tank (the paper's choice)
  exact,      ///< eq:defek: negative power refills the tank, up to max_energy_j if set
};

/// "no_refill" or "exact". Never throws, never allocates.
std::string_view to_string(UpdateRule rule) noexcept;
/// Parses "no_refill" or "exact".
/// \throws std::invalid_argument naming the text and the accepted values.
UpdateRule parse_update_rule(std::string_view text);

/// Everything that defines a tank. Energies in joules, powers in watts. Every variant beyond the paper is off
/// by default. Each field is described once, for the YAML key, the CLI flag and the Python keyword, in
/// tank/tank_fields.hpp; a new setting is a member here and one line there.
struct TankConfig {
  /// e0 [J], finite, > threshold_j. Default 1e12 J: effectively unlimited, so that a tank nobody gave a budget
  /// to measures ê exactly (the books are exact at 1e12 J: energy_books.hpp) and never cuts a torque — a
  /// gate that acts is a budget chosen on purpose (the paper's is the task energy e*, measured by
  /// `etank task-energy` and passed explicitly), never an accident of a default.
  double initial_energy_j = 1e12;
  double threshold_j = 0.0;              ///< ε [J], finite, >= 0
  UpdateRule rule = UpdateRule::no_refill;
  /// e_max [J], >= e0: what refills (exact rule) and the recharge fill the tank up to; with the no_refill
  /// rule only for a recharge, which needs it.
  std::optional<double> max_energy_j;
  double smooth_band_j = 0.0;            ///< b [J], finite, >= 0: the torque fades out over [ε, ε + b]
  GateProfile smooth_profile = GateProfile::cosine;  ///< the band's shape (unused when b = 0)
  std::optional<double> power_limit_w;   ///< P_max [W], finite, > 0: the gate then needs the joint velocity
  std::optional<double> refill_stop_j;   ///< refills stop at or above this level [J]; exact rule only,
                                         ///< > ε and <= e_max if both are set
  /// P_in [W], finite, >= 0: the recharge per tick P_in·T up to e_max (header: recharging); 0: off.
  double recharge_w = 0.0;

  bool operator==(const TankConfig&) const = default;
};

/// What validate() throws: std::invalid_argument whose what() is "tank KEY = VALUE RULE", with the parts
/// apart so that each surface names the setting its own way (tank.KEY in a config file, its CLI flag, its
/// Python keyword: tank/tank_fields.hpp). KEY is the field's key in that list.
class TankConfigError : public std::invalid_argument {
 public:
  TankConfigError(std::string key, std::string value, std::string rule);
  const std::string& key() const noexcept { return key_; }      ///< e.g. "initial_energy_j"
  const std::string& value() const noexcept { return value_; }  ///< the refused value as text
  /// What it must be, a predicate naming other settings by key: "must be ...", "is only meaningful ...".
  const std::string& rule() const noexcept { return rule_; }

 private:
  std::string key_;
  std::string value_;
  std::string rule_;
};

/// Checks a config without building a tank.
/// \throws TankConfigError naming the field and its value when the config is unusable: negative or
/// non-finite energies, e0 <= ε (the tank would start depleted), e_max < e0, or e_max given with the
/// no_refill rule and no recharge (where the level can never rise, so a bound would be meaningless); a
/// recharge that is negative, not finite, without e_max or with e_max beyond the books' 2⁶² J; a negative or
/// non-finite band, a power limit that is not a finite positive power, a refill stop with the no_refill rule,
/// at or below ε, or above e_max.
void validate(const TankConfig& config);

/// The refill rule above: of offered_j >= 0 [J] coming back through the ports with the tank at level_j [J]
/// at the interval's start, what the tank accepts [J] (0 for no_refill). Pure; never allocates.
double accepted_refill_j(const TankConfig& config, double level_j, double offered_j) noexcept;

/// The tank of one port (one torque vector). Not thread-safe: one tank per controller.
///
/// The tick (gate, gate_factors, update, update_with_displacement) is noexcept and allocation-free, and
/// reports through a TickStatus (tank/tick_status.hpp): a non-finite or wrong-sized input writes +0.0 into
/// every entry of the output, books nothing and latches the fault, so that every later gate passes nothing
/// until reset(). Only the constructor throws. Cost of a tick: tens of nanoseconds
/// (docs/results/tank-bench/).
class EnergyTank {
 public:
  /// tick_period_s: T [s], the interval each update accounts (the loop's period, e.g. a simulator's physics
  /// step): what a recharging tank gains P_in·T per tick over; unused, and may be 0, without a recharge.
  /// \throws std::invalid_argument as validate(), and for a recharge without a finite T > 0 (or P_in·T
  /// beyond 2⁶² J).
  explicit EnergyTank(const TankConfig& config, double tick_period_s = 0.0);

  /// eq:tanksCheck, smoothed over the band if b > 0: writes w̄ = σ(e)·w into w_bar (w itself while the level
  /// is above the band, +0.0 once level <= ε). w [N·m or N], w_bar of the same size; w and w_bar may be the
  /// same span. \return ok (torque passed), depleted (σ = 0), or a fault: fault_size_mismatch,
  /// fault_nonfinite_torque, fault_velocity_required when a power limit is configured (it needs q̇: use the
  /// overload below), fault_latched. On a fault every entry of w_bar, whatever its size, is +0.0.
  [[nodiscard]] TickStatus gate(std::span<const double> w, std::span<double> w_bar) noexcept;
  /// The same with the power limit applied for the interval ahead: w̄ = α·w, α as gate_factors().
  /// qdot: joint velocities at the interval's start [rad/s or m/s], as many as w, checked with or without a
  /// limit (fault_nonfinite_velocity; fault_overflow if wᵀq̇ overflows). Without a limit it otherwise equals
  /// gate(w, w_bar).
  [[nodiscard]] TickStatus gate(std::span<const double> w, std::span<const double> qdot,
                                std::span<double> w_bar) noexcept;
  /// α ∈ [0, 1] on every entry of factor_per_dof (as many as w): σ(e), times the power limit's share if one
  /// is configured, for callers that scale something else than the torque itself (a simulator's actuator
  /// controls). Checks, returns and latches as gate(w, qdot, w_bar); on a fault every factor is +0.0.
  [[nodiscard]] TickStatus gate_factors(std::span<const double> w, std::span<const double> qdot,
                                        std::span<double> factor_per_dof) noexcept;
  /// σ(e) of the current level, in [0, 1] (no power limit); inside a band, of the band level (header); 0
  /// while a fault is latched. For callers that scale something else than the torque (a controller's
  /// set-points).
  double gate_factor() const noexcept { return latch_.closed() ? 0.0 : level_factor(); }

  /// Accounts one interval in which the torque w [N·m] was held constant while the joints moved from
  /// q_before to q_after [rad or m] (all three the same size).
  /// \return the status (ok, or fault_size_mismatch, fault_nonfinite_torque, fault_nonfinite_position,
  /// fault_overflow, fault_latched: nothing booked) and the energy that left the tank in this interval [J]
  /// (negative for an accepted refill under the exact rule; 0 on a fault).
  [[nodiscard]] TankUpdate update(std::span<const double> w, std::span<const double> q_before,
                                  std::span<const double> q_after) noexcept;
  /// As update(), with the displacement Δq = q_after − q_before given directly (e.g. from
  /// mj_differentiatePos, which handles quaternion joints); fault_nonfinite_displacement for a bad Δq.
  [[nodiscard]] TankUpdate update_with_displacement(std::span<const double> w,
                                                    std::span<const double> displacement) noexcept;

  double level() const noexcept { return level_j_; }                    ///< e_k [J]
  double level_change_j() const noexcept { return books_.change_j(); }  ///< e_k − e0 [J], exact (no e0 in it)
  double spent() const noexcept { return books_.spent_j(); }            ///< ê_k [J]: sum of the energy that left
  /// Sum of accepted refills [J], the recharge included (0: no_refill without a recharge).
  double refilled() const noexcept { return books_.refilled_j(); }
  /// The recharge booked since reset() [J], a part of refilled(): exactly recharged_quanta() quanta.
  double recharged() const noexcept { return EnergyBooks::to_joules(recharged_quanta_); }
  EnergyBooks::Quanta recharged_quanta() const noexcept { return recharged_quanta_; }  ///< exact
  const EnergyBooks& books() const noexcept { return books_; }      ///< the exact books behind the three above
  bool depleted() const noexcept { return level_j_ <= config_.threshold_j; }  ///< e_k <= ε: nothing passes
  const TankConfig& config() const noexcept { return config_; }
  /// The latched fault (the first since reset()), ok when none: while it is not ok every gate passes nothing.
  TickStatus fault() const noexcept { return latch_.cause(); }
  /// Faults latched since construction (reset() clears the latch, not the count).
  std::uint64_t fault_count() const noexcept { return latch_.count(); }

  /// Back to e0, nothing spent, the fault latch open: call at every episode reset.
  void reset() noexcept;

 private:
  double level_factor() const noexcept { return level_gate_(level_j_, band_offset_j_); }
  // The gate's α from the checked inputs, or a fault (not yet latched).
  TickStatus limited_factor(std::span<const double> w, std::span<const double> qdot, double& factor) const noexcept;
  // A fault: zeroes `out` (every entry), latches (if still open); fault_latched if it already was. Cold and
  // out of line, so that each check on the common path is one predicted branch.
  [[gnu::cold, gnu::noinline]] TickStatus refuse(TickStatus fault, std::span<double> out) noexcept;
  [[gnu::cold, gnu::noinline]] TankUpdate refuse_update(TickStatus fault) noexcept;  // books nothing
  TankUpdate account(double work_j) noexcept;  // applies the update rule to wᵀΔq, |wᵀΔq| <= 2⁶² J
  TankUpdate account_recharging(double work_j) noexcept;  // account() with the charger (header: recharging)

  TankConfig config_;
  detail::LevelGate level_gate_;
  EnergyBooks books_;
  double level_j_;       // e0 + books_.change_j(), kept for the gate's ends and depleted()
  double band_offset_j_;  // the band level (header) minus the profile's origin (LevelGate::band_offset)
  detail::FaultLatch latch_;
  detail::Charger charger_;                 // off unless recharge_w > 0
  EnergyBooks::Quanta recharged_quanta_ = 0;  // the charger's part of books_.refilled_quanta()
};

/// The charger a config and tick period make, checked: off without a recharge. \throws std::invalid_argument
/// for a recharge without a finite T > 0 or with P_in·T beyond 2⁶² J. (Shared by the tanks' constructors.)
detail::Charger make_charger(const TankConfig& config, double tick_period_s);

}  // namespace etank::tank
