#pragma once
// What a training run will hold in memory, estimated from its configuration before anything is allocated,
// and the check that it fits in what the process may take (runtime/memory.hpp): a replay buffer that cannot
// fit is refused with the figures before training starts, not an OOM kill an hour in.
//   replay buffer      capacity × (2 observations + action + reward as float32, 2 flag bytes), allocated at start
//   its checkpoint     one serialised copy more while checkpoints/latest is written or read (run.buffer_checkpoint)
//   batch              sac.batch_size transitions as float32 tensors, and the networks' activations for them
//                      (actor, two critics and their targets, forward and backward: ~16 per hidden unit)
#include <cstdint>
#include <string>

#include "config/train_config.hpp"
#include "runtime/memory.hpp"

namespace etank::rl {

struct TrainingMemory {
  std::uint64_t buffer_bytes = 0, checkpoint_bytes = 0, batch_bytes = 0;
  std::uint64_t total() const { return buffer_bytes + checkpoint_bytes + batch_bytes; }
};

TrainingMemory training_memory(const config::TrainConfig& config, std::size_t observation_size,
                               std::size_t action_size);

// Throws UserError naming the estimate, its parts, what is available and where that figure comes from, when
// the estimate exceeds it. Nothing is checked when no source of the available memory could be read.
void check_training_memory(const config::TrainConfig& config, std::size_t observation_size, std::size_t action_size,
                           const runtime::MemoryAvailable& available = runtime::available_memory());

}  // namespace etank::rl
