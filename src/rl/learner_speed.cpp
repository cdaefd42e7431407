#include "rl/learner_speed.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <time.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <functional>
#include <memory>

#include "rl/blas_gemm.hpp"
#include "rl/fused_sac.hpp"
#include "rl/sac_reference.hpp"

namespace etank::rl {
namespace {

// The learning rates of the timed updates: small, so that hundreds of steps on one fixed batch stay far from
// divergence (the time of a step does not depend on the rate).
constexpr double kActorLr = 1e-4, kCriticLr = 1e-4;

// Replay capacity of the training measurement: more than any run of it collects, so that it never wraps.
constexpr std::size_t kTrainingBufferCapacity = 100000;

double cpu_now_ms() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

double wall_now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Something timed: one call is one unit (one update, one replayed update's products, one env step).
struct Timed {
  std::function<void()> unit;
  RepetitionTimes* times;
};

void time_repetition(const Timed& timed, int units) {
  const double wall_start = wall_now_ms(), cpu_start = cpu_now_ms();
  for (int i = 0; i < units; ++i) timed.unit();
  const double cpu_end = cpu_now_ms(), wall_end = wall_now_ms();
  RepetitionTimes& times = *timed.times;
  if (times.wall_ms.empty()) times.first_start_ms = wall_start;
  times.last_end_ms = wall_end;
  times.wall_ms.push_back((wall_end - wall_start) / units);
  times.cpu_ms.push_back((cpu_end - cpu_start) / units);
}

// Warm-up of every kind first, then the repetitions interleaved kind by kind.
void run_interleaved(const std::vector<Timed>& kinds, const LearnerSpeedOptions& options) {
  for (const Timed& timed : kinds)
    for (int i = 0; i < options.warmup_updates; ++i) timed.unit();
  for (int r = 0; r < options.repetitions; ++r)
    for (const Timed& timed : kinds) time_repetition(timed, options.updates_per_repetition);
}

SacSettings speed_settings(const LearnerSpeedOptions& options, std::size_t observation_size, std::size_t action_size) {
  return sac_settings(speed_config(options, config::LearnerKind::fused), observation_size, action_size);
}

}  // namespace

config::TrainConfig speed_config(const LearnerSpeedOptions& options, config::LearnerKind learner) {
  config::TrainConfig config;
  config.sac.learner = learner;
  config.sac.batch_size = static_cast<int>(options.batch_size);
  config.sac.hidden_layers = options.hidden_layers;
  config.run.seed = options.seed;
  return config;
}

void fill_random_batch(SacBatch& batch, std::uint64_t seed) {
  torch::NoGradGuard no_grad;
  auto generator = at::make_generator<at::CPUGeneratorImpl>(seed);
  batch.observations.normal_(0.0, 1.0, generator);
  batch.actions.uniform_(-1.0, 1.0, generator);
  batch.rewards.uniform_(0.0, 1.0, generator);
  batch.continues.fill_(1.0f);
}

TrainingStepper::TrainingStepper(const config::TrainConfig& config, core::Env& env, std::uint64_t seed,
                                 std::size_t prefill_steps)
    : env_(env),
      agent_(config, env.spec().observation_size, env.spec().action_size, seed),
      buffer_(std::max(kTrainingBufferCapacity, prefill_steps + 1), env.spec().observation_size,
              env.spec().action_size),
      explore_rng_(seed + 1),
      sample_rng_(seed + 2),
      observation_(env.spec().observation_size),
      next_observation_(env.spec().observation_size),
      action_(env.spec().action_size),
      actor_lr_(config.sac.actor_lr),
      critic_lr_(config.sac.critic_lr) {
  const auto reset = env_.reset(seed);
  observation_.assign(reset.observation.begin(), reset.observation.end());
  agent_.observations().update(observation_);
  agent_.reset_exploration(explore_rng_);
  for (std::size_t i = 0; i < prefill_steps; ++i) step(false);
}

void TrainingStepper::step(bool with_update) {
  agent_.act(observation_, action_, /*deterministic=*/false, explore_rng_);
  const core::StepResult result = env_.step(action_);
  const bool episode_over = result.terminated || result.truncated;
  next_observation_.assign(result.observation.begin(), result.observation.end());
  buffer_.add({observation_, action_, result.reward, next_observation_, result.terminated, result.truncated});
  agent_.observations().update(next_observation_);
  agent_.rewards().update(result.reward, episode_over);
  observation_.swap(next_observation_);
  if (episode_over) {
    const auto reset = env_.reset();
    observation_.assign(reset.observation.begin(), reset.observation.end());
    agent_.observations().update(observation_);
    agent_.reset_exploration(explore_rng_);  // gSDE: a new exploration matrix per episode
  }
  if (!with_update) return;
  buffer_.sample(sample_rng_, agent_.learner().batch(), agent_.observations(), agent_.rewards());
  agent_.learner().update(actor_lr_, critic_lr_);
}

TimeSummary summarize(std::span<const double> values) {
  assert(!values.empty());
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  return {median, sorted.front(), sorted.back()};
}

LearnerSpeed measure_learner_speed(const LearnerSpeedOptions& options, core::Env& env) {
  const std::size_t observation_size = env.spec().observation_size, action_size = env.spec().action_size;
  const SacSettings settings = speed_settings(options, observation_size, action_size);
  LearnerSpeed speed;

  FusedSacLearner fused(settings, options.seed);
  fill_random_batch(fused.batch_tensors(), options.seed + 3);

  // The floor: its own learner, so that replaying products into its buffers never touches the timed one's.
  FusedSacLearner floor_learner(settings, options.seed);
  fill_random_batch(floor_learner.batch_tensors(), options.seed + 3);
  const std::vector<GemmCall> products = floor_learner.record_update_products(kActorLr, kCriticLr);
  speed.gemm_calls_per_update = products.size();
  speed.gemm_gflop_per_update = flops_of(products) * 1e-9;

  SacLearner autograd(settings, options.seed);
  fill_random_batch(autograd.batch_tensors(), options.seed + 3);
  // The plain loop starts from the autograd learner's initial parameters and trains on its batch; its noise is
  // drawn into one preallocated tensor, as the fused learner draws its own.
  ReferenceSac plain(autograd);
  auto plain_generator = at::make_generator<at::CPUGeneratorImpl>(options.seed + 5);
  torch::Tensor plain_noise = torch::empty(autograd.noise_shape());

  TrainingStepper training(speed_config(options, config::LearnerKind::fused), env, options.seed,
                           static_cast<std::size_t>(options.batch_size));

  run_interleaved(
      {
          {[&] { fused.update(kActorLr, kCriticLr); }, &speed.fused_update},
          {[&] { replay(floor_learner.gemm(), products); }, &speed.gemm_floor},
          {[&] { autograd.update(kActorLr, kCriticLr); }, &speed.autograd_update},
          {[&] {
             {
               torch::NoGradGuard no_grad;
               plain_noise.normal_(0.0, 1.0, plain_generator);
             }
             plain.update_with_noise(autograd.batch_tensors(), plain_noise, kActorLr, kCriticLr);
           },
           &speed.plain_loop},
          {[&] { training.step(/*with_update=*/true); }, &speed.training_step},
      },
      options);
  return speed;
}

RepetitionTimes measure_fused_update(const LearnerSpeedOptions& options, std::size_t observation_size,
                                     std::size_t action_size) {
  FusedSacLearner fused(speed_settings(options, observation_size, action_size), options.seed);
  fill_random_batch(fused.batch_tensors(), options.seed + 3);
  RepetitionTimes times;
  run_interleaved({{[&] { fused.update(kActorLr, kCriticLr); }, &times}}, options);
  return times;
}

}  // namespace etank::rl
