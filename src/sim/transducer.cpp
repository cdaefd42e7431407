#include "sim/transducer.hpp"

#include <algorithm>
#include <cassert>

namespace etank::sim {

void IdentityTransducer::compute_controls(const mjModel& model, const mjData& data,
                                          std::span<const double> action, std::span<double> ctrl) {
  (void)model;
  (void)data;
  assert(action.size() == actuator_count_ && ctrl.size() == actuator_count_);
  std::copy(action.begin(), action.end(), ctrl.begin());
}

}  // namespace etank::sim
