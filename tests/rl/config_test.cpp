// The training configuration: presets hold Table I, overrides apply, and every mistake names its key.
#include <gtest/gtest.h>

#include <string>

#include "config/train_config.hpp"
#include "io/error.hpp"

namespace etank::config {
namespace {

const std::string kPendulum = std::string(ETANK_SOURCE_DIR) + "/configs/pendulum.yaml";
const std::string kDoor = std::string(ETANK_SOURCE_DIR) + "/configs/door.yaml";

std::string error_of(const std::vector<std::string>& overrides, const std::string& path = kPendulum) {
  try {
    load_train_config(path, overrides);
  } catch (const UserError& error) {
    return error.what();
  }
  return "";
}

TEST(ConfigTest, PendulumPresetHoldsTableI) {
  const TrainConfig c = load_train_config(kPendulum);
  EXPECT_EQ(c.env.name, "pendulum");
  EXPECT_DOUBLE_EQ(c.sac.actor_lr, 0.005);
  EXPECT_DOUBLE_EQ(c.sac.critic_lr, 0.005);
  EXPECT_DOUBLE_EQ(c.sac.tau, 0.003);
  EXPECT_EQ(c.sac.batch_size, 256);
  EXPECT_EQ(c.schedule.epochs, 200);
  EXPECT_EQ(c.schedule.steps_per_epoch, 2500);
  EXPECT_EQ(c.schedule.steps_per_trajectory, 500);
  EXPECT_EQ(c.schedule.steps_before_training, 2500);
  EXPECT_EQ(c.sac.target_update_period, 5);
  EXPECT_EQ(c.schedule.gradient_steps, 500);
  EXPECT_EQ(c.sac.hidden_layers, (std::vector<int>{256, 256}));
  EXPECT_EQ(c.exploration.mode, "gsde");
  EXPECT_TRUE(c.sac.target_entropy_auto);
}

TEST(ConfigTest, DoorPresetHoldsTableI) {
  const TrainConfig c = load_train_config(kDoor);
  EXPECT_EQ(c.env.name, "door");
  EXPECT_DOUBLE_EQ(c.sac.actor_lr, 0.01);
  EXPECT_DOUBLE_EQ(c.sac.critic_lr, 0.0005);
  EXPECT_DOUBLE_EQ(c.sac.tau, 0.005);
  EXPECT_EQ(c.sac.batch_size, 128);
  EXPECT_EQ(c.schedule.epochs, 2000);
  EXPECT_EQ(c.schedule.steps_per_epoch, 2500);
  EXPECT_EQ(c.schedule.steps_per_trajectory, 500);
  EXPECT_EQ(c.schedule.steps_before_training, 3300);
  EXPECT_EQ(c.sac.target_update_period, 5);
  EXPECT_EQ(c.schedule.gradient_steps, 1000);
  EXPECT_EQ(c.sac.hidden_layers, (std::vector<int>{256, 256}));
}

TEST(ConfigTest, OverridesApplyWithYamlValues) {
  const TrainConfig c = load_train_config(
      kPendulum, {"sac.batch_size=64", "sac.hidden_layers=[32, 16]", "tank.mode=extended_termination", "run.seed=7"});
  EXPECT_EQ(c.sac.batch_size, 64);
  EXPECT_EQ(c.sac.hidden_layers, (std::vector<int>{32, 16}));
  EXPECT_EQ(c.tank.mode, "extended_termination");
  EXPECT_EQ(c.run.seed, 7u);
}

TEST(ConfigTest, UnknownKeyListsTheValidKeysOfItsSection) {
  const std::string message = error_of({"sac.learning_rate=0.1"});
  EXPECT_NE(message.find("unknown key 'sac.learning_rate'"), std::string::npos) << message;
  EXPECT_NE(message.find("actor_lr"), std::string::npos) << message;
  EXPECT_NE(message.find("target_update_period"), std::string::npos) << message;
}

TEST(ConfigTest, UnknownSectionListsTheSections) {
  const std::string message = error_of({"optimiser.lr=0.1"});
  EXPECT_NE(message.find("unknown section 'optimiser'"), std::string::npos) << message;
  EXPECT_NE(message.find("schedule"), std::string::npos) << message;
}

TEST(ConfigTest, WrongTypesNameTheKey) {
  EXPECT_NE(error_of({"sac.batch_size=many"}).find("sac.batch_size: expected an integer, got 'many'"), std::string::npos);
  EXPECT_NE(error_of({"sac.actor_lr=fast"}).find("sac.actor_lr: expected a number"), std::string::npos);
  EXPECT_NE(error_of({"exploration.full_std=maybe"}).find("exploration.full_std: expected true or false"),
            std::string::npos);
  EXPECT_NE(error_of({"sac.hidden_layers=256"}).find("sac.hidden_layers: expected a list"), std::string::npos);
  EXPECT_NE(error_of({"run.seed=-3"}).find("run.seed"), std::string::npos);
}

TEST(ConfigTest, OutOfRangeValuesNameTheKey) {
  EXPECT_NE(error_of({"sac.actor_lr=0"}).find("sac.actor_lr"), std::string::npos);
  EXPECT_NE(error_of({"sac.critic_lr=-1e-3"}).find("sac.critic_lr"), std::string::npos);
  const std::string batch = error_of({"sac.batch_size=512", "sac.buffer_capacity=100"});
  EXPECT_NE(batch.find("sac.batch_size"), std::string::npos) << batch;
  EXPECT_NE(batch.find("sac.buffer_capacity (100)"), std::string::npos) << batch;
  EXPECT_NE(error_of({"sac.gamma=1.5"}).find("sac.gamma"), std::string::npos);
  EXPECT_NE(error_of({"sac.tau=0"}).find("sac.tau"), std::string::npos);
  EXPECT_NE(error_of({"schedule.epochs=0"}).find("schedule.epochs"), std::string::npos);
  EXPECT_NE(error_of({"run.threads=-1"}).find("run.threads"), std::string::npos);
  EXPECT_NE(error_of({"exploration.mode=boltzmann"}).find("exploration.mode"), std::string::npos);
  EXPECT_NE(error_of({"tank.initial_energy_j=-1"}).find("tank.initial_energy_j"), std::string::npos);
}

TEST(ConfigTest, MalformedOverridesAndFilesAreErrors) {
  EXPECT_NE(error_of({"sac.batch_size"}).find("section.key=value"), std::string::npos);
  EXPECT_NE(error_of({"batch_size=3"}).find("section.key=value"), std::string::npos);
  EXPECT_NE(error_of({}, "/nonexistent/config.yaml").find("cannot open"), std::string::npos);
  EXPECT_THROW(parse_train_config("sac: [1, 2", "inline"), UserError);
  EXPECT_THROW(parse_train_config("- just\n- a list\n", "inline"), UserError);
}

TEST(ConfigTest, ResolvedYamlReadsBackToTheSameConfig) {
  const TrainConfig c = load_train_config(kPendulum, {"sac.tau=0.0123456789", "sac.hidden_layers=[7,9]"});
  const std::string yaml = to_yaml(c);
  EXPECT_EQ(to_yaml(parse_train_config(yaml, "resolved")), yaml);
  EXPECT_DOUBLE_EQ(parse_train_config(yaml, "resolved").sac.tau, 0.0123456789);
}

TEST(ConfigTest, ResumeCompatibility) {
  const TrainConfig saved = load_train_config(kPendulum);
  EXPECT_EQ(resume_incompatibility(saved, load_train_config(kPendulum, {"schedule.epochs=300"})), "");
  EXPECT_NE(resume_incompatibility(saved, load_train_config(kPendulum, {"sac.hidden_layers=[64]"})).find("hidden_layers"),
            std::string::npos);
  EXPECT_NE(resume_incompatibility(saved, load_train_config(kPendulum, {"schedule.epochs=10"})).find("schedule.epochs"),
            std::string::npos);
}

}  // namespace
}  // namespace etank::config
