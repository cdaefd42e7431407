#pragma once
// A trained SAC actor as a Policy: `--policy runs/NAME` (the run's policy: its best or latest checkpoint, as
// the run's evaluation.policy says) or `--policy runs/NAME/checkpoints/latest` (a specific checkpoint). Deterministic by default (tanh of the
// mean, as in inference); stochastic draws gSDE's matrix at every reset.
#include <cstdint>
#include <filesystem>
#include <memory>

#include "core/env.hpp"
#include "core/policy.hpp"

namespace etank::rl {

// The run directory a checkpoint directory belongs to (the nearest one above it holding config.yaml).
std::filesystem::path run_of_checkpoint(const std::filesystem::path& checkpoint);

// True when path looks like a run directory (config.yaml + checkpoints/) or a checkpoint directory.
bool is_run_or_checkpoint(const std::filesystem::path& path);

// Throws UserError when the directory is not a run/checkpoint, its config or checkpoint is unreadable or
// corrupt, or its networks do not fit the environment's observation/action sizes.
std::unique_ptr<core::Policy> load_run_policy(const std::filesystem::path& path, const core::EnvSpec& env,
                                        std::uint64_t seed, bool deterministic = true);

}  // namespace etank::rl
