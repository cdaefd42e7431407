#include "rl/trainer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/seeds.hpp"
#include "rl/agent.hpp"
#include "rl/checkpoint.hpp"
#include "rl/divergence_guard.hpp"
#include "rl/epoch_stats.hpp"
#include "rl/loop_state.hpp"
#include "rl/memory_budget.hpp"
#include "rl/policy_evaluation.hpp"
#include "rl/replay_buffer.hpp"
#include "rl/run_files.hpp"
#include "rl/torchscript.hpp"
#include "tank/energy_window.hpp"

namespace etank::rl {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The replay buffer is the one large allocation: refused with the figures when it cannot fit.
ReplayBuffer checked_replay_buffer(const config::TrainConfig& config, const core::EnvSpec& spec) {
  check_training_memory(config, spec.observation_size, spec.action_size);
  return ReplayBuffer(static_cast<std::size_t>(config.sac.buffer_capacity), spec.observation_size, spec.action_size);
}

// The training episode in progress.
struct Episode {
  bool running = false, depleted = false;
  int steps = 0;
  double episode_return = 0.0;
  double energy_spent_j = 0.0;       // ê of the episode so far (the environment reports it cumulated)
  std::vector<double> port_spent_j;  // ê of each port so far (the environment reports it cumulated)
};

// One training run in progress, set up anew or resumed from its directory. The public methods are the steps
// of train() below; everything between them lives here.
class Training {
 public:
  Training(const config::TrainConfig& config, const TrainOptions& options);

  bool finished() const { return state_.epoch >= config_.schedule.training_episodes || interrupted_; }
  // Asks the stop callback; once it said yes the run stays stopped (no update, no epoch end after it).
  bool stopping() {
    if (!interrupted_ && options_.stop_requested && options_.stop_requested()) interrupted_ = true;
    return interrupted_;
  }
  bool already_complete() const { return already_complete_; }
  void start();             // writes config.yaml, progress.csv and the session record
  void collect_warmup();    // rlkit: the learning_starts steps before epoch 1 (nothing to do with sb3)
  void collect_rollout();   // train_freq env steps; interleaved updates among them
  void train_after_rollout();
  bool at_epoch_end() const {
    const std::int64_t in_epochs = state_.env_steps - schedule_.steps_before_epochs();
    return in_epochs > 0 && in_epochs % schedule_.steps_per_epoch() == 0;
  }
  void end_epoch();         // log, evaluate, checkpoint
  TrainSummary summary() const;

 private:
  void collect_step(int step_in_rollout);
  void start_episode();
  void cut_episode();
  void book_port_energy(std::span<const double> port_spent_j);
  void start_epoch_stats();
  void check_episode_length(const core::StepResult& result) const;
  void update_once();
  bool may_update() const {
    return buffer_.size() >= static_cast<std::size_t>(config_.sac.batch_size) &&
           state_.env_steps >= config_.schedule.learning_starts;
  }
  double learning_rate(double initial) const;
  EvaluationScore evaluate();
  void save_checkpoints(bool improved, bool evaluated);
  void resume_from_checkpoint();
  void restore_newest_complete_checkpoint();
  json restore_checkpoint(const fs::path& checkpoint);
  void from_json_checked(const json& trainer_state, const fs::path& checkpoint);
  template <class Write>
  void write_keeping_last_checkpoint(Write write) const;
  std::string at_env_step() const {
    return fmt::format("epoch {}, env step {}", state_.epoch + 1, state_.env_steps + 1);
  }

  const config::TrainConfig& config_;
  const TrainOptions& options_;
  const config::ScheduleSection& schedule_;
  std::unique_ptr<core::Env> env_, eval_env_;
  SacAgent agent_;
  ReplayBuffer buffer_;
  LoopState state_;
  DivergenceGuard guard_;
  std::vector<std::string> progress_rows_;
  bool already_complete_ = false;
  bool interrupted_ = false;
  int last_checkpoint_epoch_ = 0;

