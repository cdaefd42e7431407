env:
  name: "pendulum"
  force: ~
  periodic_force: ~
  passivity_tolerance_j: 1e-06
tank:
  mode: off
  initial_energy_j: 1000000
  threshold_j: 0
  rule: no_refill
  max_energy_j: ~
  smooth_band_j: 0
  smooth_profile: cosine
  power_limit_w: ~
  refill_stop_j: ~
  ports: []
sac:
  learner: fused
  actor_lr: 0.005
  critic_lr: 0.005
  lr_schedule: linear
  gamma: 0.99
  tau: 0.003
  target_update_period: 5
  batch_size: 256
  buffer_capacity: 1000000
  hidden_layers: [64, 64]
  initial_alpha: 1
  target_entropy_auto: true
  target_entropy: 0
schedule:
  loop: sb3
  training_episodes: 100
  training_episode_steps: 2500
  epoch_steps: 0
  learning_starts: 2500
  train_freq: 500
  gradient_steps: 500
  update_order: after_rollout
evaluation:
  every_episodes: 10
  episodes: 1
  episode_steps: 500
  policy: best
exploration:
  mode: gsde
  log_std_init: -3
  full_std: true
  use_expln: false
  learn_features: true
  sde_resample: rollout
  warmup: policy
  action_noise_std: 0.1
normalization:
  observations: true
  rewards: true
  observation_clip: 1
  reward_clip: 10
run:
  seed: 7
  threads: 0
  checkpoint_every_epochs: 1
  buffer_checkpoint: true
  keep_evaluated_checkpoints: false
