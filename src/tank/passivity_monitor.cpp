#include "tank/passivity_monitor.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace etank::tank {

PassivityMonitor::PassivityMonitor(double tolerance_j)
    : tolerance_j_(tolerance_j), max_residual_j_(-std::numeric_limits<double>::infinity()) {
  if (!std::isfinite(tolerance_j) || tolerance_j < 0.0) {
    throw std::invalid_argument("passivity tolerance " + std::to_string(tolerance_j) +
                                " J must be finite and >= 0");
  }
}

double PassivityMonitor::record(double storage_before_j, double storage_after_j, double port_work_j) {
  const double residual_j = (storage_after_j - storage_before_j) - port_work_j;
  // A NaN residual must never pass silently as "no violation": it counts as one and sticks in the maximum.
  if (std::isnan(residual_j) || residual_j > max_residual_j_) {
    if (!std::isnan(max_residual_j_)) max_residual_j_ = residual_j;
  }
  if (!(residual_j <= tolerance_j_)) ++violations_;
  ++steps_;
  return residual_j;
}

void PassivityMonitor::reset() {
  max_residual_j_ = -std::numeric_limits<double>::infinity();
  violations_ = 0;
  steps_ = 0;
}

}  // namespace etank::tank
