#pragma once
// How fast the SAC learners are on this machine, measured in one process so that their ratios share its
// state (load, BLAS kernel, threads): the fused update, its GEMM floor (exactly the matrix products of one
// fused update replayed: same shapes, transposes, buffers, BLAS and threads), the autograd learner's update,
// the plain libtorch loop of the same maths (ReferenceSac), and training at one update per env step (the
// fused learner on a real environment with replay sampling). `etank bench learner` prints these figures;
// bench/rl_bench.cpp times the same pieces under Google Benchmark and builds them with the helpers below.
//
// Every measurement is `repetitions` repetitions of `updates_per_repetition` units (updates, or env steps)
// after a warm-up. The repetitions of the different kinds are interleaved (fused, floor, autograd, plain,
// training, then again), so that a change of the machine's load while it runs falls on all kinds alike.
// Times are recorded twice: wall (steady clock) and the process's CPU time (all its threads, OpenBLAS's
// included). On a loaded machine a process waits for a core, so the wall time grows with the load while the
// CPU time shows the work done.
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "config/train_config.hpp"
#include "core/env.hpp"
#include "rl/agent.hpp"
#include "rl/replay_buffer.hpp"
#include "rl/sac.hpp"

namespace etank::rl {

struct LearnerSpeedOptions {
  std::int64_t batch_size = 256;              // transitions per update
  std::vector<int> hidden_layers = {256, 256};  // actor and both critics
  int repetitions = 5;
  int updates_per_repetition = 50;            // units (updates or env steps) timed per repetition
  int warmup_updates = 3;                     // untimed, before the first repetition of each kind
  std::uint64_t seed = 0;                     // learners' initial parameters and noise, replay sampling
};

// Table I's training configuration (defaults: gSDE, normalisation) at these sizes, with this learner.
config::TrainConfig speed_config(const LearnerSpeedOptions& options, config::LearnerKind learner);

// A fixed batch drawn from `seed`: observations ~ N(0, 1), actions ~ U(−1, 1), rewards ~ U(0, 1), nothing
// terminated. The update timings train on it again and again (no replay sampling: that is the training rate's).
void fill_random_batch(SacBatch& batch, std::uint64_t seed);

// One training loop step as rl/trainer.cpp makes it, on an environment the caller owns: act (stochastic, the
// agent's batch-1 path), env step, replay insert, normaliser updates, reset at an episode's end; with an
// update, replay sampling into the learner's batch and one gradient step.
class TrainingStepper {
 public:
  // Fills the replay buffer with `prefill_steps` collected steps (no update) so that sampling has data.
  TrainingStepper(const config::TrainConfig& config, core::Env& env, std::uint64_t seed, std::size_t prefill_steps);
  void step(bool with_update);
  SacAgent& agent() { return agent_; }
  const ReplayBuffer& buffer() const { return buffer_; }

 private:
  core::Env& env_;
  SacAgent agent_;
  ReplayBuffer buffer_;
  std::mt19937_64 explore_rng_, sample_rng_;
  std::vector<double> observation_, next_observation_, action_;
  double actor_lr_, critic_lr_;
};

// Per repetition: time of one unit (ms per update or per env step), wall and process CPU, and where on the
// steady clock the repetitions ran (ms since the clock's epoch: CLOCK_MONOTONIC, the same for every process
// on the machine, so that two processes' windows can be compared).
struct RepetitionTimes {
  std::vector<double> wall_ms, cpu_ms;
  double first_start_ms = 0.0, last_end_ms = 0.0;
};

struct TimeSummary {
  double median = 0.0, min = 0.0, max = 0.0;
  double spread() const { return max / min; }  // max/min over the repetitions
};
TimeSummary summarize(std::span<const double> values);  // `values` not empty

struct LearnerSpeed {
  RepetitionTimes fused_update, gemm_floor, autograd_update, plain_loop, training_step;
  std::size_t gemm_calls_per_update = 0;
  double gemm_gflop_per_update = 0.0;
};

// All five measurements, interleaved. `env` runs the training steps; its sizes are the learners'.
LearnerSpeed measure_learner_speed(const LearnerSpeedOptions& options, core::Env& env);

// The fused update alone (what each of several processes side by side measures), for a learner of these sizes.
RepetitionTimes measure_fused_update(const LearnerSpeedOptions& options, std::size_t observation_size,
                                     std::size_t action_size);

}  // namespace etank::rl
