#include "rl/policy_evaluation.hpp"

#include <fmt/format.h>

#include <random>
#include <vector>

#include "io/seeds.hpp"

namespace etank::rl {

double mean_deterministic_return(SacAgent& agent, core::Env& env, const EvaluationPlan& plan,
                                 const DivergenceGuard& guard) {
  std::mt19937_64 unused(0);  // a deterministic action draws nothing from it
  std::vector<double> observation(agent.observation_size()), action(agent.action_size());
  double total = 0.0;
  for (int episode = 0; episode < plan.episodes; ++episode) {
    const auto reset = env.reset(io::derive_seed(plan.seed, static_cast<std::uint64_t>(episode)));
    observation.assign(reset.observation.begin(), reset.observation.end());
    for (int step = 0; step < plan.episode_steps; ++step) {
      const auto where = [&] {
        return fmt::format("the evaluation after epoch {}, episode {}, step {}", plan.after_epoch, episode + 1,
                           step + 1);
      };
      agent.act(observation, action, /*deterministic=*/true, unused);
      guard.check_values(where, "the policy's action", action);
      const auto result = env.step(action);
      guard.check_reward(where, result.reward);
      total += result.reward;
      observation.assign(result.observation.begin(), result.observation.end());
      if (result.terminated || result.truncated) break;
    }
  }
  return total / plan.episodes;
}

}  // namespace etank::rl
