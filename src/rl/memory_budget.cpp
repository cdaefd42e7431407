#include "rl/memory_budget.hpp"

#include <fmt/format.h>

#include <numeric>

#include "io/error.hpp"

namespace etank::rl {

namespace {

std::uint64_t bytes_per_transition(std::size_t observation_size, std::size_t action_size) {
  return (2 * observation_size + action_size + 1) * sizeof(float) + 2;  // as ReplayBuffer stores them
}

}  // namespace

TrainingMemory training_memory(const config::TrainConfig& config, std::size_t observation_size,
                               std::size_t action_size) {
  TrainingMemory memory;
  const auto capacity = static_cast<std::uint64_t>(std::max<std::int64_t>(config.sac.buffer_capacity, 0));
  memory.buffer_bytes = capacity * bytes_per_transition(observation_size, action_size);
  if (config.run.buffer_checkpoint) memory.checkpoint_bytes = memory.buffer_bytes;
  const auto batch = static_cast<std::uint64_t>(std::max(config.sac.batch_size, 0));
  const std::uint64_t hidden_units =
      std::accumulate(config.sac.hidden_layers.begin(), config.sac.hidden_layers.end(), std::uint64_t{0});
  memory.batch_bytes = batch * ((2 * observation_size + action_size + 2) + 16 * hidden_units) * sizeof(float);
  return memory;
}

void check_training_memory(const config::TrainConfig& config, std::size_t observation_size, std::size_t action_size,
                           const runtime::MemoryAvailable& available) {
  const TrainingMemory need = training_memory(config, observation_size, action_size);
  if (!available.known || need.total() <= available.bytes) return;
  const std::uint64_t per_transition =
      bytes_per_transition(observation_size, action_size) * (config.run.buffer_checkpoint ? 2 : 1);
  const std::uint64_t room = available.bytes > need.batch_bytes ? available.bytes - need.batch_bytes : 0;
  const std::string checkpoint =
      need.checkpoint_bytes > 0 ? fmt::format(" + {} to checkpoint it (run.buffer_checkpoint)",
                                              runtime::format_bytes(need.checkpoint_bytes))
                                : std::string();
  throw UserError(fmt::format(
      "training needs about {} of memory (replay buffer: sac.buffer_capacity = {} transitions of {} bytes = {}{}; "
      "batch of {}: {}), but only {} is available ({}): lower sac.buffer_capacity to at most {} or give the run "
      "more memory",
      runtime::format_bytes(need.total()), config.sac.buffer_capacity, bytes_per_transition(observation_size, action_size),
      runtime::format_bytes(need.buffer_bytes), checkpoint, config.sac.batch_size, runtime::format_bytes(need.batch_bytes),
      runtime::format_bytes(available.bytes), available.source, room / per_transition));
}

}  // namespace etank::rl
