#include "rl/trainer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cfloat>
#include <cmath>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>
#include <utility>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"
#include "rl/agent.hpp"
#include "rl/checkpoint.hpp"
#include "rl/replay_buffer.hpp"
#include "rl/torchscript.hpp"

namespace etank::rl {
namespace fs = std::filesystem;
using nlohmann::json;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<std::string> kProgressColumns = {
    "epoch",        "env_steps",       "grad_steps",  "wall_s",     "epoch_return",  "mean_episode_return",
    "episodes",     "epoch_energy_spent", "mean_episode_energy", "depletions", "alpha", "actor_loss",
    "critic_loss",  "steps_per_s",     "eval_mean_return"};

// What one epoch adds up to (one progress.csv row).
struct EpochStats {
  double epoch_return = 0.0, energy_spent_j = 0.0;
  double episode_return_sum = 0.0, episode_energy_sum_j = 0.0;
  int episodes = 0, depletions = 0, updates = 0;
  double alpha_sum = 0.0, actor_loss_sum = 0.0, critic_loss_sum = 0.0;
  double mean_or_nan(double sum, int count) const { return count > 0 ? sum / count : kNaN; }
};

// The trainer's own state between epochs: counters, random streams, best score.
struct LoopState {
  int epoch = 0;  // epochs completed
  std::int64_t env_steps = 0, grad_steps = 0;
  double wall_s = 0.0;
  double best_score = -std::numeric_limits<double>::infinity();
  std::mt19937_64 env_rng, sample_rng, explore_rng;
};

std::string rng_text(const std::mt19937_64& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

void rng_from(const json& j, const char* key, std::mt19937_64& rng) {
  std::istringstream in(j.at(key).get<std::string>());
  in >> rng;
  if (!in) throw UserError(fmt::format("checkpoint: random state '{}' is unreadable", key));
}

json to_json(const LoopState& s) {
  return {{"epoch", s.epoch}, {"env_steps", s.env_steps}, {"grad_steps", s.grad_steps}, {"wall_s", s.wall_s},
          {"best_score", std::isfinite(s.best_score) ? json(s.best_score) : json(nullptr)},
          {"env_rng", rng_text(s.env_rng)}, {"sample_rng", rng_text(s.sample_rng)},
          {"explore_rng", rng_text(s.explore_rng)}};
}

void from_json(const json& j, LoopState& s) {
  s.epoch = j.at("epoch").get<int>();
  s.env_steps = j.at("env_steps").get<std::int64_t>();
  s.grad_steps = j.at("grad_steps").get<std::int64_t>();
  s.wall_s = j.at("wall_s").get<double>();
  s.best_score = j.at("best_score").is_null() ? -std::numeric_limits<double>::infinity() : j.at("best_score").get<double>();
  rng_from(j, "env_rng", s.env_rng);
  rng_from(j, "sample_rng", s.sample_rng);
  rng_from(j, "explore_rng", s.explore_rng);
}

// splitmix64: independent seeds for the random streams from one run seed.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Numerical guards: a NaN or Inf (or a value float32 cannot hold: the replay buffer and the networks are
// float32) stops training where it arises, with the step and the quantity named, before anything is saved
// from it. The last checkpoint on disk was written from finite values and stays as it was.
class DivergenceGuard {
 public:
  DivergenceGuard(fs::path checkpoints, int last_checkpoint_epoch)
      : checkpoints_(std::move(checkpoints)), last_checkpoint_epoch_(last_checkpoint_epoch) {}
  void checkpoint_written(int epoch) { last_checkpoint_epoch_ = epoch; }

  // `where` is a callable giving the place ("epoch 3, env step 450"): formatted only when something is wrong.
  template <class Where>
  void check_values(const Where& where, const char* quantity, std::span<const double> values) const {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!fits_float32(values[i])) stop(where(), fmt::format("{} component {} is {}", quantity, i, values[i]));
  }
  template <class Where>
  void check_reward(const Where& where, double reward) const {
    if (!fits_float32(reward)) stop(where(), fmt::format("the environment's reward is {}", reward));
  }
  void check_update(const LoopState& s, const UpdateStats& stats) const {
    const std::string where = fmt::format("epoch {}, gradient step {}", s.epoch + 1, s.grad_steps + 1);
    if (!std::isfinite(stats.critic_loss)) stop(where, fmt::format("the critic loss is {}", stats.critic_loss));
    if (!std::isfinite(stats.actor_loss)) stop(where, fmt::format("the actor loss is {}", stats.actor_loss));
    if (!(std::isfinite(stats.alpha) && stats.alpha > 0.0))
      stop(where, fmt::format("the entropy coefficient alpha is {}", stats.alpha));
  }
  // Losses can stay finite while a gradient poisons the weights: nothing non-finite goes into a checkpoint.
  void check_learner(const LoopState& s, const SacLearner& learner) const {
    for (const auto& [name, tensor] : learner.state())
      if (tensor.is_floating_point() && !torch::isfinite(tensor).all().item<bool>())
        stop(fmt::format("the end of epoch {}", s.epoch), fmt::format("learner entry '{}' holds non-finite values", name));
  }

 private:
  static bool fits_float32(double value) { return std::isfinite(value) && std::abs(value) <= FLT_MAX; }
  [[noreturn]] void stop(const std::string& where, const std::string& what) const {
    const std::string kept =
        last_checkpoint_epoch_ > 0
            ? fmt::format("the last good checkpoint ({}, epoch {}) is unchanged", (checkpoints_ / "latest").string(),
                          last_checkpoint_epoch_)
            : std::string("no checkpoint had been written yet");
    throw UserError(fmt::format("training stopped at {}: {}; {}", where, what, kept));
  }

  fs::path checkpoints_;
  int last_checkpoint_epoch_;
};

// progress.csv: the header line, then one line per completed epoch (kept in memory, rewritten atomically).
std::vector<std::string> read_progress_rows(const fs::path& path, int keep_epochs) {
  std::vector<std::string> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line) && static_cast<int>(rows.size()) < keep_epochs) rows.push_back(line);
  return rows;
}

