# The Cheetah (issue 35) with SAC as Stable-Baselines3 trains HalfCheetah: rl-baselines3-zoo's
# hyperparams/sac.yml entry HalfCheetah-v3 ("zoo" below: n_timesteps 1e6, MlpPolicy, learning_starts 10000,
# everything else SB3's SAC defaults, "SB3" below: stable_baselines3/sac/sac.py and sac/policies.py) and the
# zoo's train.py defaults for evaluation. One update per env step, 1M steps, no normalisation. Tank off trains
# φ∞; the budget study then runs --tank extended_state (Extended Termination is refused: rewards go negative).
# Override any key: etank train --config configs/cheetah.yaml --set schedule.training_episodes=20
env:
  name: cheetah
  force: null
  periodic_force: null
  passivity_tolerance_j: 1.0e-4 # at rest on its soft contacts E creeps by up to 8e-6 J a step (measured): not a
                               # violation; a foot the reset noise starts in the floor (r_0 up to 7.6 J) still is
tank:
  mode: off                    # off | inference | extended_state (extended_termination is refused here)
  initial_energy_j: 1000000000 # e0 [J]: never binding for φ∞ (a random policy spends ~50 kJ per episode)
  threshold_j: 0
  rule: no_refill              # paper eq:deltaenergy
  max_energy_j: null
sac:
  learner: fused               # etank's default; the autograd learner is the same maths
  actor_lr: 0.0003             # SB3: learning_rate = 3e-4, one rate for actor, critics and entropy coefficient
  critic_lr: 0.0003            # SB3: the same learning_rate
  lr_schedule: constant        # SB3: a float learning_rate is a constant schedule
  gamma: 0.99                  # SB3: gamma = 0.99
  tau: 0.005                   # SB3: tau = 0.005
  target_update_period: 1      # SB3: target_update_interval = 1
  batch_size: 256              # SB3: batch_size = 256
  buffer_capacity: 1000000     # SB3: buffer_size = 1e6
  hidden_layers: [256, 256]    # SB3: SAC's default net_arch [256, 256] for the actor and both critics
  initial_alpha: 1.0           # SB3: ent_coef = 'auto', starting at 1
  target_entropy_auto: true    # SB3: target_entropy = 'auto', i.e. −dim(A) = −6
  target_entropy: 0
schedule:
  loop: sb3                    # SB3's learn(): an epoch is one training episode
  training_episodes: 1000      # zoo: n_timesteps 1e6 = 1000 episodes of 1000 steps
  training_episode_steps: 1000 # Gymnasium: HalfCheetah's max_episode_steps = 1000
  learning_starts: 10000       # zoo: learning_starts = 10000 (SB3's default is 100)
  train_freq: 1                # SB3: train_freq = 1 (step)
  gradient_steps: 1            # SB3: gradient_steps = 1: one update per env step
  update_order: after_rollout  # SB3: collect, then train (a rollout is one step here)
evaluation:
  every_episodes: 25           # zoo train.py: --eval-freq 25000 steps = every 25 episodes
  episodes: 5                  # zoo train.py: --eval-episodes 5 (deterministic actions)
  episode_steps: 1000          # the task's episode
  policy: last                 # the zoo's saved model is the last one (best_model is kept too: checkpoints/best)
exploration:
  mode: gaussian               # SB3: use_sde = False, squashed Gaussian with a state-dependent log σ head
  log_std_init: -3             # (gSDE only)
  full_std: true               # (gSDE only)
  use_expln: false             # (gSDE only)
  learn_features: true         # (gSDE only)
  sde_resample: rollout        # (gSDE only)
  warmup: random               # SB3: uniform random actions before learning_starts (use_sde_at_warmup = False)
  action_noise_std: 0          # SB3: action_noise = None
normalization:                 # zoo: no normalize entry for HalfCheetah: raw observations and rewards
  observations: false
  rewards: false
  observation_clip: 10
  reward_clip: 10
run:
  seed: 0
  threads: 0                   # OpenBLAS threads (0: OPENBLAS_NUM_THREADS, else all cores)
  checkpoint_every_epochs: 10
  buffer_checkpoint: true
