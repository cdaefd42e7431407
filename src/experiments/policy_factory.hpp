#pragma once
// Policies by name, for every command that runs one (evaluate, task-energy, the studies):
//   zero                     a = 0
//   random                   a ~ U[-1, 1]^A, seeded (reseeded from each episode's seed)
//   constant:V[,V...]        one value for every action dimension, or one per dimension, each in [-1, 1]
//   sine:AMPLITUDE,FREQ_HZ   a = AMPLITUDE · sin(2π FREQ_HZ t) on every dimension, |AMPLITUDE| <= 1
// Later: runs/<dir> (a trained SAC run), torchscript:<file>, scripted:door.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "core/env.hpp"
#include "core/policy.hpp"

namespace etank::experiments {

// Throws UserError for an unknown name (listing the known forms) or bad parameters (naming them).
std::unique_ptr<core::Policy> make_policy(std::string_view spec, const core::EnvSpec& env, std::uint64_t seed);

}  // namespace etank::experiments
