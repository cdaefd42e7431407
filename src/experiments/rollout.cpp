#include "experiments/rollout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "io/error.hpp"
#include "io/seeds.hpp"
#include "runtime/interrupt.hpp"

namespace etank::experiments {
namespace {

void check_action(std::span<const double> action, const RolloutOptions& options, int episode, int step) {
  for (std::size_t i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i])) {
      throw UserError(
          fmt::format("policy '{}' produced a non-finite action at episode {}, step {}: "
                      "component {} is {}",
                      options.policy_name, episode, step, i, action[i]));
    }
  }
}

// Any Env, not only MuJoCo's: a NaN observation or reward would otherwise reach the policy and the books.
// step < 0 names the episode's reset. Formats only on failure (this runs every step).
void check_env_outputs(std::span<const double> observation, double reward, const std::string& env_name,
                       int episode, int step) {
  auto when = [&] {
    return step < 0 ? fmt::format("episode {}, reset", episode) : fmt::format("episode {}, step {}", episode, step);
  };
  for (std::size_t i = 0; i < observation.size(); ++i) {
    if (!std::isfinite(observation[i])) {
      throw UserError(fmt::format("environment '{}' returned a non-finite observation at {}: component {} is {}",
                                  env_name, when(), i, observation[i]));
    }
  }
  if (!std::isfinite(reward)) {
    throw UserError(fmt::format("environment '{}' returned a non-finite reward at {}: {}", env_name, when(), reward));
  }
}

// Accumulates one episode's record from the steps as they come.
class EpisodeBooks {
 public:
  EpisodeBooks(int episode, std::uint64_t seed, std::size_t metric_count, const core::StepInfo& reset_info) {
    record_.episode = episode;
    record_.port_energy_spent_j.assign(reset_info.tank_port_spent_j.begin(), reset_info.tank_port_spent_j.end());
    record_.seed = seed;
    record_.tank_final_j = reset_info.tank_level_j;
    record_.max_passivity_residual_j = -std::numeric_limits<double>::infinity();
    record_.max_mech_energy_j = reset_info.mech_energy_j;
    metric_sums_.assign(metric_count, 0.0);
  }

  void add(const core::StepResult& step) {
    const core::StepInfo& info = step.info;
    record_.return_sum += step.reward;
    record_.energy_spent_j = info.energy_spent_j;
    std::copy(info.tank_port_spent_j.begin(), info.tank_port_spent_j.end(), record_.port_energy_spent_j.begin());
    record_.tank_final_j = info.tank_level_j;
    if (info.tank_depleted && !record_.depleted) {
      record_.depleted = true;
      record_.depletion_step = record_.steps;
    }
    // NaN (not measured) propagates on purpose: std::max would silently drop it.
    const double residual = info.passivity_residual_j;
    if (std::isnan(residual) || residual > record_.max_passivity_residual_j) {
      record_.max_passivity_residual_j = residual;
    }
    record_.max_mech_energy_j = std::max(record_.max_mech_energy_j, info.mech_energy_j);
    for (std::size_t m = 0; m < metric_sums_.size(); ++m) metric_sums_[m] += info.metrics[m];
    record_.terminated = step.terminated;
    record_.truncated = step.truncated;
    ++record_.steps;
  }

  EpisodeRecord finish() {
    record_.metric_means.resize(metric_sums_.size());
    for (std::size_t m = 0; m < metric_sums_.size(); ++m) {
      record_.metric_means[m] = record_.steps > 0 ? metric_sums_[m] / record_.steps : 0.0;
    }
    return record_;
  }

  int steps() const { return record_.steps; }

 private:
  EpisodeRecord record_;
  std::vector<double> metric_sums_;
};

}  // namespace

std::uint64_t episode_seed(std::uint64_t base_seed, int episode) {
  return io::splitmix64(base_seed + static_cast<std::uint64_t>(episode));
}

std::uint64_t policy_seed(std::uint64_t episode_seed) { return io::splitmix64(episode_seed ^ 0x5DEECE66Dull); }

