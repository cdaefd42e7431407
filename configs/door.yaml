# DoorOpening (Panda): paper Table I with the semantics of the authors' Stable-Baselines3 runs (see
# configs/pendulum.yaml); where the paper says nothing, the settings of the authors' Pendulum run are kept.
# Two updates per env step: 1000 per 500-step rollout.
env:
  name: door
  force: null
  periodic_force: null
  passivity_tolerance_j: 1.0e-6
tank:
  mode: off
  initial_energy_j: 1000000
  threshold_j: 0
  rule: no_refill
  max_energy_j: null
sac:
  learner: autograd
  actor_lr: 0.01               # Table I
  critic_lr: 0.0005            # Table I
  lr_schedule: constant        # the paper gives constant rates for the Door
  gamma: 0.99                  # SAC default
  tau: 0.005                   # Table I
  target_update_period: 5      # Table I
  batch_size: 128              # Table I
  buffer_capacity: 1000000     # authors' Pendulum run
  hidden_layers: [256, 256]    # Table I
  initial_alpha: 1.0
  target_entropy_auto: true
  target_entropy: 0
schedule:
  training_episodes: 2000      # Table I "epochs"
  training_episode_steps: 2500 # Table I "steps per epoch"
  learning_starts: 3300        # Table I "steps before training"
  train_freq: 500              # Table I "steps per trajectory"
  gradient_steps: 1000         # Table I "gradient steps", per 500-step rollout: two updates per env step
  update_order: after_rollout  # SB3
evaluation:
  every_episodes: 20           # authors' Pendulum run (EVAL_MODEL_FREQ)
  episodes: 1
  episode_steps: 500           # robosuite's Door horizon in the benchmark runs
  policy: best
exploration:
  mode: gsde
  log_std_init: -3
  full_std: true
  use_expln: false
  learn_features: true
  sde_resample: rollout        # SB3
  warmup: policy
  action_noise_std: 0
normalization:
  observations: true
  rewards: true
  observation_clip: 10
  reward_clip: 10
run:
  seed: 0
  threads: 0                   # OpenBLAS threads (0: OPENBLAS_NUM_THREADS, else all cores)
  checkpoint_every_epochs: 10
  buffer_checkpoint: true
