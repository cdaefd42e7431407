#pragma once
// The trainer's periodic evaluation (SB3's EvalCallback): deterministic episodes of the policy as it would be
// evaluated, on an environment of their own, scored by their mean undiscounted return.
#include <cstdint>

#include "core/env.hpp"
#include "rl/agent.hpp"
#include "rl/divergence_guard.hpp"

namespace etank::rl {

struct EvaluationPlan {
  int episodes = 1;
  int episode_steps = 500;  // an episode also ends when the environment terminates or truncates it
  std::uint64_t seed = 0;   // episode i resets with io::derive_seed(seed, i)
  int after_epoch = 0;      // named in the error of a non-finite action or reward
};

/// Mean return per episode. The agent acts deterministically and draws no random number. \throws
/// DivergenceGuard's error naming the epoch, episode and step of a non-finite action or reward.
double mean_deterministic_return(SacAgent& agent, core::Env& env, const EvaluationPlan& plan,
                                 const DivergenceGuard& guard);

}  // namespace etank::rl
