#pragma once
// For tests of a tank's arithmetic rather than of its faults: the tick's status must say the call did its
// work (a failed expectation otherwise), and the test reads what it computed as before.
#include <gtest/gtest.h>

#include <ostream>

#include "tank/tick_status.hpp"

namespace etank::tank {

/// gtest prints a status by its name.
inline void PrintTo(TickStatus status, std::ostream* os) { *os << to_string(status); }

/// The energy an update booked [J]; a failed expectation unless its status is ok.
inline double energy_of(const TankUpdate& update) {
  EXPECT_EQ(update.status, TickStatus::ok);
  return update.energy_j;
}

/// Whether a gate passed torque (ok) rather than none (depleted); a failed expectation on a fault.
inline bool passed(TickStatus status) {
  EXPECT_FALSE(is_fault(status)) << to_string(status);
  return status == TickStatus::ok;
}

}  // namespace etank::tank
