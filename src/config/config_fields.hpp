#pragma once
// Internal to config/: the one list of TrainConfig's fields and the names of its enums, shared by the reader
// (train_config.cpp) and the writer (train_config_writer.cpp) so that both always agree on every key.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "config/train_config.hpp"
#include "tank/tank_fields.hpp"

namespace etank::config::fields {

// Calls v.section(name) for each section and v.field(key, member) for each of its keys, in file order, then
// v.done(). Config is TrainConfig or const TrainConfig.
template <class Config, class Visitor>
void visit_fields(Config& c, Visitor& v) {
  v.section("env");
  v.field("name", c.env.name);
  v.field("force", c.env.force);
  v.field("periodic_force", c.env.periodic_force);
  v.field("passivity_tolerance_j", c.env.passivity_tolerance_j);
  v.field("power_penalty_per_w", c.env.power_penalty_per_w);
  v.section("tank");
  v.field("mode", c.tank.mode);
  tank::for_each_tank_field([&](const auto& setting) { v.field(std::string(setting.key), c.tank.*setting.member); });
  v.field("ports", c.tank.ports);
  v.section("sac");
  v.field("learner", c.sac.learner);
  v.field("actor_lr", c.sac.actor_lr);
  v.field("critic_lr", c.sac.critic_lr);
  v.field("lr_schedule", c.sac.lr_schedule);
  v.field("gamma", c.sac.gamma);
  v.field("tau", c.sac.tau);
  v.field("target_update_period", c.sac.target_update_period);
  v.field("batch_size", c.sac.batch_size);
  v.field("buffer_capacity", c.sac.buffer_capacity);
  v.field("hidden_layers", c.sac.hidden_layers);
  v.field("initial_alpha", c.sac.initial_alpha);
  v.field("target_entropy_auto", c.sac.target_entropy_auto);
  v.field("target_entropy", c.sac.target_entropy);
  v.section("schedule");
  v.field("loop", c.schedule.loop);
  v.field("training_episodes", c.schedule.training_episodes);
  v.field("training_episode_steps", c.schedule.training_episode_steps);
  v.field("epoch_steps", c.schedule.epoch_steps);
  v.field("learning_starts", c.schedule.learning_starts);
  v.field("train_freq", c.schedule.train_freq);
  v.field("gradient_steps", c.schedule.gradient_steps);
  v.field("update_order", c.schedule.update_order);
  v.section("evaluation");
  v.field("every_episodes", c.evaluation.every_episodes);
  v.field("episodes", c.evaluation.episodes);
  v.field("episode_steps", c.evaluation.episode_steps);
  v.field("policy", c.evaluation.policy);
  v.section("exploration");
  v.field("mode", c.exploration.mode);
  v.field("log_std_init", c.exploration.log_std_init);
  v.field("full_std", c.exploration.full_std);
  v.field("use_expln", c.exploration.use_expln);
  v.field("learn_features", c.exploration.learn_features);
  v.field("sde_resample", c.exploration.sde_resample);
  v.field("warmup", c.exploration.warmup);
  v.field("action_noise_std", c.exploration.action_noise_std);
  v.section("normalization");
  v.field("observations", c.normalization.observations);
  v.field("rewards", c.normalization.rewards);
  v.field("observation_clip", c.normalization.observation_clip);
  v.field("reward_clip", c.normalization.reward_clip);
  v.section("run");
  v.field("seed", c.run.seed);
  v.field("threads", c.run.threads);
  v.field("checkpoint_every_epochs", c.run.checkpoint_every_epochs);
  v.field("buffer_checkpoint", c.run.buffer_checkpoint);
  v.field("keep_evaluated_checkpoints", c.run.keep_evaluated_checkpoints);
  v.field("energy_window_s", c.run.energy_window_s);
  v.done();
}

// Every enum of the configuration with its names: read, written and listed in errors from one table each.
template <class E, std::size_t N>
using NameTable = std::array<std::pair<E, std::string_view>, N>;

constexpr NameTable<ExplorationMode, 2> names_table(ExplorationMode) {
  return {{{ExplorationMode::gsde, "gsde"}, {ExplorationMode::gaussian, "gaussian"}}};
}
constexpr NameTable<LrSchedule, 2> names_table(LrSchedule) {
  return {{{LrSchedule::constant, "constant"}, {LrSchedule::linear, "linear"}}};
}
constexpr NameTable<Warmup, 2> names_table(Warmup) { return {{{Warmup::policy, "policy"}, {Warmup::random, "random"}}}; }
constexpr NameTable<UpdateOrder, 2> names_table(UpdateOrder) {
  return {{{UpdateOrder::after_rollout, "after_rollout"}, {UpdateOrder::interleaved, "interleaved"}}};
}
constexpr NameTable<SdeResample, 2> names_table(SdeResample) {
  return {{{SdeResample::rollout, "rollout"}, {SdeResample::episode, "episode"}}};
}
constexpr NameTable<RunPolicy, 2> names_table(RunPolicy) { return {{{RunPolicy::best, "best"}, {RunPolicy::last, "last"}}}; }
constexpr NameTable<LearnerKind, 2> names_table(LearnerKind) {
  return {{{LearnerKind::autograd, "autograd"}, {LearnerKind::fused, "fused"}}};
}
constexpr NameTable<TrainingLoop, 2> names_table(TrainingLoop) {
  return {{{TrainingLoop::sb3, "sb3"}, {TrainingLoop::rlkit, "rlkit"}}};
}
// The tank's own enums keep their names in tank/ (dependency-free); the table is built from them.
inline NameTable<core::TankMode, core::kTankModes.size()> names_table(core::TankMode) {
  NameTable<core::TankMode, core::kTankModes.size()> table{};
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = {core::kTankModes[i], core::to_string(core::kTankModes[i])};
  return table;
}
inline NameTable<tank::UpdateRule, 2> names_table(tank::UpdateRule) {
  return {{{tank::UpdateRule::no_refill, tank::to_string(tank::UpdateRule::no_refill)},
           {tank::UpdateRule::exact, tank::to_string(tank::UpdateRule::exact)}}};
}
inline NameTable<tank::GateProfile, 2> names_table(tank::GateProfile) {
  return {{{tank::GateProfile::cosine, tank::to_string(tank::GateProfile::cosine)},
           {tank::GateProfile::linear, tank::to_string(tank::GateProfile::linear)}}};
}

template <class E>
std::string names_of() {
  std::string names;
  for (const auto& [value, name] : names_table(E{})) names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

template <class E>
std::optional<E> enum_from(std::string_view text) {
  for (const auto& [value, name] : names_table(E{}))
    if (name == text) return value;
  return std::nullopt;
}

template <class E>
std::string_view enum_text(E value) {
  for (const auto& [entry, name] : names_table(E{}))
    if (entry == value) return name;
  return "?";
}

template <class T>
constexpr bool is_config_enum = std::is_enum_v<T>;

}  // namespace etank::config::fields
