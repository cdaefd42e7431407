// SAC speed on the Pendulum sizes (3 observations, 1 action), batch 256, [256, 256] networks:
//   SacUpdate        — the autograd learner (batched twin critic, frozen critic in the actor loss)
//   FusedUpdate      — the fused learner (sac.learner: fused): the same update, hand-written passes on flat buffers
//   FusedGemmFloor   — the fused update's matrix products alone, replayed exactly (same shapes, transposes,
//                      buffers, threads): the floor an update of this maths cannot go below on this BLAS
//   ReferenceUpdate  — the same maths as a plain libtorch loop (nn::Linear, autograd, optim::Adam)
//   ActorLatency     — one stochastic gSDE action for one observation (the collection hot path; 0 autograd, 1 fused)
//   CollectionStep   — Pendulum step + action + replay insert, no update
//   TrainingStep     — CollectionStep plus one gradient step: env steps/s when training 1 update per step
//                      (second argument: 0 autograd, 1 fused learner)
// The argument is the number of OpenBLAS threads (torch's intra-op pool stays at 1, see rl/threads.hpp).
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <random>

#include "config/train_config.hpp"
#include "rl/agent.hpp"
#include "rl/fused_sac.hpp"
#include "rl/learner_speed.hpp"
#include "rl/replay_buffer.hpp"
#include "rl/sac_reference.hpp"
#include "runtime/blas.hpp"
#ifdef ETANK_BENCH_WITH_SIM
#include "stack/registry.hpp"
#endif

namespace {

using namespace etank;

// The sizes and batch are rl/learner_speed's defaults, the ones `etank bench learner` measures.
const rl::LearnerSpeedOptions kPendulum{};

config::TrainConfig pendulum_config(config::LearnerKind learner = config::LearnerKind::autograd) {
  return rl::speed_config(kPendulum, learner);
}

void fill_batch(rl::SacBatch& batch) { rl::fill_random_batch(batch, 3); }

rl::SacSettings pendulum_settings() { return rl::sac_settings(pendulum_config(), 3, 1); }

void SacUpdate(benchmark::State& state) {
  runtime::set_blas_threads(static_cast<int>(state.range(0)));
  rl::SacLearner learner(pendulum_settings(), 0);
  fill_batch(learner.batch_tensors());
  for (auto _ : state) benchmark::DoNotOptimize(learner.update(1e-4, 1e-4));
}
BENCHMARK(SacUpdate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void FusedUpdate(benchmark::State& state) {
  runtime::set_blas_threads(static_cast<int>(state.range(0)));
  rl::FusedSacLearner learner(pendulum_settings(), 0);
  fill_batch(learner.batch_tensors());
  for (auto _ : state) benchmark::DoNotOptimize(learner.update(1e-4, 1e-4));
}
BENCHMARK(FusedUpdate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void FusedGemmFloor(benchmark::State& state) {
  runtime::set_blas_threads(static_cast<int>(state.range(0)));
  rl::FusedSacLearner learner(pendulum_settings(), 0);
  fill_batch(learner.batch_tensors());
  const std::vector<rl::GemmCall> products = learner.record_update_products(1e-4, 1e-4);
  for (auto _ : state) rl::replay(learner.gemm(), products);
  state.counters["gemms"] = static_cast<double>(products.size());
  state.counters["GFLOP"] = rl::flops_of(products) * 1e-9;
}
BENCHMARK(FusedGemmFloor)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void ReferenceUpdate(benchmark::State& state) {
  runtime::set_blas_threads(static_cast<int>(state.range(0)));
  rl::SacLearner learner(pendulum_settings(), 0);
  fill_batch(learner.batch_tensors());
  rl::ReferenceSac reference(learner);
  auto generator = at::make_generator<at::CPUGeneratorImpl>(5);
  const auto shape = learner.noise_shape();
  for (auto _ : state) {
    const torch::Tensor noise = torch::randn(shape, generator);
    benchmark::DoNotOptimize(reference.update_with_noise(learner.batch_tensors(), noise, 1e-4, 1e-4));
  }
}
BENCHMARK(ReferenceUpdate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void ActorLatency(benchmark::State& state) {
  const config::TrainConfig config =
      pendulum_config(state.range(0) == 0 ? config::LearnerKind::autograd : config::LearnerKind::fused);
  rl::SacAgent agent(config, 3, 1, 0);
  std::mt19937_64 rng(1);
  agent.reset_exploration(rng);
  std::vector<double> observation{0.1, -0.9, 0.2}, action(1);
  for (auto _ : state) {
    agent.act(observation, action, false, rng);
    benchmark::DoNotOptimize(action.data());
  }
}
BENCHMARK(ActorLatency)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

#ifdef ETANK_BENCH_WITH_SIM
// The training loop's step as `etank bench learner` times it (rl::TrainingStepper), 512 collected steps first.
void run_steps(benchmark::State& state, bool with_update) {
  runtime::set_blas_threads(static_cast<int>(state.range(0)));
  auto env = stack::make_env(stack::EnvConfig{});
  rl::TrainingStepper stepper(
      pendulum_config(state.range(1) == 0 ? config::LearnerKind::autograd : config::LearnerKind::fused), *env, 0, 512);
  for (auto _ : state) stepper.step(with_update);
  state.counters["env_steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
void CollectionStep(benchmark::State& state) { run_steps(state, false); }
void TrainingStep(benchmark::State& state) { run_steps(state, true); }
BENCHMARK(CollectionStep)->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(TrainingStep)->Args({1, 0})->Args({1, 1})->Args({2, 0})->Args({2, 1})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
#endif

}  // namespace
