// Checkpoints: a round trip restores the agent exactly; damaged files are clear errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include "io/error.hpp"
#include "rl/agent.hpp"
#include "rl/checkpoint.hpp"
#include "rl/torchscript.hpp"

namespace etank::rl {
namespace {
namespace fs = std::filesystem;

config::TrainConfig small_config() {
  config::TrainConfig c;
  c.sac.hidden_layers = {16, 16};
  c.sac.batch_size = 8;
  return c;
}

void train_a_little(SacAgent& agent) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 30; ++i) agent.observations().update(std::vector<double>{normal(rng), normal(rng), 2 + normal(rng)});
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  for (int step = 0; step < 3; ++step) {
    const BatchView batch = agent.learner().batch();
    const std::size_t b = batch.batch_size;
    for (std::size_t i = 0; i < 2 * b * agent.observation_size(); ++i) batch.observations[i] = uniform(rng);
    for (std::size_t i = 0; i < b * agent.action_size(); ++i) batch.actions[i] = uniform(rng);
    for (std::size_t i = 0; i < b; ++i) batch.rewards[i] = 0.5f + 0.5f * uniform(rng);
    agent.learner().update(1e-3, 1e-3);
  }
}

// Copies one learner's batch into another's (same sizes).
void copy_batch(SacAgent& from, SacAgent& to) {
  const BatchView a = from.learner().batch(), b = to.learner().batch();
  const std::size_t rows = a.batch_size;
  std::copy_n(a.observations, 2 * rows * from.observation_size(), b.observations);
  std::copy_n(a.actions, rows * from.action_size(), b.actions);
  std::copy_n(a.rewards, rows, b.rewards);
  std::copy_n(a.continues, rows, b.continues);
}

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("etank_checkpoint_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CheckpointTest, RoundTripGivesIdenticalActionsAndUpdates) {
  SacAgent agent(small_config(), 3, 1, 1);
  train_a_little(agent);
  ReplayBuffer buffer(10, 3, 1);
  const std::vector<double> o{0.1, 0.2, 0.3}, a{0.5};
  buffer.add({o, a, 1.0, o, false, true});
  save_checkpoint(dir_ / "latest", agent, {{"epoch", 4}}, &buffer);

  SacAgent restored(small_config(), 3, 1, 999);  // different initial weights
  ReplayBuffer restored_buffer(10, 3, 1);
  const auto trainer_state = load_checkpoint(dir_ / "latest", restored, &restored_buffer);
  EXPECT_EQ(trainer_state.at("epoch").get<int>(), 4);
  EXPECT_EQ(restored_buffer.size(), 1u);
  EXPECT_TRUE(restored_buffer.truncated(0));

  std::mt19937_64 rng_a(5), rng_b(5);
  agent.reset_exploration(rng_a);
  restored.reset_exploration(rng_b);
  for (const auto& obs : {std::vector<double>{0.0, 1.0, 2.0}, std::vector<double>{-1.0, 0.5, 3.0}}) {
    std::vector<double> x(1), y(1);
    agent.act(obs, x, true, rng_a);
    restored.act(obs, y, true, rng_b);
    EXPECT_EQ(x[0], y[0]);
    agent.act(obs, x, false, rng_a);
    restored.act(obs, y, false, rng_b);
    EXPECT_EQ(x[0], y[0]);
  }
  // The optimiser moments, counters and generator came back too: the next update is the same.
  copy_batch(agent, restored);
  const UpdateStats s1 = agent.learner().update(1e-3, 1e-3);
  const UpdateStats s2 = restored.learner().update(1e-3, 1e-3);
  EXPECT_EQ(s1.critic_loss, s2.critic_loss);
  EXPECT_EQ(s1.actor_loss, s2.actor_loss);
  EXPECT_EQ(agent.learner().updates(), restored.learner().updates());
}

std::string load_error(const fs::path& dir, const config::TrainConfig& config = small_config()) {
  SacAgent agent(config, 3, 1, 1);
  try {
    load_checkpoint(dir, agent, nullptr);
  } catch (const UserError& error) {
    return error.what();
  }
  return "";
}

TEST_F(CheckpointTest, CorruptTruncatedOrMissingFilesAreNamed) {
  SacAgent agent(small_config(), 3, 1, 1);
  save_checkpoint(dir_ / "c", agent, nlohmann::json::object(), nullptr);
  const fs::path learner = dir_ / "c" / "learner.pt";
  {
    std::fstream file(learner, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(200);
    file.put('\x5a');
  }
  EXPECT_NE(load_error(dir_ / "c").find("learner.pt is corrupt"), std::string::npos) << load_error(dir_ / "c");
  fs::resize_file(learner, 100);
  EXPECT_NE(load_error(dir_ / "c").find("learner.pt is truncated"), std::string::npos);
  fs::remove(dir_ / "c" / "manifest.json");
  EXPECT_NE(load_error(dir_ / "c").find("manifest.json is missing"), std::string::npos);
  EXPECT_NE(load_error(dir_ / "nowhere").find("no such directory"), std::string::npos);
}

TEST_F(CheckpointTest, OtherNetworkShapesAreRefused) {
  SacAgent agent(small_config(), 3, 1, 1);
  save_checkpoint(dir_ / "c", agent, nlohmann::json::object(), nullptr);
  config::TrainConfig wider = small_config();
  wider.sac.hidden_layers = {32, 16};
  EXPECT_NE(load_error(dir_ / "c", wider).find("has shape"), std::string::npos) << load_error(dir_ / "c", wider);
}

}  // namespace
}  // namespace etank::rl

namespace etank::rl {
namespace {

TEST_F(CheckpointTest, ExportedTorchScriptActsAsTheDeterministicActor) {
  SacAgent agent(small_config(), 3, 1, 1);
  train_a_little(agent);  // also gives the observation normaliser non-trivial statistics
  export_deterministic_actor(agent, dir_ / "policy.pt");
  core::EnvSpec spec;
  spec.name = "test";
  spec.observation_size = 3;
  spec.action_size = 1;
  auto policy = load_torchscript_policy(dir_ / "policy.pt", spec);
  std::mt19937_64 rng(0);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 20; ++i) {
    const std::vector<double> obs{normal(rng), normal(rng), 2 + 3 * normal(rng)};
    std::vector<double> ours(1), exported(1);
    agent.act(obs, ours, true, rng);
    policy->act(obs, exported);
    EXPECT_NEAR(ours[0], exported[0], 1e-5) << i;
  }
  spec.action_size = 2;
  try {
    load_torchscript_policy(dir_ / "policy.pt", spec);
    ADD_FAILURE() << "an output-size mismatch must be refused";
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find("outputs 1 values per observation"), std::string::npos) << error.what();
  }
  std::ofstream(dir_ / "not_a_module.pt") << "hello";
  EXPECT_THROW(load_torchscript_policy(dir_ / "not_a_module.pt", spec), UserError);
}

}  // namespace
}  // namespace etank::rl
