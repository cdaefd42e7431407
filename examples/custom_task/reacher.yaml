# SAC on the example plugin's reacher: a config of this project's own, for the stock CLI. Keys not given here take
# etank's defaults (SB3's SAC). A real run: etank --plugin build/custom_task/libreacher_task.so train
# --config examples/custom_task/reacher.yaml --out runs/reacher; scripts/check-install shrinks the budget with --set.
env:
  name: reacher                # the plugin's task (etank evaluate --env reacher ...)
  passivity_tolerance_j: 1.0e-6
tank:
  mode: off                    # φ∞ first; its e* (etank task-energy) then sizes e0 for a gated run
  initial_energy_j: 1000000
sac:
  hidden_layers: [64, 64]
  batch_size: 256
schedule:
  training_episodes: 100       # 100 episodes of 200 steps (the task's time limit)
  training_episode_steps: 200
  learning_starts: 1000
  train_freq: 1
  gradient_steps: 1
evaluation:
  every_episodes: 10
  episodes: 3
  episode_steps: 200
