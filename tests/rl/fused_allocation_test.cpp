// The fused learner's hot paths allocate nothing once warm (rl/fused_sac.hpp: "every activation and gradient
// preallocated"), measured rather than assumed: N updates, N batch-1 actions through SacAgent::act (the
// collection path), N replay samples into the learner's batch. Allocations are counted at malloc level
// (tests/support/heap_counter: libtorch's tensors come from posix_memalign, not operator new), so this is a
// binary of its own.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "../support/heap_counter.hpp"
#include "rl/agent.hpp"
#include "rl/fused_sac.hpp"
#include "rl/learner_speed.hpp"
#include "rl/replay_buffer.hpp"
#include "runtime/blas.hpp"

namespace etank::rl {
namespace {

using testing_support::heap_allocations_so_far;
using testing_support::HeapCount;

// The Pendulum run's sizes: 3 observations, 1 action, batch 256, [256, 256].
constexpr std::size_t kObservations = 3, kActions = 1;
constexpr int kWarmUp = 3, kSteps = 20;

std::string recent_sizes_text() {
  std::size_t sizes[testing_support::kRecentSizes];
  const std::size_t n = testing_support::recent_allocation_sizes(sizes);
  std::string text;
  for (std::size_t i = 0; i < n; ++i) text += (i ? ", " : "") + std::to_string(sizes[i]);
  return "sizes of the last allocations (bytes): " + text;
}

HeapCount since(const HeapCount& before) {
  const HeapCount now = heap_allocations_so_far();
  return {now.allocations - before.allocations, now.bytes - before.bytes,
          now.apart_allocations - before.apart_allocations, now.apart_bytes - before.apart_bytes};
}

TEST(FusedAllocation, TheCounterSeesTensorsAndOperatorNew) {
  const HeapCount before = heap_allocations_so_far();
  const torch::Tensor tensor = torch::empty({1024});
  EXPECT_GE(since(before).allocations, 1);
  EXPECT_GE(since(before).bytes, 4096);
  const HeapCount after_tensor = heap_allocations_so_far();
  auto* vector = new std::vector<double>(3);
  delete vector;
  EXPECT_GE(since(after_tensor).allocations, 2);  // the vector object and its elements
  EXPECT_EQ(tensor.numel(), 1024);
}

class FusedUpdateAllocation : public ::testing::TestWithParam<int> {};  // OpenBLAS threads

TEST_P(FusedUpdateAllocation, UpdatesAllocateNothingOnceWarm) {
  ASSERT_TRUE(runtime::set_blas_threads(GetParam())) << "this test needs OpenBLAS";
  ASSERT_TRUE(testing_support::count_apart_calls_from("libopenblas")) << "OpenBLAS is not loaded as libopenblas";
  const LearnerSpeedOptions sizes;
  FusedSacLearner learner(sac_settings(speed_config(sizes, config::LearnerKind::fused), kObservations, kActions), 0);
  fill_random_batch(learner.batch_tensors(), 3);
  for (int i = 0; i < kWarmUp; ++i) learner.update(1e-4, 1e-4);
  const torch::Tensor parameters_before = learner.actor()->parameters().front().detach().clone();
  const HeapCount before = heap_allocations_so_far();
  double losses = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const UpdateStats stats = learner.update(1e-4, 1e-4);
    losses += stats.critic_loss + stats.actor_loss;
  }
  const HeapCount allocated = since(before);
  if (GetParam() == 1) {
    EXPECT_EQ(allocated.allocations, 0) << allocated.bytes << " bytes in " << kSteps << " updates; "
                                        << recent_sizes_text();
  } else {
    // Measured with OpenBLAS 0.3.21 (Debian 12): its threaded GEMM driver (sgemm_thread_nn/tn, level3_thread.c
    // built with a large MAX_CPU_NUMBER) mallocs a 512 KiB job array at every product it runs on more than one
    // thread — 21 of the update's 43 at these sizes. Not ours to preallocate: everything else must still be 0.
    EXPECT_EQ(allocated.allocations - allocated.apart_allocations, 0)
        << "outside OpenBLAS: " << allocated.bytes - allocated.apart_bytes << " bytes in " << kSteps << " updates";
    std::printf("[ INFO     ] %d BLAS threads: OpenBLAS allocated %.1f times, %.0f bytes per update\n", GetParam(),
                static_cast<double>(allocated.apart_allocations) / kSteps,
                static_cast<double>(allocated.apart_bytes) / kSteps);
  }
  // The updates did their work: the parameters moved and the losses are numbers.
  EXPECT_EQ(learner.updates(), kWarmUp + kSteps);
  EXPECT_FALSE(torch::equal(parameters_before, learner.actor()->parameters().front()));
  EXPECT_TRUE(std::isfinite(losses));
}

INSTANTIATE_TEST_SUITE_P(BlasThreads, FusedUpdateAllocation, ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::to_string(info.param) + "_threads";
                         });