RolloutResult run_rollout(core::Env& env, core::Policy& policy, const RolloutOptions& options) {
  const core::EnvSpec& spec = env.spec();
  if (policy.action_size() != spec.action_size) {
    throw UserError(fmt::format("policy '{}' has {} action dimensions, environment '{}' expects {}",
                                options.policy_name, policy.action_size(), spec.name, spec.action_size));
  }
  assert(spec.max_episode_steps > 0);
  RolloutResult result;
  result.metric_names = spec.metric_names;
  result.tank_port_names = spec.tank_port_names;
  std::vector<double> action(spec.action_size);
  for (int episode = 0; episode < options.episodes; ++episode) {
    const std::uint64_t seed = episode_seed(options.seed, episode);
    policy.reset(policy_seed(seed));
    const core::ResetResult reset = env.reset(seed);
    EpisodeBooks books(episode, seed, spec.metric_names.size(), reset.info);
    std::span<const double> observation = reset.observation;
    check_env_outputs(observation, 0.0, spec.name, episode, -1);
    if (options.step_sink != nullptr) options.step_sink->on_reset(episode, reset);
    bool done = false;
    while (!done) {
      if (options.stop_requested && options.stop_requested())
        throw runtime::Interrupted(fmt::format("at episode {}, step {}", episode + 1, books.steps() + 1));
      policy.act(observation, action);
      check_action(action, options, episode, books.steps());
      const core::StepResult step = env.step(action);
      check_env_outputs(step.observation, step.reward, spec.name, episode, books.steps());
      if (options.step_sink != nullptr) {
        const StepRecord record{episode, books.steps(), (books.steps() + 1) * spec.control_dt_s, step.reward,
                                &step.info};
        options.step_sink->on_step(record);
      }
      books.add(step);
      observation = step.observation;
      done = step.terminated || step.truncated;
    }
    result.episodes.push_back(books.finish());
    if (options.on_episode_done) options.on_episode_done(result.episodes.back(), options.episodes);
  }
  return result;
}

RolloutSummary summarize(const RolloutResult& result) {
  assert(!result.episodes.empty());
  RolloutSummary summary;
  const auto& episodes = result.episodes;
  summary.episodes = static_cast<int>(episodes.size());
  summary.max_return = -std::numeric_limits<double>::infinity();
  summary.min_return = std::numeric_limits<double>::infinity();
  summary.max_passivity_residual_j = -std::numeric_limits<double>::infinity();
  summary.metric_means.assign(result.metric_names.size(), 0.0);
  summary.port_max_energy_spent_j.assign(result.tank_port_names.size(), 0.0);
  summary.port_mean_energy_spent_j.assign(result.tank_port_names.size(), 0.0);
  for (const EpisodeRecord& e : episodes) {
    summary.mean_return += e.return_sum / summary.episodes;
    summary.max_return = std::max(summary.max_return, e.return_sum);
    summary.min_return = std::min(summary.min_return, e.return_sum);
    summary.mean_steps += static_cast<double>(e.steps) / summary.episodes;
    summary.task_energy_j = std::max(summary.task_energy_j, e.energy_spent_j);
    summary.mean_energy_spent_j += e.energy_spent_j / summary.episodes;
    for (std::size_t p = 0; p < summary.port_mean_energy_spent_j.size(); ++p) {
      summary.port_max_energy_spent_j[p] = std::max(summary.port_max_energy_spent_j[p], e.port_energy_spent_j[p]);
      summary.port_mean_energy_spent_j[p] += e.port_energy_spent_j[p] / summary.episodes;
    }
    summary.depletions += e.depleted;
    summary.terminations += e.terminated;
    summary.truncations += e.truncated;
    if (std::isnan(e.max_passivity_residual_j) ||
        e.max_passivity_residual_j > summary.max_passivity_residual_j) {
      summary.max_passivity_residual_j = e.max_passivity_residual_j;
    }
    for (std::size_t m = 0; m < summary.metric_means.size(); ++m) {
      summary.metric_means[m] += e.metric_means[m] / summary.episodes;
    }
  }
  return summary;
}

}  // namespace etank::experiments