  std::uniform_real_distribution<double> uniform_action_{-1.0, 1.0};
  std::normal_distribution<double> action_noise_;
  std::vector<double> observation_, next_observation_, action_;
  std::vector<std::string> port_names_;
  std::optional<tank::EnergyWindow> energy_window_;  // run.energy_window_s > 0 only
  Episode episode_;
  EpochStats epoch_;
  std::chrono::steady_clock::time_point epoch_start_;
  double tank_level_j_ = 0.0;
  TrainSummary summary_;
};

Training::Training(const config::TrainConfig& config, const TrainOptions& options)
    : config_(config),
      options_(options),
      schedule_(config.schedule),
      env_(options.make_env(config.schedule.training_episode_steps)),
      agent_(config, env_->spec().observation_size, env_->spec().action_size, io::derive_seed(config.run.seed, 0)),
      buffer_(checked_replay_buffer(config, env_->spec())),
      guard_(options.run_dir / "checkpoints", 0),
      action_noise_(0.0, config.exploration.action_noise_std),
      observation_(env_->spec().observation_size),
      next_observation_(env_->spec().observation_size),
      action_(env_->spec().action_size),
      port_names_(env_->spec().tank_port_names),
      tank_level_j_(config.tank.initial_energy_j) {
  if (config.run.energy_window_s > 0.0) {
    const double steps = std::round(config.run.energy_window_s / env_->spec().control_dt_s);
    energy_window_.emplace(static_cast<std::size_t>(std::max(1.0, steps)));
  }
  start_epoch_stats();
  state_.env_rng.seed(io::derive_seed(config.run.seed, 1));
  state_.sample_rng.seed(io::derive_seed(config.run.seed, 2));
  state_.explore_rng.seed(io::derive_seed(config.run.seed, 3));
  const fs::path latest = options.run_dir / "checkpoints" / "latest";
  // A run killed before its first checkpoint has nothing to restore: resuming it starts it over.
  if (options.resume && (fs::exists(latest) || fs::exists(previous_checkpoint(latest)))) resume_from_checkpoint();
  if (config.evaluation.every_episodes > 0) eval_env_ = options.make_env(config.evaluation.episode_steps);
}

// checkpoints/latest, or checkpoints/previous when latest is damaged (said on the log); the trainer's own
// state and the progress rows up to that epoch.
void Training::resume_from_checkpoint() {
  restore_newest_complete_checkpoint();
  progress_rows_ = read_progress_rows(options_.run_dir, state_.epoch);
  guard_.checkpoint_written(state_.epoch);
  last_checkpoint_epoch_ = state_.epoch;
  already_complete_ = finished();
}

void Training::restore_newest_complete_checkpoint() {
  const fs::path latest = options_.run_dir / "checkpoints" / "latest", previous = previous_checkpoint(latest);
  try {
    from_json_checked(restore_checkpoint(latest), latest);
    return;
  } catch (const CheckpointDamaged& damage) {
    if (!fs::exists(previous))
      throw UserError(fmt::format("{}; there is no previous checkpoint to fall back to, so the run cannot resume "
                                  "(start it over with etank train --overwrite)", damage.what()));
    try {
      from_json_checked(restore_checkpoint(previous), previous);
    } catch (const CheckpointDamaged& older) {
      throw UserError(fmt::format("{}; the previous one is damaged too ({}), so the run cannot resume",
                                  damage.what(), older.what()));
    }
    if (options_.log)
      *options_.log << fmt::format("{}: resuming from {} (epoch {}) instead\n", damage.what(), previous.string(),
                                   state_.epoch);
    // Not kept: the next checkpoint must not make the damaged one the previous generation.
    std::error_code ignored;
    fs::remove_all(latest, ignored);
  }
}

// Loads a checkpoint into the agent and the buffer (when it holds one); CheckpointDamaged leaves both as
// they were: the files are verified before anything is restored.
json Training::restore_checkpoint(const fs::path& checkpoint) {
  ReplayBuffer* restore_buffer = checkpoint_has_buffer(checkpoint) ? &buffer_ : nullptr;
  return load_checkpoint(checkpoint, agent_, restore_buffer);
}

void Training::from_json_checked(const json& trainer_state, const fs::path& checkpoint) {
  try {
    from_json(trainer_state, state_);
  } catch (const json::exception& error) {
    throw UserError(fmt::format("checkpoint {}: the trainer section of agent.json is unusable ({})",
                                checkpoint.string(), error.what()));
  }
}

// A file the run cannot write (a full disk, a lost mount) stops it with the cause and what survived.
template <class Write>
void Training::write_keeping_last_checkpoint(Write write) const {
  try {
    write();
  } catch (const io::WriteError& failure) {  // not the guard's refusals: they say what was kept themselves
    const fs::path latest = options_.run_dir / "checkpoints" / "latest";
    throw UserError(fmt::format("{}; {}", failure.what(),
                                last_checkpoint_epoch_ > 0
                                    ? fmt::format("the last complete checkpoint ({}, epoch {}) is unchanged: "
                                                  "--resume continues from it",
                                                  latest.string(), last_checkpoint_epoch_)
                                    : std::string("no checkpoint had been written yet")));
  }
}

void Training::start() {
  write_progress(options_.run_dir, progress_rows_, port_names_);
  write_run_config(options_.run_dir, config_);  // what this run really uses
  record_session(options_.run_dir, state_.epoch);
  epoch_start_ = std::chrono::steady_clock::now();
}

double Training::learning_rate(double initial) const {
  if (config_.sac.lr_schedule == config::LrSchedule::constant) return initial;
  const double progress = static_cast<double>(state_.env_steps) / static_cast<double>(config_.total_env_steps());
  return initial * std::max(1e-8, 1.0 - progress);
}

// rlkit collects min_num_steps_before_training with the exploration policy before its first epoch, episodes
// cut at max_path_length and the last one where the warm-up ends; every epoch then starts a fresh episode.
void Training::collect_warmup() {
  if (schedule_.loop != config::TrainingLoop::rlkit || state_.env_steps >= schedule_.learning_starts) return;
  if (config_.exploration.sde_resample == config::SdeResample::rollout) {
    agent_.reset_exploration(state_.explore_rng);
    summary_.exploration_resets += 1;
  }
  for (int k = 0; state_.env_steps < schedule_.learning_starts; ++k) {
    if (stopping()) return;
    collect_step(k);
  }
  cut_episode();
  start_epoch_stats();  // the warm-up belongs to no epoch's row
  epoch_start_ = std::chrono::steady_clock::now();
}

// Ends the episode in progress where the loop (not the environment) says so: its next step starts a new one.
void Training::cut_episode() {
  if (!episode_.running) return;
  epoch_.end_episode(episode_.episode_return, episode_.energy_spent_j);
  episode_.running = false;
}

void Training::collect_rollout() {
  if (stopping()) return;
  if (config_.exploration.sde_resample == config::SdeResample::rollout) {
    agent_.reset_exploration(state_.explore_rng);  // SB3 resets gSDE's noise at every rollout start
    summary_.exploration_resets += 1;
  }
  for (int k = 0; k < schedule_.train_freq; ++k) {
    if (stopping()) return;
    collect_step(k);
    if (schedule_.update_order != config::UpdateOrder::interleaved) continue;
    // This step's share of the rollout's gradient steps: floor((k+1)·G/F) − floor(k·G/F).
    const std::int64_t gradient_steps = schedule_.gradient_steps, rollout = schedule_.train_freq;
    const std::int64_t due = (k + 1) * gradient_steps / rollout - k * gradient_steps / rollout;
    for (std::int64_t u = 0; u < due && may_update(); ++u) update_once();
  }
}

void Training::train_after_rollout() {
  if (interrupted_ || schedule_.update_order != config::UpdateOrder::after_rollout) return;
  // SB3 trains after a rollout once more than learning_starts steps have been collected.
  if (state_.env_steps <= schedule_.learning_starts) return;
  for (int u = 0; u < schedule_.gradient_steps && may_update(); ++u) update_once();
}

void Training::start_episode() {
  const auto reset = env_->reset(state_.env_rng());
  guard_.check_values([&] { return at_env_step(); }, "the reset observation", reset.observation);
  observation_.assign(reset.observation.begin(), reset.observation.end());
  agent_.observations().update(observation_);
  if (config_.exploration.sde_resample == config::SdeResample::episode) {
    agent_.reset_exploration(state_.explore_rng);
    summary_.exploration_resets += 1;
  }
  episode_ = Episode{true, false, 0, 0.0, 0.0, std::vector<double>(port_names_.size(), 0.0)};
  if (energy_window_) energy_window_->reset();
  summary_.episodes_started += 1;
}

void Training::start_epoch_stats() {
  epoch_ = EpochStats(port_names_.size());
  if (energy_window_) energy_window_->clear_max();
}

// Each port's share of this step: the increase of its cumulated ê since the previous step of the episode.
void Training::book_port_energy(std::span<const double> port_spent_j) {
  if (port_spent_j.size() != port_names_.size()) {
    throw UserError(fmt::format("environment '{}' reported the energy of {} tank ports at {}, its spec names {}",
                                env_->spec().name, port_spent_j.size(), at_env_step(), port_names_.size()));
  }
  for (std::size_t p = 0; p < port_spent_j.size(); ++p) {
    epoch_.port_energy_spent_j[p] += port_spent_j[p] - episode_.port_spent_j[p];
    episode_.port_spent_j[p] = port_spent_j[p];
  }
}

// The episode length is the schedule's, not whatever the environment happens to default to: an environment
// that cuts earlier or later than asked would train on another schedule without a word.
void Training::check_episode_length(const core::StepResult& result) const {
  const bool limit_reached = episode_.steps >= schedule_.training_episode_steps;
  if (result.truncated != (limit_reached && !result.terminated) && !(result.truncated && result.terminated)) {
    throw UserError(fmt::format(
        "environment '{}' {} the episode after {} steps, but schedule.training_episode_steps = {}: its factory "
        "does not apply the requested episode length",
        env_->spec().name, result.truncated ? "truncated" : "did not truncate", episode_.steps,
        schedule_.training_episode_steps));
  }
}

void Training::collect_step(int step_in_rollout) {
  (void)step_in_rollout;
  const auto where = [&] { return at_env_step(); };
  if (!episode_.running) start_episode();
  const bool warming_up = state_.env_steps < schedule_.learning_starts;
  if (warming_up && config_.exploration.warmup == config::Warmup::random) {
    for (double& a : action_) a = uniform_action_(state_.explore_rng);
  } else {
    agent_.act(observation_, action_, /*deterministic=*/false, state_.explore_rng);
    guard_.check_values(where, "the policy's action", action_);
  }
  if (config_.exploration.action_noise_std > 0.0)
    for (double& a : action_) a = std::clamp(a + action_noise_(state_.explore_rng), -1.0, 1.0);

  const core::StepResult result = env_->step(action_);
  guard_.check_reward(where, result.reward);
  guard_.check_values(where, "the observation", result.observation);
  next_observation_.assign(result.observation.begin(), result.observation.end());
  episode_.steps += 1;
  check_episode_length(result);
  const bool episode_over = result.terminated || result.truncated;

  // Store raw values; normalisation statistics follow the data the agent has seen.
  buffer_.add({observation_, action_, result.reward, next_observation_, result.terminated, result.truncated});
  agent_.observations().update(next_observation_);
  agent_.rewards().update(result.reward, episode_over);
  state_.env_steps += 1;
  episode_.episode_return += result.reward;
  episode_.energy_spent_j = result.info.energy_spent_j;
  epoch_.epoch_return += result.reward;
  epoch_.energy_spent_j += result.info.delta_e_j;
  if (energy_window_) energy_window_->add(result.info.delta_e_j);
  book_port_energy(result.info.tank_port_spent_j);
  tank_level_j_ = result.info.tank_level_j;
  if (result.info.tank_depleted && !episode_.depleted) {
    episode_.depleted = true;
    epoch_.depletions += 1;
  }
  if (episode_over) {
    epoch_.end_episode(episode_.episode_return, result.info.energy_spent_j);
    episode_.running = false;
  }
  observation_.swap(next_observation_);

  const std::int64_t in_epochs = state_.env_steps - schedule_.steps_before_epochs();
  if (options_.log && options_.progress_bar && state_.env_steps % 250 == 0 && in_epochs > 0) {
    const std::int64_t in_epoch = (in_epochs - 1) % schedule_.steps_per_epoch() + 1;
    *options_.log << fmt::format("\repoch {}/{}  step {}/{}  tank {:.3f} J  depletions {}   ", state_.epoch + 1,
                                 schedule_.training_episodes, in_epoch, schedule_.steps_per_epoch(), tank_level_j_,
                                 epoch_.depletions)
                  << std::flush;
  }
}

void Training::update_once() {
  buffer_.sample(state_.sample_rng, agent_.learner().batch(), agent_.observations(), agent_.rewards());
  const UpdateStats stats =
      agent_.learner().update(learning_rate(config_.sac.actor_lr), learning_rate(config_.sac.critic_lr));
  guard_.check_update(fmt::format("epoch {}, gradient step {}", state_.epoch + 1, state_.grad_steps + 1), stats);
  state_.grad_steps += 1;
  epoch_.updates += 1;
  epoch_.alpha_sum += stats.alpha;
  epoch_.actor_loss_sum += stats.actor_loss;
  epoch_.critic_loss_sum += stats.critic_loss;
}

// The periodic evaluation that picks checkpoints/best (policy_evaluation.hpp), seeded per epoch.
EvaluationScore Training::evaluate() {
  const std::uint64_t seed = periodic_evaluation_seed(config_.run.seed, state_.epoch);
  return deterministic_evaluation(agent_, *eval_env_, {config_.evaluation.episodes, config_.evaluation.episode_steps,
                                                       seed, state_.epoch},
                                  guard_);
}

void Training::end_epoch() {
  const double epoch_wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_start_).count();
  if (schedule_.loop == config::TrainingLoop::rlkit) cut_episode();  // rlkit's epochs start fresh episodes
  state_.epoch += 1;
  state_.wall_s += epoch_wall_s;
  const bool evaluation_due = eval_env_ && state_.epoch % config_.evaluation.every_episodes == 0;
  const EvaluationScore score = evaluation_due ? evaluate() : EvaluationScore{kNaN, kNaN};
  const double eval_return = score.mean_return;

