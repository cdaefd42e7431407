# Pendulum, as the paper trains it (Zanella et al., Table I), plus what the authors' public script adds.
# Override any key on the command line: etank train --config configs/pendulum.yaml --set schedule.epochs=20
env:
  name: pendulum
tank:                          # the tank flags of `etank evaluate`: mode off trains φ∞ (ê_k still measured)
  mode: off                    # off | inference | extended_termination | extended_state
  initial_energy_j: 1000000    # e0 [J]; φ_e0 uses the task energy e* of φ∞ (--tank-init)
  threshold_j: 0
  rule: no_refill
sac:
  actor_lr: 0.005              # Table I
  critic_lr: 0.005             # Table I
  lr_schedule: linear          # authors' script: linear decay from 5e-3
  gamma: 0.99                  # SAC default (the paper does not say otherwise)
  tau: 0.003                   # Table I: soft update coefficient
  target_update_period: 5      # Table I
  batch_size: 256              # Table I
  buffer_capacity: 1000000     # authors' script
  hidden_layers: [256, 256]    # Table I
  initial_alpha: 1.0           # entropy coefficient learned automatically ...
  target_entropy_auto: true    # ... towards −dim(A)
  target_entropy: 0
schedule:
  epochs: 200                  # Table I
  steps_per_epoch: 2500        # Table I
  steps_per_trajectory: 500    # Table I
  steps_before_training: 2500  # Table I
  gradient_steps: 500          # Table I, per epoch (interleaved: one per 5 env steps)
exploration:
  mode: gsde                   # generalized State-Dependent Exploration, new matrix every episode
  log_std_init: -3
  full_std: true
  use_expln: false
  learn_features: true
  warmup: policy               # authors' script: gSDE also during warm-up
  action_noise_std: 0.1        # authors' script: Gaussian action noise on top of gSDE
normalization:                 # authors' script: observation + reward normalisation, reward clipped at 10
  observations: true
  rewards: true
  observation_clip: 10
  reward_clip: 10
run:
  seed: 0                      # the authors used 0, 7, 11, 17, 29
  threads: 0                   # OpenBLAS threads (0: OPENBLAS_NUM_THREADS, else all cores)
  checkpoint_every_epochs: 1
  buffer_checkpoint: true
  eval_episodes: 0
