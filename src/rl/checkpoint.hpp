#pragma once
// Checkpoints of a training run: one directory holding
//   learner.pt     the learner's tensors (parameters, targets, Adam moments, counters, generator), pickled
//   agent.json     normaliser statistics and the trainer's own state (epoch, counters, RNG, best score)
//   buffer.bin     the replay buffer (optional)
//   manifest.json  written last: format tag and, per file, its size and FNV-1a 64 checksum
// A directory is written beside its destination and swapped in by renames, so a kill leaves the old
// checkpoint or the new one. Loading verifies the manifest first: a truncated or corrupted file is a
// UserError naming it, never a crash or a silently wrong network.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "rl/agent.hpp"
#include "rl/replay_buffer.hpp"

namespace etank::rl {

inline constexpr const char* kCheckpointFormat = "etank-checkpoint-1";

// trainer_state: whatever the trainer needs to continue (stored in agent.json under "trainer").
void save_checkpoint(const std::filesystem::path& directory, const SacAgent& agent,
                     const nlohmann::json& trainer_state, const ReplayBuffer* buffer);

// Restores the agent (and the buffer when given and saved); returns the trainer state. Throws UserError for
// a missing directory or manifest, a file whose size or checksum differs, or tensors of other shapes.
nlohmann::json load_checkpoint(const std::filesystem::path& directory, SacAgent& agent, ReplayBuffer* buffer);

// True when the checkpoint holds a replay buffer.
bool checkpoint_has_buffer(const std::filesystem::path& directory);

}  // namespace etank::rl
