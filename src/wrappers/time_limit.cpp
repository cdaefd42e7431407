#include "wrappers/time_limit.hpp"

#include <cassert>

namespace etank::wrappers {

TimeLimit::TimeLimit(std::unique_ptr<core::Env> inner, int max_steps)
    : EnvWrapper(std::move(inner)), max_steps_(max_steps) {
  assert(max_steps_ >= 1);
}

core::ResetResult TimeLimit::reset(std::optional<std::uint64_t> seed) {
  elapsed_steps_ = 0;
  return inner_->reset(seed);
}

core::StepResult TimeLimit::step(std::span<const double> action) {
  core::StepResult result = inner_->step(action);
  ++elapsed_steps_;
  if (elapsed_steps_ >= max_steps_) result.truncated = true;
  return result;
}

}  // namespace etank::wrappers
