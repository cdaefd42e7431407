#pragma once
// The configuration of a training run: the paper's Table I read the way the authors ran it (Stable-Baselines3
// semantics: see README "Training schedule"), the exploration and normalisation choices of the authors'
// script, and the whole environment the agent trains in (task, tank, force fields, tolerances) — so that a
// run's saved config.yaml is the whole run and `--resume` reproduces it exactly.
//
// Loaded from YAML (configs/pendulum.yaml, configs/door.yaml) with `section.key=value` overrides. Every key
// has a default here; a preset only has to name what differs, but ours spell the authors' runs out in full.
// Torch-free: the CLI and the experiments read configs without linking libtorch.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tank/energy_tank.hpp"
#include "tank/tank_ports.hpp"
#include "core/tank_mode.hpp"

namespace etank::config {

// The training vocabulary: one enum per concept, parsed here (the owner of the training configuration).
enum class ExplorationMode { gsde, gaussian };
enum class LrSchedule { constant, linear };          // linear: decays to 0 at the last env step (SB3 linear_schedule)
enum class Warmup { policy, random };                // policy: gSDE on the untrained actor (use_sde_at_warmup)
enum class UpdateOrder { after_rollout, interleaved };
enum class SdeResample { rollout, episode };         // when gSDE draws a new exploration matrix
enum class RunPolicy { best, last };                 // which checkpoint of a run evaluate/task-energy/studies use
enum class LearnerKind { autograd, fused };
// Whose off-policy loop the schedule describes: sb3 (the authors' Pendulum: an epoch is one training episode,
// learning_starts counted inside it) or rlkit (robosuite-benchmark's Door: learning_starts collected before
// epoch 1, then every epoch collects epoch_steps from a fresh episode, in rollouts each followed by updates).
enum class TrainingLoop { sb3, rlkit };

std::string_view to_string(ExplorationMode value);
std::string_view to_string(LrSchedule value);
std::string_view to_string(Warmup value);
std::string_view to_string(UpdateOrder value);
std::string_view to_string(SdeResample value);
std::string_view to_string(RunPolicy value);
std::string_view to_string(LearnerKind value);
std::string_view to_string(TrainingLoop value);

struct EnvSection {
  std::string name = "pendulum";
  std::optional<std::string> force;           // constant force field, `--force` syntax BODY:FX,FY,FZ[@STEP]
  std::optional<std::string> periodic_force;  // periodic force field, `--force-periodic` syntax BODY:FX,FY,FZ~HZ
  double passivity_tolerance_j = 1e-6;        // a step with a passivity residual above this is a violation
  // λ [reward per W] of the soft energy limit: reward − λ·Δe/T, Δe the tank's booked outflow in the step
  // (wrappers/power_penalty.hpp); 0 = none. Refused with Extended Termination (the reward has no lower bound).
  double power_penalty_per_w = 0.0;
};

// The tank's settings are tank::TankConfig itself, with its defaults (e0: tank/energy_tank.hpp says why);
// their keys under tank: are tank/tank_fields.hpp's list, the same the CLI's --tank-* flags and the Python
// keywords walk. Beside them, how the environment uses its tank (mode) and its named ports.
struct TankSection : tank::TankConfig {
  core::TankMode mode = core::TankMode::off;  // with mode off the tank only measures ê_k
  // Named ports sharing the level (empty: the paper's single tank). YAML: a list of
  // {name: arm, dofs: 7, power_limit_w: 50} (power_limit_w optional), or the flag's text "arm:7@50,gripper:2".
  std::vector<tank::TankPort> ports;

  const tank::TankConfig& settings() const { return *this; }  // the tank's own settings, without mode and ports
};

struct SacSection {
  LearnerKind learner = LearnerKind::fused;   // autograd: the reference the fused learner is tested against
  double actor_lr = 3e-4;
  double critic_lr = 3e-4;
  LrSchedule lr_schedule = LrSchedule::constant;
  double gamma = 0.99;
  double tau = 0.005;                         // soft update coefficient
  int target_update_period = 1;               // gradient steps between soft updates
  int batch_size = 256;
  std::int64_t buffer_capacity = 1000000;
  std::vector<int> hidden_layers = {256, 256};
  double initial_alpha = 1.0;                 // entropy coefficient at start (learned; SB3's "auto")
  double target_entropy = 0.0;                // used only when target_entropy_auto is false
  bool target_entropy_auto = true;            // target entropy = −dim(A)
};

// The off-policy loop. sb3 (SB3's learn()): collect train_freq env steps (a rollout), then gradient_steps
// updates once more than learning_starts steps are in; an "epoch" (one progress.csv row, the paper's word) is
// one training episode of training_episode_steps steps unless the tank ends it early (Extended Termination).
// rlkit (rlkit's batch RL algorithm): learning_starts steps (min_num_steps_before_training) are collected
// before epoch 1; each epoch then collects epoch_steps (num_expl_steps_per_train_loop) from a fresh episode in
// rollouts of train_freq steps, each followed by gradient_steps updates (num_trains_per_train_loop); episodes
// are cut at training_episode_steps (max_path_length) and at the epoch's end.
struct ScheduleSection {
  TrainingLoop loop = TrainingLoop::sb3;
  int training_episodes = 200;                // epochs: paper Table I "epochs" (sb3: one training episode each)
  int training_episode_steps = 2500;          // the time limit of a training episode (sb3: paper "steps per epoch")
  int epoch_steps = 0;                        // env steps per epoch; 0: training_episode_steps (required by rlkit)
  std::int64_t learning_starts = 2500;        // paper "steps before training": updates start after this many steps
  int train_freq = 500;                       // paper "steps per trajectory": env steps per rollout
  int gradient_steps = 500;                   // paper "gradient steps": updates per rollout
  UpdateOrder update_order = UpdateOrder::after_rollout;  // after_rollout (SB3) or spread evenly over the rollout

