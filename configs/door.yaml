# DoorOpening (Panda), Table I of Zanella et al. The authors' script settings of the Pendulum are kept
# where the paper says nothing else.
env:
  name: door
tank:
  mode: off
  initial_energy_j: 1000000
  threshold_j: 0
  rule: no_refill
sac:
  actor_lr: 0.01               # Table I
  critic_lr: 0.0005            # Table I
  lr_schedule: constant
  gamma: 0.99
  tau: 0.005                   # Table I
  target_update_period: 5      # Table I
  batch_size: 128              # Table I
  buffer_capacity: 1000000
  hidden_layers: [256, 256]    # Table I
  initial_alpha: 1.0
  target_entropy_auto: true
  target_entropy: 0
schedule:
  epochs: 2000                 # Table I
  steps_per_epoch: 2500        # Table I
  steps_per_trajectory: 500    # Table I
  steps_before_training: 3300  # Table I
  gradient_steps: 1000         # Table I, per epoch (interleaved: two per 5 env steps)
exploration:
  mode: gsde
  log_std_init: -3
  full_std: true
  use_expln: false
  learn_features: true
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
  eval_episodes: 0
