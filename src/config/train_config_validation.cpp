// TrainConfig's ranges: every field a run could not use is refused with one message naming the key, its value
// and the rule, before anything runs (the CLI prints it and exits non-zero).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "config/number_text.hpp"
#include "config/train_config.hpp"
#include "io/error.hpp"
#include "tank/energy_tank.hpp"
#include "tank/tank_ports.hpp"

namespace etank::config {
namespace {

[[noreturn]] void range_error(const std::string& key, const std::string& value, const std::string& rule) {
  throw UserError(fmt::format("config: {} = {}: {}", key, value, rule));
}

void require_positive(const std::string& key, double value) {
  if (!(std::isfinite(value) && value > 0.0)) range_error(key, number_text(value), "must be a finite number > 0");
}

void require_at_least(const std::string& key, std::int64_t value, std::int64_t minimum) {
  if (value < minimum) range_error(key, std::to_string(value), fmt::format("must be >= {}", minimum));
}

void require_in(const std::string& key, std::int64_t value, std::int64_t minimum, std::int64_t maximum) {
  if (value < minimum || value > maximum)
    range_error(key, std::to_string(value), fmt::format("must be in [{}, {}]", minimum, maximum));
}

}  // namespace

void validate(const TrainConfig& c) {
  if (c.env.name.empty()) range_error("env.name", "''", "must name an environment");
  if (!(std::isfinite(c.env.passivity_tolerance_j) && c.env.passivity_tolerance_j >= 0.0))
    range_error("env.passivity_tolerance_j", number_text(c.env.passivity_tolerance_j), "must be a finite number >= 0");
  if (!(std::isfinite(c.env.power_penalty_per_w) && c.env.power_penalty_per_w >= 0.0))
    range_error("env.power_penalty_per_w", number_text(c.env.power_penalty_per_w), "must be a finite number >= 0");
  if (c.env.power_penalty_per_w > 0.0 && c.tank.mode == core::TankMode::extended_termination)
    range_error("env.power_penalty_per_w", number_text(c.env.power_penalty_per_w),
                "cannot train with tank.mode = extended_termination: the penalised reward has no lower bound");
  if (!(std::isfinite(c.run.energy_window_s) && c.run.energy_window_s >= 0.0))
    range_error("run.energy_window_s", number_text(c.run.energy_window_s), "must be a finite duration >= 0 s");
  // The tank's own rules, one source: its error names the setting by its key in tank/tank_fields.hpp.
  try {
    tank::validate(c.tank.settings());
  } catch (const tank::TankConfigError& error) {
    throw UserError(fmt::format("config: tank.{} = {} {}", error.key(), error.value(), error.rule()));
  }
  if (!c.tank.ports.empty()) {
    try {
      tank::validate_ports(c.tank.ports);
    } catch (const std::invalid_argument& error) {
      range_error("tank.ports", fmt::format("'{}'", tank::to_string(c.tank.ports)), error.what());
    }
  }

  require_positive("sac.actor_lr", c.sac.actor_lr);
  require_positive("sac.critic_lr", c.sac.critic_lr);
  if (!(c.sac.gamma >= 0.0 && c.sac.gamma <= 1.0)) range_error("sac.gamma", number_text(c.sac.gamma), "must be in [0, 1]");
  if (!(c.sac.tau > 0.0 && c.sac.tau <= 1.0)) range_error("sac.tau", number_text(c.sac.tau), "must be in (0, 1]");
  require_at_least("sac.target_update_period", c.sac.target_update_period, 1);
  require_at_least("sac.batch_size", c.sac.batch_size, 1);
  require_at_least("sac.buffer_capacity", c.sac.buffer_capacity, 1);
  if (c.sac.batch_size > c.sac.buffer_capacity)
    range_error("sac.batch_size", std::to_string(c.sac.batch_size),
                fmt::format("must not exceed sac.buffer_capacity ({})", c.sac.buffer_capacity));
  if (c.sac.hidden_layers.empty()) range_error("sac.hidden_layers", "[]", "needs at least one layer");
  for (int size : c.sac.hidden_layers)
    if (size < 1 || size > 65536)
      range_error("sac.hidden_layers", fmt::format("[{}]", fmt::join(c.sac.hidden_layers, ", ")),
                  "every layer size must be in [1, 65536]");
  require_positive("sac.initial_alpha", c.sac.initial_alpha);
  if (!std::isfinite(c.sac.target_entropy))
    range_error("sac.target_entropy", number_text(c.sac.target_entropy), "must be finite");

  // Bounded so that step counters and the total (training_episodes × training_episode_steps) fit comfortably.
  require_in("schedule.training_episodes", c.schedule.training_episodes, 1, 10'000'000);
  require_in("schedule.training_episode_steps", c.schedule.training_episode_steps, 1, 100'000'000);
  require_at_least("schedule.learning_starts", c.schedule.learning_starts, 0);
  require_at_least("schedule.epoch_steps", c.schedule.epoch_steps, 0);
  if (c.schedule.loop == TrainingLoop::sb3 && c.schedule.epoch_steps != 0 &&
      c.schedule.epoch_steps != c.schedule.training_episode_steps)
    range_error("schedule.epoch_steps", std::to_string(c.schedule.epoch_steps),
                fmt::format("with schedule.loop = sb3 an epoch is one training episode: leave it 0 or set it to "
                            "schedule.training_episode_steps ({}); schedule.loop = rlkit decouples them",
                            c.schedule.training_episode_steps));
  if (c.schedule.loop == TrainingLoop::rlkit && c.schedule.epoch_steps == 0)
    range_error("schedule.epoch_steps", "0", "schedule.loop = rlkit needs the env steps collected per epoch");
  const int epoch = c.schedule.steps_per_epoch();
  require_in("schedule.epoch_steps", epoch, 1, 100'000'000);
  require_in("schedule.train_freq", c.schedule.train_freq, 1, epoch);
  if (epoch % c.schedule.train_freq != 0)
    range_error("schedule.train_freq", std::to_string(c.schedule.train_freq),
                fmt::format("must divide the steps of an epoch ({}) so that every epoch ends with a rollout", epoch));
  require_in("schedule.gradient_steps", c.schedule.gradient_steps, 0, 1'000'000);

  require_at_least("evaluation.every_episodes", c.evaluation.every_episodes, 0);
  require_at_least("evaluation.episodes", c.evaluation.episodes, 1);
  require_in("evaluation.episode_steps", c.evaluation.episode_steps, 1, 100'000'000);
  if (c.evaluation.policy == RunPolicy::best && c.evaluation.every_episodes == 0)
    range_error("evaluation.policy", "best",
                "needs evaluations to pick from (evaluation.every_episodes > 0); use evaluation.policy = last");

  if (!(std::isfinite(c.exploration.log_std_init) && std::fabs(c.exploration.log_std_init) <= 20.0))
    range_error("exploration.log_std_init", number_text(c.exploration.log_std_init), "must be in [-20, 20]");
  if (!(std::isfinite(c.exploration.action_noise_std) && c.exploration.action_noise_std >= 0.0))
    range_error("exploration.action_noise_std", number_text(c.exploration.action_noise_std), "must be >= 0");

  if (!(c.normalization.observation_clip > 0.0))
    range_error("normalization.observation_clip", number_text(c.normalization.observation_clip),
                "must be > 0 (.inf: no clipping)");
  require_positive("normalization.reward_clip", c.normalization.reward_clip);

  require_in("run.threads", c.run.threads, 0, 256);
  require_at_least("run.checkpoint_every_epochs", c.run.checkpoint_every_epochs, 1);
}

}  // namespace etank::config