class FusedActAllocation : public ::testing::TestWithParam<config::ExplorationMode> {};

TEST_P(FusedActAllocation, BatchOneActionsAllocateNothingOnceWarm) {
  config::TrainConfig config = speed_config(LearnerSpeedOptions{}, config::LearnerKind::fused);
  config.exploration.mode = GetParam();
  SacAgent agent(config, kObservations, kActions, 0);
  std::mt19937_64 rng(1);
  std::vector<double> observation{0.1, -0.9, 0.2}, action(kActions);
  agent.reset_exploration(rng);
  for (int i = 0; i < kWarmUp; ++i) agent.act(observation, action, false, rng);
  const HeapCount before = heap_allocations_so_far();
  double smallest = 1.0, largest = -1.0;
  for (int i = 0; i < 10 * kSteps; ++i) {
    if (i % kSteps == 0) agent.reset_exploration(rng);  // gSDE draws a new exploration matrix per episode
    observation[2] = 0.01 * i;
    agent.act(observation, action, /*deterministic=*/i % 2 == 0, rng);
    agent.observations().update(observation);
    smallest = std::min(smallest, action[0]);
    largest = std::max(largest, action[0]);
  }
  const HeapCount allocated = since(before);
  EXPECT_EQ(allocated.allocations, 0) << allocated.bytes << " bytes in " << 10 * kSteps << " actions; "
                                      << recent_sizes_text();
  EXPECT_GE(smallest, -1.0);
  EXPECT_LE(largest, 1.0);
  EXPECT_LT(smallest, largest) << "the actions did not depend on the observation or the noise";
}

INSTANTIATE_TEST_SUITE_P(Exploration, FusedActAllocation,
                         ::testing::Values(config::ExplorationMode::gsde, config::ExplorationMode::gaussian),
                         [](const ::testing::TestParamInfo<config::ExplorationMode>& info) {
                           return std::string(config::to_string(info.param));
                         });

TEST(FusedReplayAllocation, SamplingIntoTheLearnersBatchAllocatesNothing) {
  const config::TrainConfig config = speed_config(LearnerSpeedOptions{}, config::LearnerKind::fused);
  SacAgent agent(config, kObservations, kActions, 0);
  ReplayBuffer buffer(4096, kObservations, kActions);
  std::mt19937_64 rng(2);
  for (int i = 0; i < 1000; ++i) {
    const std::vector<double> observation{0.001 * i, 1.0, -0.5}, next{0.001 * (i + 1), 1.0, -0.5}, action{0.5};
    buffer.add({observation, action, 0.1 * (i % 7), next, i % 100 == 99, false});
    agent.observations().update(observation);
    agent.rewards().update(0.1 * (i % 7), i % 100 == 99);
  }
  const BatchView batch = agent.learner().batch();
  buffer.sample(rng, batch, agent.observations(), agent.rewards());
  const HeapCount before = heap_allocations_so_far();
  for (int i = 0; i < kSteps; ++i) buffer.sample(rng, batch, agent.observations(), agent.rewards());
  const HeapCount allocated = since(before);
  EXPECT_EQ(allocated.allocations, 0) << allocated.bytes << " bytes in " << kSteps << " samples; "
                                      << recent_sizes_text();
  float sum = 0.0f;
  for (std::size_t i = 0; i < batch.batch_size; ++i) sum += batch.rewards[i];
  EXPECT_GT(sum, 0.0f) << "the batch was not written";
}

}  // namespace
}  // namespace etank::rl
