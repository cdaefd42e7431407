#pragma once
// Truncates the episode after max_steps agent steps (Gymnasium: truncated = the time limit, not a terminal
// state, so a learner still bootstraps from the last observation).
#include "wrappers/wrapper.hpp"

namespace etank::wrappers {

class TimeLimit final : public EnvWrapper {
 public:
  TimeLimit(std::unique_ptr<core::Env> inner, int max_steps);  // max_steps >= 1
  core::ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override;
  core::StepResult step(std::span<const double> action) override;

 private:
  int max_steps_;
  int elapsed_steps_ = 0;
};

}  // namespace etank::wrappers
