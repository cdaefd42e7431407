#include "rl/policy_evaluation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "io/seeds.hpp"

namespace etank::rl {

namespace {

// Runs the plan's episodes; before_act(observation) may change what the agent normalises with.
template <class BeforeAct>
EvaluationScore run_deterministic_episodes(SacAgent& agent, core::Env& env, const EvaluationPlan& plan,
                                           const DivergenceGuard& guard, BeforeAct before_act) {
  std::mt19937_64 unused(0);  // a deterministic action draws nothing from it
  std::vector<double> observation(agent.observation_size()), action(agent.action_size());
  const auto& names = env.spec().metric_names;
  const auto success_metric = std::find(names.begin(), names.end(), "success");
  const bool has_success = success_metric != names.end();
  const std::size_t success_index = static_cast<std::size_t>(success_metric - names.begin());
  double total = 0.0;
  int successes = 0;
  for (int episode = 0; episode < plan.episodes; ++episode) {
    bool succeeded = false;
    const auto reset = env.reset(io::derive_seed(plan.seed, static_cast<std::uint64_t>(episode)));
    observation.assign(reset.observation.begin(), reset.observation.end());
    for (int step = 0; step < plan.episode_steps; ++step) {
      const auto where = [&] {
        return fmt::format("the evaluation after epoch {}, episode {}, step {}", plan.after_epoch, episode + 1,
                           step + 1);
      };
      before_act(observation);
      agent.act(observation, action, /*deterministic=*/true, unused);
      guard.check_values(where, "the policy's action", action);
      const auto result = env.step(action);
      guard.check_reward(where, result.reward);
      total += result.reward;
      if (has_success && success_index < result.info.metrics.size()) succeeded |= result.info.metrics[success_index] > 0.0;
      observation.assign(result.observation.begin(), result.observation.end());
      if (result.terminated || result.truncated) break;
    }
    successes += succeeded ? 1 : 0;
  }
  const double success_rate =
      has_success ? static_cast<double>(successes) / plan.episodes : std::numeric_limits<double>::quiet_NaN();
  return {total / plan.episodes, success_rate};
}

}  // namespace

EvaluationScore deterministic_evaluation(SacAgent& agent, core::Env& env, const EvaluationPlan& plan,
                                         const DivergenceGuard& guard) {
  return run_deterministic_episodes(agent, env, plan, guard, [](const std::vector<double>&) {});
}

EvaluationScore deterministic_evaluation_with_own_statistics(SacAgent& agent, core::Env& env,
                                                             const EvaluationPlan& plan, const DivergenceGuard& guard,
                                                             RunningMeanStd& own_statistics) {
  RunningMeanStd& statistics = agent.observations().stats();
  const RunningMeanStd training = statistics;
  const EvaluationScore score = run_deterministic_episodes(agent, env, plan, guard, [&](const std::vector<double>& o) {
    own_statistics.update(o);
    statistics = own_statistics;
  });
  statistics = training;
  return score;
}

}  // namespace etank::rl
