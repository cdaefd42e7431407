#pragma once
// A policy maps an observation to an action in [-1, 1]^A. Scripted controllers, SAC actors and TorchScript
// modules all implement this, so every command (evaluate, task-energy, reproduce) can run any of them.
#include <cstddef>
#include <cstdint>
#include <span>

namespace etank::core {

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::size_t action_size() const = 0;
  // Called at every episode start: stochastic policies reseed here, gSDE draws its noise matrix here.
  virtual void reset(std::uint64_t episode_seed) { (void)episode_seed; }
  // Writes the action for this observation; action.size() == action_size().
  virtual void act(std::span<const double> observation, std::span<double> action) = 0;
};

}  // namespace etank::core