  EpochRow row;
  row.epoch = state_.epoch;
  row.env_steps = state_.env_steps;
  row.grad_steps = state_.grad_steps;
  row.wall_s = state_.wall_s;
  row.steps_per_s = epoch_wall_s > 0.0 ? schedule_.steps_per_epoch() / epoch_wall_s : kNaN;
  epoch_.fill(row);
  row.eval_return = eval_return;
  row.eval_success = score.success_rate;
  row.max_window_energy_j = energy_window_ ? energy_window_->max_j() : kNaN;
  progress_rows_.push_back(progress_row_text(row));
  write_keeping_last_checkpoint([&] { write_progress(options_.run_dir, progress_rows_, port_names_); });

  const bool improved = std::isfinite(eval_return) && eval_return > state_.best_score;
  if (improved) state_.best_score = eval_return;
  if (options_.log) {
    const double eta_s = epoch_wall_s * (schedule_.training_episodes - state_.epoch);
    const std::string evaluation =
        evaluation_due ? fmt::format("  eval {:.1f}{}", eval_return, improved ? " (best)" : "") : "";
    *options_.log << fmt::format("{}epoch {}/{}  {:.0f} steps/s  ETA {:.0f} s  return {:.1f}  episodes {}  "
                                 "energy {:.3f} J  depletions {}{}\n",
                                 options_.progress_bar ? "\r" : "", state_.epoch, schedule_.training_episodes,
                                 row.steps_per_s, eta_s, row.epoch_return, row.episodes, row.epoch_energy_spent_j,
                                 row.depletions, evaluation)
                  << std::flush;
  }
  // Checkpoints hold the random engines, not the distributions' cached deviates: drop those here so that a run
  // resumed from this point draws exactly what an uninterrupted one does.
  action_noise_.reset();
  agent_.discard_cached_noise();
  write_keeping_last_checkpoint([&] { save_checkpoints(improved, evaluation_due); });
  if (std::isfinite(row.mean_episode_return)) summary_.last_mean_episode_return = row.mean_episode_return;
  start_epoch_stats();
  epoch_start_ = std::chrono::steady_clock::now();
}

