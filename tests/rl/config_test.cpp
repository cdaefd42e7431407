// The training configuration: presets hold Table I, overrides apply, and every mistake names its key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <type_traits>

#include "config/train_config.hpp"
#include "io/error.hpp"
#include "tank/energy_tank.hpp"
#include "tank/tank_fields.hpp"
#include "support/test_paths.hpp"

namespace etank::config {
namespace {

const std::string kPendulum = std::string(etank::test::source_dir()) + "/configs/pendulum.yaml";
const std::string kDoor = std::string(etank::test::source_dir()) + "/configs/door.yaml";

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
  // Table I read as the authors ran it (SB3): 200 training episodes of 2500 steps, rollouts of 500 steps each
  // followed by 500 updates (one per env step), best of periodic 500-step deterministic evaluations.
  EXPECT_EQ(c.schedule.training_episodes, 200);
  EXPECT_EQ(c.schedule.training_episode_steps, 2500);
  EXPECT_EQ(c.schedule.train_freq, 500);
  EXPECT_EQ(c.schedule.learning_starts, 2500);
  EXPECT_EQ(c.sac.target_update_period, 5);
  EXPECT_EQ(c.schedule.gradient_steps, 500);
  EXPECT_EQ(c.schedule.update_order, UpdateOrder::after_rollout);
  EXPECT_EQ(c.total_env_steps(), 500000);
  EXPECT_EQ(c.evaluation.every_episodes, 20);
  EXPECT_EQ(c.evaluation.episodes, 1);
  EXPECT_EQ(c.evaluation.episode_steps, 500);
  EXPECT_EQ(c.evaluation.policy, RunPolicy::best);
  EXPECT_EQ(c.sac.hidden_layers, (std::vector<int>{256, 256}));
  EXPECT_EQ(c.exploration.mode, ExplorationMode::gsde);
  EXPECT_EQ(c.exploration.sde_resample, SdeResample::rollout);
  EXPECT_DOUBLE_EQ(c.exploration.action_noise_std, 0.1);
  EXPECT_DOUBLE_EQ(c.normalization.observation_clip, 1.0);
  EXPECT_EQ(c.sac.lr_schedule, LrSchedule::linear);
  EXPECT_TRUE(c.sac.target_entropy_auto);
  EXPECT_EQ(c.sac.learner, LearnerKind::fused);
  EXPECT_EQ(c.schedule.loop, TrainingLoop::sb3);
}

// The Door preset is robosuite-benchmark's rlkit run (the paper's Door agent), Table I where it agrees.
TEST(ConfigTest, DoorPresetIsTheBenchmarksRlkitRun) {
  const TrainConfig c = load_train_config(kDoor);
  EXPECT_EQ(c.env.name, "door");
  EXPECT_DOUBLE_EQ(c.sac.actor_lr, 0.001);  // variant.json policy_lr (Table I prints 0.01)
  EXPECT_DOUBLE_EQ(c.sac.critic_lr, 0.0005);
  EXPECT_DOUBLE_EQ(c.sac.tau, 0.005);
  EXPECT_EQ(c.sac.batch_size, 128);
  EXPECT_EQ(c.sac.target_update_period, 5);
  EXPECT_EQ(c.sac.hidden_layers, (std::vector<int>{256, 256}));
  EXPECT_EQ(c.sac.learner, LearnerKind::fused);
  EXPECT_EQ(c.schedule.loop, TrainingLoop::rlkit);
  EXPECT_EQ(c.schedule.training_episodes, 2000);
  EXPECT_EQ(c.schedule.training_episode_steps, 500);
  EXPECT_EQ(c.schedule.epoch_steps, 2500);
  EXPECT_EQ(c.schedule.train_freq, 2500);
  EXPECT_EQ(c.schedule.learning_starts, 3300);
  EXPECT_EQ(c.schedule.gradient_steps, 1000);  // 0.4 updates per env step
  EXPECT_EQ(c.total_env_steps(), 5'003'300);   // the benchmark's exploration steps per run
  EXPECT_EQ(c.evaluation.every_episodes, 1);
  EXPECT_EQ(c.evaluation.episodes, 5);
  EXPECT_EQ(c.exploration.mode, ExplorationMode::gaussian);
  EXPECT_FALSE(c.normalization.observations);
  EXPECT_FALSE(c.normalization.rewards);
}

TEST(ConfigTest, OverridesApplyWithYamlValues) {
  const TrainConfig c = load_train_config(
      kPendulum, {"sac.batch_size=64", "sac.hidden_layers=[32, 16]", "tank.mode=extended_termination", "run.seed=7"});
  EXPECT_EQ(c.sac.batch_size, 64);
  EXPECT_EQ(c.sac.hidden_layers, (std::vector<int>{32, 16}));
  EXPECT_EQ(c.tank.mode, core::TankMode::extended_termination);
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
  EXPECT_NE(error_of({"schedule.training_episodes=0"}).find("schedule.training_episodes"), std::string::npos);
  EXPECT_NE(error_of({"schedule.train_freq=300"}).find("must divide the steps of an epoch (2500)"),
            std::string::npos);
  // An epoch of its own length belongs to rlkit's loop; sb3's epoch is one training episode.
  EXPECT_NE(error_of({"schedule.epoch_steps=5000"}).find("schedule.epoch_steps = 5000: with schedule.loop = sb3"),
            std::string::npos);
  EXPECT_EQ(error_of({"schedule.epoch_steps=2500"}), "");
  EXPECT_NE(error_of({"schedule.loop=rlkit"}).find("schedule.epoch_steps = 0: schedule.loop = rlkit needs"),
            std::string::npos);
  EXPECT_NE(error_of({"schedule.loop=rllib"}).find("must be one of sb3, rlkit"), std::string::npos);
  EXPECT_NE(error_of({"evaluation.every_episodes=0"}).find("evaluation.policy"), std::string::npos);
  EXPECT_NE(error_of({"tank.mode=on"}).find("tank.mode = 'on': must be one of off, inference, "
                                            "extended_termination, extended_state"),
            std::string::npos);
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

TEST(ConfigTest, KeysOfTheOldScheduleAreRefusedNamingTheirReplacement) {
  const std::string epochs = error_of({"schedule.epochs=20"});
  EXPECT_NE(epochs.find("schedule.epochs belongs to an older schedule and was replaced by schedule.training_episodes"),
            std::string::npos) << epochs;
  EXPECT_NE(error_of({"schedule.steps_per_trajectory=2500"}).find("replaced by schedule.train_freq"), std::string::npos);
  EXPECT_NE(error_of({"schedule.steps_before_training=10"}).find("replaced by schedule.learning_starts"),
            std::string::npos);
  EXPECT_NE(error_of({"run.eval_episodes=3"}).find("replaced by evaluation.episodes"), std::string::npos);
}

TEST(ConfigTest, TheEnvironmentIsPartOfTheRunConfig) {
  const TrainConfig c = load_train_config(kPendulum, {"env.force=\"rod:0,2,0@100\"", "tank.rule=exact",
                                                      "tank.max_energy_j=2e6", "env.passivity_tolerance_j=1e-5"});
  ASSERT_TRUE(c.env.force.has_value());
  EXPECT_EQ(*c.env.force, "rod:0,2,0@100");
  ASSERT_TRUE(c.tank.max_energy_j.has_value());
  EXPECT_DOUBLE_EQ(*c.tank.max_energy_j, 2e6);
  const TrainConfig back = parse_train_config(to_yaml(c), "resolved");
  EXPECT_EQ(back.env.force, c.env.force);
  EXPECT_EQ(back.tank.max_energy_j, c.tank.max_energy_j);
  EXPECT_DOUBLE_EQ(back.env.passivity_tolerance_j, 1e-5);
  EXPECT_FALSE(load_train_config(kPendulum).env.force.has_value());
  EXPECT_NE(error_of({"tank.max_energy_j=5"}).find("tank.max_energy_j"), std::string::npos);
}

TEST(ConfigTest, ThePowerPenaltyAndTheEnergyWindowReadBackAndAreChecked) {
  const TrainConfig c = load_train_config(kPendulum, {"env.power_penalty_per_w=0.05", "run.energy_window_s=2"});
  const TrainConfig back = parse_train_config(to_yaml(c), "resolved");
  EXPECT_DOUBLE_EQ(back.env.power_penalty_per_w, 0.05);
  EXPECT_DOUBLE_EQ(back.run.energy_window_s, 2.0);
  EXPECT_EQ(load_train_config(kPendulum).env.power_penalty_per_w, 0.0);
  EXPECT_NE(error_of({"env.power_penalty_per_w=-1"}).find("env.power_penalty_per_w"), std::string::npos);
  EXPECT_NE(error_of({"run.energy_window_s=-1"}).find("run.energy_window_s"), std::string::npos);
  const std::string with_termination = error_of({"env.power_penalty_per_w=0.1", "tank.mode=extended_termination"});
  EXPECT_NE(with_termination.find("no lower bound"), std::string::npos) << with_termination;
}

TEST(ConfigTest, TankPortsReadAsAListOrTheFlagsTextAndReadBack) {
  const TrainConfig listed = load_train_config(
      kDoor, {"tank.ports=[{name: arm, dofs: 7, power_limit_w: 50}, {name: gripper, dofs: 2}]"});
  const std::vector<tank::TankPort> expected = {{"arm", 7, 50.0}, {"gripper", 2, std::nullopt}};
  EXPECT_EQ(listed.tank.ports, expected);
  EXPECT_EQ(load_train_config(kDoor, {"tank.ports=arm:7@50,gripper:2"}).tank.ports, expected);
  const std::string yaml = to_yaml(listed);
  EXPECT_NE(yaml.find("ports: [{name: \"arm\", dofs: 7, power_limit_w: 50}, {name: \"gripper\", dofs: 2}]"),
            std::string::npos)
      << yaml;
  EXPECT_EQ(parse_train_config(yaml, "resolved").tank.ports, expected);
  EXPECT_TRUE(load_train_config(kDoor).tank.ports.empty()) << "the presets keep the paper's single tank";
  EXPECT_NE(error_of({"tank.ports=[{name: arm, dofs: 0}]"}).find("tank.ports"), std::string::npos);
  EXPECT_NE(error_of({"tank.ports=[{name: arm, dofs: 1}, {name: arm, dofs: 1}]"}).find("'arm' is named twice"),
            std::string::npos);
  EXPECT_NE(error_of({"tank.ports=[{name: arm}]"}).find("tank.ports[0]: needs dofs"), std::string::npos);
  EXPECT_NE(error_of({"tank.ports=[{name: arm, dofs: 1, power_limit_w: fast}]"}).find("tank.ports[0].power_limit_w"),
            std::string::npos);
  EXPECT_NE(error_of({"tank.ports=arm"}).find("tank.ports: tank port 'arm' must look like"), std::string::npos);
  EXPECT_NE(error_of({"tank.ports={arm: 7}"}).find("tank.ports: expected a list of ports"), std::string::npos);
}

// The tank section walks tank/tank_fields.hpp: every setting of the list is a key under tank:, written and read
// back, refused naming that key, and with TankConfig's defaults — a setting missing from the reader or the
// writer fails here.
TEST(ConfigTest, EveryTankSettingRoundTripsThroughTheYaml) {
  // Every setting away from its default, together valid (exact rule: e_max and the refill stop apply).
  TrainConfig c = load_train_config(kPendulum);
  c.tank.initial_energy_j = 5.0;
  c.tank.threshold_j = 0.5;
  c.tank.rule = tank::UpdateRule::exact;
  c.tank.max_energy_j = 10.0;
  c.tank.smooth_band_j = 0.25;
  c.tank.smooth_profile = tank::GateProfile::linear;
  c.tank.power_limit_w = 7.0;
  c.tank.refill_stop_j = 8.0;
  c.tank.recharge_w = 3.0;
  validate(c);
  const std::string yaml = to_yaml(c);
  const TrainConfig back = parse_train_config(yaml, "resolved");
  tank::for_each_tank_field([&](const auto& setting) {
    EXPECT_NE(c.tank.*setting.member, setting.default_value()) << setting.key << ": give it a value of its own here";
    EXPECT_NE(yaml.find(std::string("\n  ") + std::string(setting.key) + ": "), std::string::npos) << setting.key << "\n" << yaml;
    EXPECT_EQ(back.tank.*setting.member, c.tank.*setting.member) << setting.key;
  });
  EXPECT_EQ(back.tank.settings(), c.tank.settings());
}

TEST(ConfigTest, EveryTankSettingIsCheckedByTheTankNamingItsKey) {
  tank::for_each_tank_field([&](const auto& setting) {
    using Value = typename std::remove_cvref_t<decltype(setting)>::value_type;
    const std::string bad = tank::is_tank_choice<Value> ? "sometimes" : ".nan";
    const std::string message = error_of({"tank." + std::string(setting.key) + "=" + bad});
    EXPECT_NE(message.find("tank." + std::string(setting.key) + " = "), std::string::npos)
        << setting.key << ": " << message;
  });
  // The tank's own rule, not a copy: its message, under the config's key.
  EXPECT_NE(error_of({"tank.threshold_j=2e9"}, kPendulum).find("tank.initial_energy_j = 1000000 must exceed threshold_j"),
            std::string::npos)
      << error_of({"tank.threshold_j=2e9"});
}

TEST(ConfigTest, TheTankDefaultsAreTheTanksOwn) {
  const TrainConfig empty = parse_train_config("", "empty");
  EXPECT_EQ(empty.tank.settings(), tank::TankConfig{});
  EXPECT_EQ(empty.tank.initial_energy_j, 1e12);  // the one default of e0 (tank/energy_tank.hpp)
}

TEST(ConfigTest, AnInfiniteObservationClipReadsBack) {
  const TrainConfig c = load_train_config(kPendulum, {"normalization.observation_clip=.inf"});
  EXPECT_TRUE(std::isinf(c.normalization.observation_clip));
  EXPECT_TRUE(std::isinf(parse_train_config(to_yaml(c), "resolved").normalization.observation_clip));
}

TEST(ConfigTest, ResolvedYamlReadsBackToTheSameConfig) {
  const TrainConfig c = load_train_config(kPendulum, {"sac.tau=0.0123456789", "sac.hidden_layers=[7,9]"});
  const std::string yaml = to_yaml(c);
  EXPECT_EQ(to_yaml(parse_train_config(yaml, "resolved")), yaml);
  EXPECT_DOUBLE_EQ(parse_train_config(yaml, "resolved").sac.tau, 0.0123456789);
}

TEST(ConfigTest, ResumeAcceptsOnlyMoreTrainingEpisodes) {
  const TrainConfig saved = load_train_config(kPendulum);
  EXPECT_EQ(resume_incompatibility(saved, load_train_config(kPendulum, {"schedule.training_episodes=300"})), "");
  EXPECT_EQ(resume_incompatibility(saved, load_train_config(kPendulum, {"run.threads=2"})), "");
  EXPECT_EQ(resume_incompatibility(saved, load_train_config(kPendulum, {"sac.learner=fused"})), "");
  EXPECT_NE(resume_incompatibility(saved, load_train_config(kPendulum, {"sac.hidden_layers=[64]"})).find("sac.hidden_layers"),
            std::string::npos);
  EXPECT_NE(resume_incompatibility(saved, load_train_config(kPendulum, {"sac.tau=0.1"})).find("sac.tau"),
            std::string::npos);
  EXPECT_NE(resume_incompatibility(saved, load_train_config(kPendulum, {"env.force=\"rod:0,1,0\""})).find("env.force"),
            std::string::npos);
  EXPECT_NE(resume_incompatibility(saved, load_train_config(kPendulum, {"schedule.training_episodes=10"}))
                .find("schedule.training_episodes"),
            std::string::npos);
}

}  // namespace
}  // namespace etank::config
