#pragma once
// The configuration of a training run: the paper's Table I (schedule + SAC), the exploration and
// normalisation choices of the authors' script, and the environment and tank the agent trains in.
//
// Loaded from YAML (configs/pendulum.yaml, configs/door.yaml) with `section.key=value` overrides. Every key
// has a default here; a preset only has to name what differs, but ours spell Table I out in full.
// Torch-free: the CLI and the experiments read configs without linking libtorch.
#include <cstdint>
#include <string>
#include <vector>

namespace etank::config {

struct EnvSection {
  std::string name = "pendulum";
};

// Mirrors the tank flags of `etank evaluate` (--tank, --tank-init, --tank-threshold, --tank-rule).
struct TankSection {
  std::string mode = "off";          // off | inference | extended_termination | extended_state
  double initial_energy_j = 1e6;     // e0 [J]; with mode off the tank only measures ê_k
  double threshold_j = 0.0;          // ε [J]
  std::string rule = "no_refill";    // no_refill | exact
};

struct SacSection {
  double actor_lr = 3e-4;
  double critic_lr = 3e-4;
  std::string lr_schedule = "constant";  // constant | linear (decays to 0 at the last env step)
  double gamma = 0.99;
  double tau = 0.005;                    // soft update coefficient
  int target_update_period = 1;          // gradient steps between soft updates
  int batch_size = 256;
  std::int64_t buffer_capacity = 1000000;
  std::vector<int> hidden_layers = {256, 256};
  double initial_alpha = 1.0;            // entropy coefficient at start (learned; SB3's "auto")
  double target_entropy = 0.0;           // used only when target_entropy_auto is false
  bool target_entropy_auto = true;       // target entropy = −dim(A)
};

struct ScheduleSection {
  int epochs = 200;
  int steps_per_epoch = 2500;          // env steps per epoch
  int steps_per_trajectory = 500;      // time limit of one episode, in env steps
  int steps_before_training = 2500;    // warm-up env steps before the first gradient step
  int gradient_steps = 500;            // per epoch, interleaved evenly with collection
};

struct ExplorationSection {
  std::string mode = "gsde";           // gsde | gaussian
  double log_std_init = -3.0;          // gSDE: log σ (F × A or F × 1) initial value
  bool full_std = true;                // gSDE: one σ per (feature, action) pair, else per feature
  bool use_expln = false;              // gSDE: σ = exp(x) for x <= 0, log1p(x) + 1 for x > 0
  bool learn_features = true;          // gSDE: gradients of the noise/variance terms flow into z
  std::string warmup = "policy";       // policy (gSDE on the untrained actor, as the authors) | random
  double action_noise_std = 0.0;       // extra Gaussian noise on the squashed action during collection
};

struct NormalizationSection {
  bool observations = true;            // running mean/std of observations
  bool rewards = true;                 // rewards scaled by the running std of the discounted return
  double observation_clip = 10.0;
  double reward_clip = 10.0;
};

struct RunSection {
  std::uint64_t seed = 0;
  int threads = 0;                     // OpenBLAS threads; 0 = as OPENBLAS_NUM_THREADS / all cores (torch pool: 1)
  int checkpoint_every_epochs = 1;
  bool buffer_checkpoint = true;       // save the replay buffer with the latest checkpoint
  int eval_episodes = 0;               // deterministic episodes after each epoch (0: best = training return)
};

struct TrainConfig {
  EnvSection env;
  TankSection tank;
  SacSection sac;
  ScheduleSection schedule;
  ExplorationSection exploration;
  NormalizationSection normalization;
  RunSection run;
};

// Reads a YAML file and applies overrides of the form "section.key=value" (value parsed as YAML, so lists
// like "[64,64]" work). Throws UserError naming the file, section and key for: an unreadable or malformed
// file, an unknown section or key (listing the valid ones), a value of the wrong type, or a value out of range.
TrainConfig load_train_config(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from YAML text (source names it in messages).
TrainConfig parse_train_config(const std::string& yaml_text, const std::string& source,
                               const std::vector<std::string>& overrides = {});

// Throws UserError naming the first offending key.
void validate(const TrainConfig& config);

// The fully resolved configuration, readable back by parse_train_config.
std::string to_yaml(const TrainConfig& config);

// Which keys must agree between a run's saved config and a resumed run (network shapes, env, schedule
// granularity); returns "" when compatible, else a message naming the first differing key.
std::string resume_incompatibility(const TrainConfig& saved, const TrainConfig& requested);

}  // namespace etank::config
