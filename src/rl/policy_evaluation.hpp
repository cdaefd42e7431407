#pragma once
// The trainer's periodic evaluation (SB3's EvalCallback): deterministic episodes of the policy as it would be
// evaluated, on an environment of their own, scored by their mean undiscounted return.
#include <cstdint>

#include "core/env.hpp"
#include "io/seeds.hpp"
#include "rl/agent.hpp"
#include "rl/divergence_guard.hpp"

namespace etank::rl {

struct EvaluationPlan {
  int episodes = 1;
  int episode_steps = 500;  // an episode also ends when the environment terminates or truncates it
  std::uint64_t seed = 0;   // episode i resets with io::derive_seed(seed, i)
  int after_epoch = 0;      // named in the error of a non-finite action or reward
};

/// The seed of the periodic evaluation after `epoch` (1-based) of a run seeded `run_seed`: the trainer's and
/// every replay of it (rl/evaluation_replay.hpp) take it from here.
inline std::uint64_t periodic_evaluation_seed(std::uint64_t run_seed, int epoch) {
  return io::derive_seed(run_seed, 100 + static_cast<std::uint64_t>(epoch));
}

struct EvaluationScore {
  double mean_return = 0.0;  // undiscounted return per episode
  // Fraction of the episodes in which the task's "success" metric was > 0 at any step (rlkit's
  // success_any_step); NaN for a task without that metric.
  double success_rate = 0.0;
};

/// The agent acts deterministically and draws no random number. \throws DivergenceGuard's error naming the
/// epoch, episode and step of a non-finite action or reward.
EvaluationScore deterministic_evaluation(SacAgent& agent, core::Env& env, const EvaluationPlan& plan,
                                         const DivergenceGuard& guard);

/// The same, with the observations normalised by `own_statistics` instead of the agent's training
/// statistics, each observation added to them before it is normalised (SB3's VecNormalize in training mode
/// on an evaluation environment of its own). The agent's statistics are restored before returning.
EvaluationScore deterministic_evaluation_with_own_statistics(SacAgent& agent, core::Env& env,
                                                             const EvaluationPlan& plan, const DivergenceGuard& guard,
                                                             RunningMeanStd& own_statistics);

}  // namespace etank::rl
