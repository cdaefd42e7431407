# DoorOpening (Panda): the run the paper's Door agent came from — robosuite-benchmark's SAC for
# Door-Panda-JOINT-VELOCITY (rlkit), whose configuration paper Table I's Door column reports. "variant.json"
# below is that run's recorded configuration (the same for its five seeds); where Table I and variant.json
# disagree, variant.json is what produced the published weights and is used. Facts: shared reference
# robosuite-benchmark/README.md. How etank's Door differs from robosuite's: docs/results/door-sac/README.md.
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
  learner: fused
  actor_lr: 0.001              # variant.json policy_lr 1e-3 (Table I prints 0.01; the weights came from 1e-3)
  critic_lr: 0.0005            # Table I; variant.json qf_lr 5e-4
  lr_schedule: constant        # rlkit: constant rates
  gamma: 0.99                  # variant.json discount
  tau: 0.005                   # Table I; variant.json soft_target_tau
  target_update_period: 5      # Table I; variant.json target_update_period
  batch_size: 128              # Table I; variant.json batch_size
  buffer_capacity: 1000000     # variant.json replay_buffer_size 1e6
  hidden_layers: [256, 256]    # Table I; variant.json policy and qf hidden sizes
  initial_alpha: 1.0           # rlkit: log_alpha starts at 0
  target_entropy_auto: true    # variant.json use_automatic_entropy_tuning: target −dim(A)
  target_entropy: 0
schedule:
  loop: rlkit                  # rlkit's batch RL loop (see config/train_config.hpp)
  training_episodes: 2000      # epochs: Table I "epochs"; variant.json num_epochs
  training_episode_steps: 500  # variant.json max_path_length (robosuite horizon 500)
  epoch_steps: 2500            # Table I "steps per epoch"; variant.json num_expl_steps_per_train_loop
  learning_starts: 3300        # Table I "steps before training"; variant.json min_num_steps_before_training
  train_freq: 2500             # one train loop per epoch (variant.json num_train_loops_per_epoch 1)
  gradient_steps: 1000         # Table I "gradient steps"; variant.json num_trains_per_train_loop: 0.4 per step
  update_order: after_rollout  # rlkit: collect, then train
evaluation:
  every_episodes: 1            # rlkit evaluates every epoch ...
  episodes: 5                  # ... over num_eval_steps_per_epoch 2500 = 5 deterministic episodes of 500
  episode_steps: 500
  policy: last                 # the benchmark published the last epoch's weights (checkpoints/best is kept too)
exploration:
  mode: gaussian               # rlkit TanhGaussianPolicy: no gSDE
  log_std_init: -3             # (gSDE only)
  full_std: true               # (gSDE only)
  use_expln: false             # (gSDE only)
  learn_features: true         # (gSDE only)
  sde_resample: rollout        # (gSDE only)
  warmup: policy               # rlkit collects its warm-up with the exploration policy
  action_noise_std: 0          # none in rlkit
normalization:                 # rlkit: raw observations and rewards (reward_scale 1)
  observations: false
  rewards: false
  observation_clip: 10
  reward_clip: 10
run:
  seed: 0
  threads: 0                   # OpenBLAS threads (0: OPENBLAS_NUM_THREADS, else all cores)
  checkpoint_every_epochs: 10
  buffer_checkpoint: true
