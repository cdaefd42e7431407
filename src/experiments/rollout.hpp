#pragma once
// Runs a policy in an environment for N episodes and keeps the books: per-episode records (return, energy
// spent, tank, depletion, termination, passivity residual, task metrics) and, optionally, every step through
// a sink. Reused by `etank evaluate`, task-energy estimation and the studies.
//
// Seeds: episode i resets the environment with episode_seed(seed, i) and the policy with
// policy_seed(episode_seed(seed, i)), so episodes are independent of each other and of the episode count.
// Step indices are 0-based: step k takes s_k to s_{k+1}; its time is t = (k + 1) · control_dt.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/env.hpp"
#include "core/policy.hpp"

namespace etank::experiments {

std::uint64_t episode_seed(std::uint64_t base_seed, int episode);
std::uint64_t policy_seed(std::uint64_t episode_seed);

struct EpisodeRecord {
  int episode = 0;
  std::uint64_t seed = 0;
  int steps = 0;
  double return_sum = 0.0;      // undiscounted return
  double energy_spent_j = 0.0;  // ê_N
  std::vector<double> port_energy_spent_j;  // ê_N of each tank port (RolloutResult::tank_port_names)
  double tank_final_j = 0.0;    // e_N
  bool depleted = false;        // the tank was depleted at some step
  int depletion_step = -1;      // first step after which the tank was depleted, −1 if never
  bool terminated = false;
  bool truncated = false;
  double max_passivity_residual_j = 0.0;  // max_k r_k (NaN if the environment does not measure it)
  double max_mech_energy_j = 0.0;         // max_k E_k, reset state included
  std::vector<double> metric_means;       // one per EnvSpec::metric_names, mean over the steps
};

// One agent step as the environment reported it; spans valid during the callback only.
struct StepRecord {
  int episode = 0;
  int step = 0;
  double t_s = 0.0;
  double reward = 0.0;
  const core::StepInfo* info = nullptr;
};

class StepSink {
 public:
  virtual ~StepSink() = default;
  // The episode's initial state, after the environment's reset (before its first step).
  virtual void on_reset(int episode, const core::ResetResult& reset) {
    (void)episode;
    (void)reset;
  }
  virtual void on_step(const StepRecord& record) = 0;
};

// Hands every call to each of several sinks, in order (e.g. steps.csv and a video).
class StepSinks final : public StepSink {
 public:
  explicit StepSinks(std::vector<StepSink*> sinks) : sinks_(std::move(sinks)) {}
  void on_reset(int episode, const core::ResetResult& reset) override {
    for (StepSink* sink : sinks_) sink->on_reset(episode, reset);
  }
  void on_step(const StepRecord& record) override {
    for (StepSink* sink : sinks_) sink->on_step(record);
  }

 private:
  std::vector<StepSink*> sinks_;
};

struct RolloutOptions {
  int episodes = 1;
  std::uint64_t seed = 0;
  std::string policy_name = "policy";  // for error messages
  StepSink* step_sink = nullptr;       // optional, not owned
  // Optional: called after each episode with its record and the episode total.
  std::function<void(const EpisodeRecord& record, int episodes_total)> on_episode_done;
  // Optional: polled before every step; when it returns true the rollout throws runtime::Interrupted.
  std::function<bool()> stop_requested;
};

struct RolloutResult {
  std::vector<std::string> metric_names;
  std::vector<std::string> tank_port_names;  // EnvSpec::tank_port_names: empty for the paper's single tank
  std::vector<EpisodeRecord> episodes;
};

// Throws UserError when the policy's action size does not match the environment, or when the policy
// produces a non-finite action, or the environment a non-finite observation or reward (naming the episode,
// step and component); runtime::Interrupted when options.stop_requested says so.
RolloutResult run_rollout(core::Env& env, core::Policy& policy, const RolloutOptions& options);

struct RolloutSummary {
  int episodes = 0;
  double mean_return = 0.0;
  double max_return = 0.0;
  double min_return = 0.0;
  double mean_steps = 0.0;
  double task_energy_j = 0.0;  // e* estimate: max energy_spent over the episodes
  double mean_energy_spent_j = 0.0;
  std::vector<double> port_max_energy_spent_j;   // per tank port: max over the episodes of its ê_N
  std::vector<double> port_mean_energy_spent_j;  // per tank port: mean ê_N
  int depletions = 0;
  int terminations = 0;
  int truncations = 0;
  double max_passivity_residual_j = 0.0;
  std::vector<double> metric_means;  // mean over episodes of the per-episode means
};
RolloutSummary summarize(const RolloutResult& result);  // result.episodes must not be empty

}  // namespace etank::experiments