// checkpoints/latest (with the buffer unless disabled) when due, checkpoints/best when the evaluation improved,
// checkpoints/evaluated/epoch_N at every evaluation when asked (to re-select "best" another way afterwards),
// and policy.pt from the checkpoint the run's users load (evaluation.policy).
void Training::save_checkpoints(bool improved, bool evaluated) {
  const bool latest_due =
      state_.epoch % config_.run.checkpoint_every_epochs == 0 || state_.epoch == schedule_.training_episodes;
  const bool keep_evaluated = evaluated && config_.run.keep_evaluated_checkpoints;
  if (latest_due || improved || keep_evaluated) guard_.check_learner(state_.epoch, agent_.learner());
  const bool policy_is_best = config_.evaluation.policy == config::RunPolicy::best;
  const fs::path checkpoints = options_.run_dir / "checkpoints";
  if (latest_due) {
    save_checkpoint(checkpoints / "latest", agent_, to_json(state_), config_.run.buffer_checkpoint ? &buffer_ : nullptr,
                    KeepPrevious::yes);
    if (!policy_is_best) export_deterministic_actor(agent_, options_.run_dir / kPolicyFile);
    guard_.checkpoint_written(state_.epoch);
    last_checkpoint_epoch_ = state_.epoch;
  }
  if (keep_evaluated) {
    save_checkpoint(evaluated_checkpoint_dir(options_.run_dir, state_.epoch), agent_, to_json(state_), nullptr);
  }
  if (improved) {
    save_checkpoint(checkpoints / "best", agent_, to_json(state_), nullptr);
    if (policy_is_best) export_deterministic_actor(agent_, options_.run_dir / kPolicyFile);
  }
}

TrainSummary Training::summary() const {
  TrainSummary s = summary_;
  s.already_complete = already_complete_;
  s.interrupted = interrupted_;
  s.last_checkpoint_epoch = last_checkpoint_epoch_;
  s.epochs_done = state_.epoch;
  s.epochs_total = schedule_.training_episodes;
  s.env_steps = state_.env_steps;
  s.grad_steps = state_.grad_steps;
  s.best_eval_return = std::isfinite(state_.best_score) ? state_.best_score : kNaN;
  return s;
}

}  // namespace

TrainSummary train(const config::TrainConfig& config, const TrainOptions& options) {
  Training run(config, options);
  if (run.already_complete()) return run.summary();  // nothing to do, nothing rewritten
  run.start();
  run.collect_warmup();
  while (!run.finished()) {
    run.collect_rollout();
    run.train_after_rollout();
    if (!run.finished() && run.at_epoch_end()) run.end_epoch();
  }
  return run.summary();
}

}  // namespace etank::rl
