#pragma once
// Checkpoints of a training run: one directory holding
//   learner.pt     the learner's tensors (parameters, targets, Adam moments, counters, generator), pickled
//   agent.json     normaliser statistics and the trainer's own state (epoch, counters, RNG, best score)
//   buffer.bin     the replay buffer (optional)
//   manifest.json  written last: format tag and, per file, its size and FNV-1a 64 checksum
// A directory is written beside its destination and swapped in by renames, so a kill leaves the old
// checkpoint or the new one; a failed write (a full disk) removes what it staged and leaves the old one.
// checkpoints/latest keeps one generation more as checkpoints/previous, moved there by the same swap, so
// that a damaged newest checkpoint (a bit flipped on disk, a file cut short by a copy) still leaves a
// complete one to resume from. Loading verifies the manifest first: a truncated or corrupted file is a
// CheckpointDamaged error naming it, never a crash or a silently wrong network.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/error.hpp"
#include "rl/agent.hpp"
#include "rl/replay_buffer.hpp"

namespace etank::rl {

inline constexpr const char* kCheckpointFormat = "etank-checkpoint-1";

// The checkpoint's files do not match its manifest (or there is no usable manifest): nothing of it was
// loaded, and an older checkpoint may be tried instead.
class CheckpointDamaged : public UserError {
 public:
  using UserError::UserError;
};

enum class KeepPrevious { no, yes };

// trainer_state: whatever the trainer needs to continue (stored in agent.json under "trainer"). With
// KeepPrevious::yes the checkpoint it replaces becomes previous_checkpoint(directory). Throws UserError naming
// the checkpoint, the file and the cause (e.g. "No space left on device") when a file cannot be written;
// the old checkpoint is then as it was and nothing staged is left behind.
void save_checkpoint(const std::filesystem::path& directory, const SacAgent& agent,
                     const nlohmann::json& trainer_state, const ReplayBuffer* buffer,
                     KeepPrevious keep_previous = KeepPrevious::no);

// The generation before `directory` (checkpoints/latest → checkpoints/previous).
std::filesystem::path previous_checkpoint(const std::filesystem::path& directory);

// Restores the agent (and the buffer when given and saved); returns the trainer state. Throws
// CheckpointDamaged for a missing directory or manifest, or a file whose size or checksum differs (then
// nothing was restored), and UserError for tensors of other shapes.
nlohmann::json load_checkpoint(const std::filesystem::path& directory, SacAgent& agent, ReplayBuffer* buffer);

// True when the checkpoint holds a replay buffer.
bool checkpoint_has_buffer(const std::filesystem::path& directory);

}  // namespace etank::rl