void write_progress(const fs::path& path, const std::vector<std::string>& rows) {
  std::ostringstream out;
  io::CsvWriter header(out, kProgressColumns);  // prints the header line
  for (const auto& row : rows) out << row << '\n';
  io::write_file_atomic(path, out.str());
}

std::string progress_row(const LoopState& s, const EpochStats& e, double epoch_wall_s, int steps, double eval_return) {
  std::ostringstream out;
  io::CsvWriter row(out, kProgressColumns);
  out.str("");  // the header CsvWriter printed is not part of a row
  row << s.epoch << static_cast<long long>(s.env_steps) << static_cast<long long>(s.grad_steps) << s.wall_s << e.epoch_return
      << e.mean_or_nan(e.episode_return_sum, e.episodes) << e.episodes << e.energy_spent_j
      << e.mean_or_nan(e.episode_energy_sum_j, e.episodes) << e.depletions
      << e.mean_or_nan(e.alpha_sum, e.updates) << e.mean_or_nan(e.actor_loss_sum, e.updates)
      << e.mean_or_nan(e.critic_loss_sum, e.updates) << (epoch_wall_s > 0 ? steps / epoch_wall_s : kNaN) << eval_return;
  std::string text = out.str();
  row.end_row();
  return text;
}

// Mean undiscounted return of deterministic episodes (the policy as it would be evaluated).
double evaluate_deterministic(SacAgent& agent, envs::Env& env, int episodes, int max_steps, std::uint64_t seed,
                              const DivergenceGuard& guard, const LoopState& state) {
  std::mt19937_64 unused(seed);
  std::vector<double> observation(agent.observation_size()), action(agent.action_size());
  double total = 0.0;
  for (int episode = 0; episode < episodes; ++episode) {
    const auto reset = env.reset(derive_seed(seed, static_cast<std::uint64_t>(episode)));
    observation.assign(reset.observation.begin(), reset.observation.end());
    for (int step = 0; step < max_steps; ++step) {
      const auto where = [&] {
        return fmt::format("the evaluation after epoch {}, episode {}, step {}", state.epoch, episode + 1, step + 1);
      };
      agent.act(observation, action, /*deterministic=*/true, unused);
      guard.check_values(where, "the policy's action", action);
      const auto result = env.step(action);
      guard.check_reward(where, result.reward);
      total += result.reward;
      observation.assign(result.observation.begin(), result.observation.end());
      if (result.terminated || result.truncated) break;
    }
  }
  return total / episodes;
}

}  // namespace

