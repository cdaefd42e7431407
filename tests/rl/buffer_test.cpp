// Replay buffer and running normalisation (torch-free).
#include <gtest/gtest.h>

#include <sstream>

#include "io/error.hpp"
#include "rl/normalization.hpp"
#include "rl/replay_buffer.hpp"

namespace etank::rl {
namespace {

void add(ReplayBuffer& buffer, double value, bool terminated, bool truncated) {
  const std::vector<double> obs{value, -value}, next{value + 0.5, -value - 0.5}, action{value / 10};
  buffer.add({obs, action, value, next, terminated, truncated});
}

struct Batch {
  explicit Batch(std::size_t b) : obs(2 * b * 2), act(b), rew(b), cont(b), view{obs.data(), act.data(), rew.data(), cont.data(), b} {}
  std::vector<float> obs, act, rew, cont;
  BatchView view;
};

TEST(ReplayBufferTest, WrapsAroundOverwritingTheOldest) {
  ReplayBuffer buffer(3, 2, 1);
  for (int i = 0; i < 5; ++i) add(buffer, i, false, false);
  EXPECT_EQ(buffer.size(), 3u);
  EXPECT_EQ(buffer.position(), 2u);
  EXPECT_FLOAT_EQ(buffer.observation(0)[0], 3.0f);  // slot 0 held transition 0, then 3
  EXPECT_FLOAT_EQ(buffer.observation(1)[0], 4.0f);
  EXPECT_FLOAT_EQ(buffer.observation(2)[0], 2.0f);  // the oldest still stored
}

TEST(ReplayBufferTest, OnlyTerminatedStopsBootstrapping) {
  ReplayBuffer buffer(4, 2, 1);
  add(buffer, 1.0, /*terminated=*/true, false);
  add(buffer, 2.0, false, /*truncated=*/true);
  add(buffer, 3.0, false, false);
  EXPECT_TRUE(buffer.terminated(0));
  EXPECT_FALSE(buffer.truncated(0));
  EXPECT_TRUE(buffer.truncated(1));
  EXPECT_FALSE(buffer.terminated(1));
  ObservationNormalizer identity(2, false, 10.0);
  RewardScaler raw(false, 0.99, 10.0);
  Batch batch(64);
  std::mt19937_64 rng(0);
  buffer.sample(rng, batch.view, identity, raw);
  int seen[4] = {0, 0, 0, 0};
  for (std::size_t row = 0; row < 64; ++row) {
    const int which = static_cast<int>(batch.rew[row]);
    ++seen[which];
    EXPECT_FLOAT_EQ(batch.cont[row], which == 1 ? 0.0f : 1.0f) << "reward " << which;
    EXPECT_FLOAT_EQ(batch.obs[row * 2], static_cast<float>(which));                 // s
    EXPECT_FLOAT_EQ(batch.obs[(64 + row) * 2], static_cast<float>(which) + 0.5f);  // s' of the same transition
    EXPECT_FLOAT_EQ(batch.act[row], static_cast<float>(which) / 10);
  }
  EXPECT_GT(seen[1], 0);
  EXPECT_GT(seen[2], 0);
  EXPECT_GT(seen[3], 0);
}

TEST(ReplayBufferTest, SamplesAreNormalisedWithCurrentStatistics) {
  ReplayBuffer buffer(2, 2, 1);
  add(buffer, 4.0, false, false);
  ObservationNormalizer norm(2, true, 100.0);
  norm.stats().mean = {1.0, 0.0};
  norm.stats().var = {4.0, 1.0};
  RewardScaler scaler(true, 0.99, 100.0);
  scaler.stats().var = {16.0};
  Batch batch(1);
  std::mt19937_64 rng(0);
  buffer.sample(rng, batch.view, norm, scaler);
  EXPECT_NEAR(batch.obs[0], (4.0 - 1.0) / 2.0, 1e-5);
  EXPECT_NEAR(batch.obs[1], -4.0, 1e-5);
  EXPECT_NEAR(batch.rew[0], 4.0 / 4.0, 1e-5);  // divided by the return std, not centred
}

TEST(ReplayBufferTest, BinaryRoundTripAndTruncation) {
  ReplayBuffer buffer(5, 2, 1);
  for (int i = 0; i < 7; ++i) add(buffer, i, i == 3, i == 4);
  std::ostringstream out;
  buffer.write(out);
  ReplayBuffer restored(5, 2, 1);
  std::istringstream in(out.str());
  restored.read(in);
  EXPECT_EQ(restored.size(), buffer.size());
  EXPECT_EQ(restored.position(), buffer.position());
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(restored.observation(i)[1], buffer.observation(i)[1]);
    EXPECT_EQ(restored.reward(i), buffer.reward(i));
    EXPECT_EQ(restored.terminated(i), buffer.terminated(i));
    EXPECT_EQ(restored.truncated(i), buffer.truncated(i));
  }
  std::istringstream truncated(out.str().substr(0, out.str().size() / 2));
  EXPECT_THROW(restored.read(truncated), UserError);
  ReplayBuffer other(6, 2, 1);
  std::istringstream again(out.str());
  EXPECT_THROW(other.read(again), UserError);
}

TEST(NormalizationTest, RunningStatisticsMatchTheSampleMoments) {
  RunningMeanStd stats(1);
  const std::vector<double> values{1.0, 2.0, 4.0, 8.0};
  for (double v : values) stats.update(std::vector<double>{v});
  // Mean 3.75, population variance 7.1875 (SB3's tiny initial count shifts them by ~1e-4 relative).
  EXPECT_NEAR(stats.mean[0], 3.75, 1e-3);
  EXPECT_NEAR(stats.var[0], 7.1875, 1e-2);
}

TEST(NormalizationTest, RewardScaleFollowsTheDiscountedReturn) {
  RewardScaler scaler(true, 0.5, 10.0);
  for (int i = 0; i < 200; ++i) scaler.update(1.0, (i % 10) == 9);
  // Returns inside an episode run 1, 1.5, 1.75, ... → 2: their std is well below 1, so rewards grow.
  EXPECT_GT(scaler.scale(1.0), 1.0);
  EXPECT_LE(scaler.scale(1e9), 10.0);  // clipped
  RewardScaler off(false, 0.5, 10.0);
  EXPECT_EQ(off.scale(123.0), 123.0);
}

}  // namespace
}  // namespace etank::rl