  int steps_per_epoch() const { return epoch_steps > 0 ? epoch_steps : training_episode_steps; }
  // Env steps collected before epoch 1 begins (rlkit's warm-up), none with sb3.
  std::int64_t steps_before_epochs() const { return loop == TrainingLoop::rlkit ? learning_starts : 0; }
};

// Periodic deterministic evaluation (SB3's EvalCallback): the best-scoring checkpoint is kept beside the last.
struct EvaluationSection {
  int every_episodes = 20;                    // training episodes (epochs) between evaluations; 0: none
  int episodes = 1;                           // deterministic episodes per evaluation
  int episode_steps = 500;                    // time limit of evaluation, inference and e* episodes
  RunPolicy policy = RunPolicy::best;         // which checkpoint the run's users load (best needs evaluations)
};

struct ExplorationSection {
  ExplorationMode mode = ExplorationMode::gsde;
  double log_std_init = -3.0;                 // gSDE: log σ (F × A or F × 1) initial value
  bool full_std = true;                       // gSDE: one σ per (feature, action) pair, else per feature
  bool use_expln = false;                     // gSDE: σ = exp(x) for x <= 0, log1p(x) + 1 for x > 0
  bool learn_features = true;                 // gSDE: gradients of the noise/variance terms flow into z
  SdeResample sde_resample = SdeResample::rollout;  // SB3 draws a new matrix at every rollout start
  Warmup warmup = Warmup::policy;
  double action_noise_std = 0.0;              // extra Gaussian noise on the squashed action during collection
};

struct NormalizationSection {
  bool observations = true;                   // running mean/std of observations
  bool rewards = true;                        // rewards scaled by the running std of the discounted return
  double observation_clip = 10.0;             // may be .inf
  double reward_clip = 10.0;
};

struct RunSection {
  std::uint64_t seed = 0;
  int threads = 0;                            // OpenBLAS threads; 0 = as OPENBLAS_NUM_THREADS (torch pool: 1)
  int checkpoint_every_epochs = 1;
  bool buffer_checkpoint = true;              // save the replay buffer with the latest checkpoint
  bool keep_evaluated_checkpoints = false;    // also keep checkpoints/evaluated/epoch_N at every evaluation
  // W [s] of progress.csv's max_window_energy: the most energy the tank let out over any W seconds of one
  // training episode, in the epoch (the recharging tank's bound e_max + P_in·W is checked against it); 0 = off.
  double energy_window_s = 0.0;
};

struct TrainConfig {
  EnvSection env;
  TankSection tank;
  SacSection sac;
  ScheduleSection schedule;
  EvaluationSection evaluation;
  ExplorationSection exploration;
  NormalizationSection normalization;
  RunSection run;

  std::int64_t total_env_steps() const {
    return schedule.steps_before_epochs() + static_cast<std::int64_t>(schedule.training_episodes) * schedule.steps_per_epoch();
  }
};

// Reads a YAML file and applies overrides of the form "section.key=value" (value parsed as YAML, so lists
// like "[64,64]" work). Throws UserError naming the file, section and key for: an unreadable or malformed
// file, an unknown section or key (listing the valid ones), a key of an older schedule (naming what replaced
// it), a value of the wrong type, or a value out of range.
TrainConfig load_train_config(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from YAML text (source names it in messages).
TrainConfig parse_train_config(const std::string& yaml_text, const std::string& source,
                               const std::vector<std::string>& overrides = {});

// Throws UserError naming the first offending key.
void validate(const TrainConfig& config);

// The fully resolved configuration, readable back by parse_train_config.
std::string to_yaml(const TrainConfig& config);

// A resumed run continues exactly as recorded; the changes it accepts are more training episodes, the thread
// count and the learner implementation (sac.learner: the same maths, either reads the other's checkpoints).
// Returns "" when `requested` differs from `saved` at most there (episodes not downwards), else a message
// naming the first differing key.
std::string resume_incompatibility(const TrainConfig& saved, const TrainConfig& requested);

}  // namespace etank::config
