# Pendulum as the authors ran it: paper Table I read with the semantics of their Stable-Baselines3 run
# (zanellar/passive_rl, run/pendulum/pendulum_configs.py: "authors' run" below). One update per env step,
# 500k per run. Override any key: etank train --config configs/pendulum.yaml --set schedule.training_episodes=20
env:
  name: pendulum
  force: null                  # no force field (`--force BODY:FX,FY,FZ[@STEP]`)
  periodic_force: null         # no periodic force field (`--force-periodic BODY:FX,FY,FZ~HZ`)
  passivity_tolerance_j: 1.0e-6
tank:                          # mode off trains φ∞ (ê_k still measured); φ_e0 uses the task energy e* of φ∞
  mode: off                    # off | inference | extended_termination | extended_state
  initial_energy_j: 1000000    # e0 [J] (the authors: 1000 J for φ∞, i.e. never binding)
  threshold_j: 0               # ε [J], authors' run: energy_tank_threshold = 0
  rule: no_refill              # paper eq:deltaenergy
  max_energy_j: null
sac:
  learner: fused               # fused (the default) | autograd (the reference it is tested against: same maths)
  actor_lr: 0.005              # Table I; authors' run: learning_rate = linear_schedule(5e-3)
  critic_lr: 0.005             # Table I (SB3 uses one learning rate for actor, critic and entropy coefficient)
  lr_schedule: linear          # authors' run: linear decay from 5e-3 to 0 over the run
  gamma: 0.99                  # authors' run
  tau: 0.003                   # Table I; authors' run: tau = 3e-3
  target_update_period: 5      # Table I; authors' run: target_update_interval = 5
  batch_size: 256              # Table I; authors' run
  buffer_capacity: 1000000     # authors' run: buffer_size = 1e6
  hidden_layers: [256, 256]    # Table I; authors' run: net_arch pi = qf = [256, 256]
  initial_alpha: 1.0           # authors' run: ent_coef = 'auto' (SB3 starts it at 1) ...
  target_entropy_auto: true    # ... towards −dim(A)
  target_entropy: 0
schedule:
  training_episodes: 200       # Table I "epochs"; authors' run: TRAINING_EPISODES = 200
  training_episode_steps: 2500 # Table I "steps per epoch"; authors' run: EXPL_EPISODE_HORIZON = 2500
  learning_starts: 2500        # Table I "steps before training"; authors' run: learning_starts = 2500
  train_freq: 500              # Table I "steps per trajectory"; authors' run: train_freq = (500, "step")
  gradient_steps: 500          # Table I "gradient steps"; authors' run: gradient_steps = 500 per rollout
  update_order: after_rollout  # SB3: collect the rollout, then its updates
evaluation:
  every_episodes: 20           # authors' run: EVAL_MODEL_FREQ = 20 training episodes (SB3 EvalCallback)
  episodes: 1                  # authors' run: NUM_EVAL_EPISODES = 1, deterministic
  episode_steps: 500           # authors' run: EVAL_EPISODE_HORIZON = 500 (also inference and e*)
  policy: best                 # authors' run: the EvalCallback's best model is the one tested
exploration:
  mode: gsde                   # authors' run: use_sde = True
  log_std_init: -3             # SB3 default
  full_std: true               # SB3 default
  use_expln: false             # SB3 default
  learn_features: true         # SB3 default for SAC
  sde_resample: rollout        # SB3 resets the noise at every rollout start (sde_sample_freq = 2500 never fires
                               # inside a 500-step rollout)
  warmup: policy               # authors' run: use_sde_at_warmup = True
  action_noise_std: 0.1        # authors' run: NormalActionNoise, sigma = 0.1, on top of gSDE
normalization:                 # authors' run: VecNormalize(norm_obs, norm_reward, clip_reward = 10)
  observations: true
  rewards: true
  observation_clip: 1          # authors' run: clip_obs = 1 for φ∞ and Extended Termination (inf with the tank
                               # level in the observation, Extended State)
  reward_clip: 10
run:
  seed: 0                      # the authors used 0, 7, 11, 17, 29
  threads: 0                   # OpenBLAS threads (0: OPENBLAS_NUM_THREADS, else all cores)
  checkpoint_every_epochs: 1
  buffer_checkpoint: true
