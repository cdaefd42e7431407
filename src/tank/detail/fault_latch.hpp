#pragma once
// A tank's fault latch (tank/tick_status.hpp): closed from the first unusable input until reset(), and a
// count of the faults it has latched. Internal: a tank holds one; its fault() and fault_count() read it.
#include <cstdint>
#include <initializer_list>
#include <span>

#include "tank/detail/tick_arithmetic.hpp"
#include "tank/tick_status.hpp"

namespace etank::tank::detail {

class FaultLatch {
 public:
  bool closed() const noexcept { return cause_ != TickStatus::ok; }
  /// The first fault since the last reopen(); ok while open.
  TickStatus cause() const noexcept { return cause_; }
  /// Faults latched since construction: reopen() keeps it, so a controller that resets its tank every
  /// episode still sees how often it faulted.
  std::uint64_t count() const noexcept { return count_; }
  /// Closes the latch on `fault` (a fault_* status other than fault_latched). \return fault, for the caller
  /// to return.
  TickStatus latch(TickStatus fault) noexcept {
    cause_ = fault;
    ++count_;
    return fault;
  }
  void reopen() noexcept { cause_ = TickStatus::ok; }

 private:
  TickStatus cause_ = TickStatus::ok;
  std::uint64_t count_ = 0;
};

/// One input of a tick and the fault it stands for when it holds a NaN or an infinity.
struct TickInput {
  std::span<const double> values;
  TickStatus fault_if_not_finite;
};

/// The fault of a tick whose sum (wᵀq̇ or wᵀΔq) came out non-finite or beyond 2⁶² J: that of the first input,
/// in the order given, with a non-finite entry; fault_overflow when every input is finite (the sum itself
/// overflowed). Looks at the entries one by one: the rare path only.
inline TickStatus classify_fault(std::initializer_list<TickInput> inputs) noexcept {
  for (const TickInput& input : inputs) {
    if (!all_finite(input.values)) return input.fault_if_not_finite;
  }
  return TickStatus::fault_overflow;
}

}  // namespace etank::tank::detail