TrainSummary train(const config::TrainConfig& config, const TrainOptions& options) {
  const auto& schedule = config.schedule;
  std::unique_ptr<envs::Env> env = options.make_env();
  const envs::EnvSpec& spec = env->spec();
  const std::size_t obs_size = spec.observation_size, act_size = spec.action_size;

  SacAgent agent(config, obs_size, act_size, derive_seed(config.run.seed, 0));
  ReplayBuffer buffer(static_cast<std::size_t>(config.sac.buffer_capacity), obs_size, act_size);
  LoopState state;
  state.env_rng.seed(derive_seed(config.run.seed, 1));
  state.sample_rng.seed(derive_seed(config.run.seed, 2));
  state.explore_rng.seed(derive_seed(config.run.seed, 3));
  const fs::path checkpoints = options.run_dir / "checkpoints";
  std::vector<std::string> progress_rows;
  DivergenceGuard guard(checkpoints, 0);
  const auto at_env_step = [&] { return fmt::format("epoch {}, env step {}", state.epoch + 1, state.env_steps + 1); };
  // A run killed before its first checkpoint has nothing to restore: resuming it starts it over.
  if (options.resume && fs::exists(checkpoints / "latest")) {
    ReplayBuffer* restore_buffer = checkpoint_has_buffer(checkpoints / "latest") ? &buffer : nullptr;
    const json trainer_state = load_checkpoint(checkpoints / "latest", agent, restore_buffer);
    try {
      from_json(trainer_state, state);
    } catch (const json::exception& error) {
      throw UserError(fmt::format("checkpoint {}: the trainer section of agent.json is unusable ({})",
                                  (checkpoints / "latest").string(), error.what()));
    }
    progress_rows = read_progress_rows(options.run_dir / "progress.csv", state.epoch);
    guard.checkpoint_written(state.epoch);
  }
  write_progress(options.run_dir / "progress.csv", progress_rows);
  io::write_file_atomic(options.run_dir / "config.yaml", config::to_yaml(config));  // what this run really uses

  const std::int64_t total_steps = static_cast<std::int64_t>(schedule.epochs) * schedule.steps_per_epoch;
  auto learning_rate = [&](double initial) {
    if (config.sac.lr_schedule == "constant") return initial;
    return initial * std::max(1e-8, 1.0 - static_cast<double>(state.env_steps) / static_cast<double>(total_steps));
  };
  SacBatch& batch = agent.learner().batch();
  const BatchView batch_view{batch.observations.data_ptr<float>(), batch.actions.data_ptr<float>(),
                             batch.rewards.data_ptr<float>(), batch.continues.data_ptr<float>(),
                             static_cast<std::size_t>(config.sac.batch_size)};
  std::unique_ptr<envs::Env> eval_env = config.run.eval_episodes > 0 ? options.make_env() : nullptr;
  std::uniform_real_distribution<double> uniform_action(-1.0, 1.0);
  std::normal_distribution<double> action_noise(0.0, config.exploration.action_noise_std);

  std::vector<double> observation(obs_size), next_observation(obs_size), action(act_size);
  TrainSummary summary;
  bool episode_running = false, episode_depleted = false;
  int episode_steps = 0;
  double episode_return = 0.0;
  double tank_level_j = config.tank.initial_energy_j;

  for (; state.epoch < schedule.epochs;) {
    const auto epoch_start = std::chrono::steady_clock::now();
    EpochStats epoch;
    for (int k = 0; k < schedule.steps_per_epoch; ++k) {
      // Collect: a new episode draws its reset seed and gSDE's exploration matrix.
      if (!episode_running) {
        const auto reset = env->reset(state.env_rng());
        guard.check_values(at_env_step, "the reset observation", reset.observation);
        observation.assign(reset.observation.begin(), reset.observation.end());
        agent.observations().update(observation);
        agent.reset_exploration(state.explore_rng);
        episode_running = true;
        episode_depleted = false;
        episode_steps = 0;
        episode_return = 0.0;
        summary.episodes_started += 1;
      }
      const bool warming_up = state.env_steps < schedule.steps_before_training;
      if (warming_up && config.exploration.warmup == "random") {
        for (double& a : action) a = uniform_action(state.explore_rng);
      } else {
        agent.act(observation, action, /*deterministic=*/false, state.explore_rng);
        guard.check_values(at_env_step, "the policy's action", action);
      }
      if (config.exploration.action_noise_std > 0.0)
        for (double& a : action) a = std::clamp(a + action_noise(state.explore_rng), -1.0, 1.0);
      const envs::StepResult result = env->step(action);
      guard.check_reward(at_env_step, result.reward);
      guard.check_values(at_env_step, "the observation", result.observation);
      next_observation.assign(result.observation.begin(), result.observation.end());
      episode_steps += 1;
      const bool truncated = result.truncated || (!result.terminated && episode_steps >= schedule.steps_per_trajectory);
      const bool episode_over = result.terminated || truncated;

      // Store (raw values; normalisation statistics follow the data the agent has seen).
      buffer.add({observation, action, result.reward, next_observation, result.terminated, truncated});
      agent.observations().update(next_observation);
      agent.rewards().update(result.reward, episode_over);
      state.env_steps += 1;
      episode_return += result.reward;
      epoch.epoch_return += result.reward;
      epoch.energy_spent_j += result.info.delta_e_j;
      tank_level_j = result.info.tank_level_j;
      if (result.info.tank_depleted && !episode_depleted) {
        episode_depleted = true;
        epoch.depletions += 1;
      }
      if (episode_over) {
        epoch.episodes += 1;
        epoch.episode_return_sum += episode_return;
        epoch.episode_energy_sum_j += result.info.energy_spent_j;
        episode_running = false;
      }
      observation.swap(next_observation);

      // Update: this step's share of the epoch's gradient steps, once warm-up is over.
      const std::int64_t due = (static_cast<std::int64_t>(k) + 1) * schedule.gradient_steps / schedule.steps_per_epoch -
                               static_cast<std::int64_t>(k) * schedule.gradient_steps / schedule.steps_per_epoch;
      const bool training = state.env_steps >= schedule.steps_before_training &&
                            buffer.size() >= static_cast<std::size_t>(config.sac.batch_size);
      for (std::int64_t u = 0; training && u < due; ++u) {
        buffer.sample(state.sample_rng, batch_view, agent.observations(), agent.rewards());
        const UpdateStats stats = agent.learner().update(learning_rate(config.sac.actor_lr), learning_rate(config.sac.critic_lr));
        guard.check_update(state, stats);
        state.grad_steps += 1;
        epoch.updates += 1;
        epoch.alpha_sum += stats.alpha;
        epoch.actor_loss_sum += stats.actor_loss;
        epoch.critic_loss_sum += stats.critic_loss;
      }
      if (options.log && options.progress_bar && (k + 1) % 250 == 0) {
        *options.log << fmt::format("\repoch {}/{}  step {}/{}  tank {:.3g} J  depletions {}   ", state.epoch + 1,
                                    schedule.epochs, k + 1, schedule.steps_per_epoch, tank_level_j, epoch.depletions)
                     << std::flush;
      }
    }

    // Log.
    const double epoch_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_start).count();
    state.epoch += 1;
    state.wall_s += epoch_wall_s;
    const double eval_return =
        eval_env ? evaluate_deterministic(agent, *eval_env, config.run.eval_episodes, schedule.steps_per_trajectory,
                                          derive_seed(config.run.seed, 100 + static_cast<std::uint64_t>(state.epoch)),
                                          guard, state)
                 : kNaN;
    progress_rows.push_back(progress_row(state, epoch, epoch_wall_s, schedule.steps_per_epoch, eval_return));
    write_progress(options.run_dir / "progress.csv", progress_rows);
    const double mean_return = epoch.mean_or_nan(epoch.episode_return_sum, epoch.episodes);
    if (options.log) {
      const double eta_s = epoch_wall_s * (schedule.epochs - state.epoch);
      *options.log << fmt::format("{}epoch {}/{}  {:.0f} steps/s  ETA {:.0f} s  return {:.1f} (episode {:.1f})  "
                                  "tank {:.3g} J  depletions {}\n",
                                  options.progress_bar ? "\r" : "", state.epoch, schedule.epochs,
                                  schedule.steps_per_epoch / epoch_wall_s, eta_s, epoch.epoch_return, mean_return,
                                  tank_level_j, epoch.depletions)
                   << std::flush;
    }

    // Checkpoint: the latest (with the buffer unless disabled), the best by score, and policy.pt.
    const double score = eval_env ? eval_return : mean_return;
    const bool improved = std::isfinite(score) && score > state.best_score;
    if (improved) state.best_score = score;
    const bool checkpoint_due = state.epoch % config.run.checkpoint_every_epochs == 0 || state.epoch == schedule.epochs;
    if (checkpoint_due || improved) guard.check_learner(state, agent.learner());
    if (checkpoint_due) {
      save_checkpoint(checkpoints / "latest", agent, to_json(state), config.run.buffer_checkpoint ? &buffer : nullptr);
      export_deterministic_actor(agent, options.run_dir / "policy.pt");
      guard.checkpoint_written(state.epoch);
    }
    if (improved) save_checkpoint(checkpoints / "best", agent, to_json(state), nullptr);
    if (std::isfinite(mean_return)) summary.last_mean_episode_return = mean_return;
  }
  summary.epochs_done = state.epoch;
  summary.env_steps = state.env_steps;
  summary.grad_steps = state.grad_steps;
  summary.exploration_resets = agent.exploration_resets();
  return summary;
}

}  // namespace etank::rl
