#!/usr/bin/env python3
"""Stable-Baselines3's SAC on etank's Pendulum, configured as the paper's authors ran it — the cross-check of
etank's own SAC (issue 14: the authors' algorithm on our environment).

    PYTHONPATH=<prefix>/lib/python3/dist-packages:<sb3 and gymnasium sources> \\
        python3 examples/python/sb3_pendulum.py --seed 0 --episodes 25 --hidden 64,64 --out runs/sb3/seed_0

Needs Stable-Baselines3 and Gymnasium (pure Python; SB3 2.4 is the last to accept Debian's torch 1.13), numpy,
cloudpickle, pandas. Nothing in etank depends on them: this is an experiment, not part of the product. The
environments are made by their Gymnasium id (etank/Pendulum-v0, registered when etank is imported) through SB3's
make_vec_env, whose Monitor and DummyVecEnv the authors' trainer used too.

The configuration is zanellar/passive_rl run/pendulum/pendulum_configs.py with mjrlenvs' trainer
(scripts/train/trainer.py, scripts/env/envutils.py), tank off (φ∞):
  - training episodes of 2500 steps (EXPL_EPISODE_HORIZON), `--episodes` of them (TRAINING_EPISODES = 200);
  - SAC: buffer 1e6, batch 256, learning_rate = linear_schedule(5e-3) over the run, gamma 0.99, tau 3e-3,
    learning_starts 2500, train_freq (500, "step"), gradient_steps 500, gSDE (use_sde, use_sde_at_warmup,
    sde_sample_freq 2500), NormalActionNoise sigma 0.1, ent_coef "auto", target_update_interval 5,
    net_arch pi = qf = `--hidden` ([256, 256] in the paper);
  - Monitor → DummyVecEnv → VecNormalize(norm_obs, norm_reward, clip_obs = 1, clip_reward = 10);
  - EvalCallback every EVAL_MODEL_FREQ training episodes, one deterministic 500-step episode, on its own
    VecNormalize that is not synchronised with the training one (the authors commented out
    sync_envs_normalization: the "BUG" note in mjrlenvs' trainer).
torch runs on one thread, as etank's learner does.

Writes OUT/progress.csv (episode, env_steps, return, length, wall_s: one row per 2500-step training episode,
the raw reward summed as Fig. 6a plots it) and OUT/eval.csv (env_steps, eval_return over 500 steps).
"""
import argparse
import csv
import os
import sys
import time

import numpy as np
import torch

import etank

try:
    from stable_baselines3 import SAC
    from stable_baselines3.common.callbacks import BaseCallback, EvalCallback
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.noise import NormalActionNoise
    from stable_baselines3.common.vec_env import VecNormalize
except ImportError as error:  # the one dependency a user may lack
    sys.exit(f"sb3_pendulum: Stable-Baselines3 is not importable ({error}); put its sources on PYTHONPATH")

TRAINING_EPISODE_STEPS = 2500
EVAL_EPISODE_STEPS = 500


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--episodes", type=int, default=200, help="2500-step training episodes (paper: 200)")
    parser.add_argument("--hidden", default="256,256", help="hidden layer sizes of actor and critics")
    parser.add_argument("--eval-every", type=int, default=20, help="training episodes between evaluations")
    parser.add_argument("--out", required=True, help="output directory (must not exist yet)")
    args = parser.parse_args()
    if args.episodes < 1 or args.eval_every < 1:
        parser.error("--episodes and --eval-every must be >= 1")
    try:
        args.hidden = [int(size) for size in args.hidden.split(",")]
    except ValueError:
        parser.error(f"--hidden: expected sizes like 256,256, got {args.hidden!r}")
    if os.path.exists(args.out):
        parser.error(f"--out: {args.out} exists; choose a new directory")
    return args


def normalized(max_episode_steps):
    """Monitor → DummyVecEnv → VecNormalize around etank's Pendulum, tank off, episodes of max_episode_steps (the
    TimeLimit gymnasium.make puts around it)."""
    env = make_vec_env("etank/Pendulum-v0", n_envs=1,
                       env_kwargs={"tank_mode": "off", "max_episode_steps": max_episode_steps})
    return VecNormalize(env, norm_obs=True, norm_reward=True, clip_obs=1.0, clip_reward=10.0)


class UnsyncedEvalCallback(EvalCallback):
    """EvalCallback without sync_envs_normalization, as the authors ran it: the evaluation environment keeps
    (and updates) its own observation statistics."""

    def _on_step(self):
        import stable_baselines3.common.callbacks as callbacks
        saved, callbacks.sync_envs_normalization = callbacks.sync_envs_normalization, lambda *_: None
        try:
            return super()._on_step()
        finally:
            callbacks.sync_envs_normalization = saved


class EpisodeLog(BaseCallback):
    """One progress.csv row per finished training episode (the Monitor's raw return and length)."""

    def __init__(self, path):
        super().__init__()
        self._file = open(path, "w", newline="")
        self._writer = csv.writer(self._file)
        self._writer.writerow(["episode", "env_steps", "return", "length", "wall_s"])
        self._episodes = 0
        self._start = time.monotonic()

    def _on_step(self):
        for info in self.locals.get("infos", []):
            if "episode" in info:
                self._episodes += 1
                self._writer.writerow([self._episodes, self.num_timesteps, info["episode"]["r"],
                                       info["episode"]["l"], round(time.monotonic() - self._start, 3)])
                self._file.flush()
        return True

    def _on_training_end(self):
        self._file.close()


def main():
    args = parse_arguments()
    torch.set_num_threads(1)
    os.makedirs(args.out)
    train_env = normalized(TRAINING_EPISODE_STEPS)
    eval_env = normalized(EVAL_EPISODE_STEPS)
    # SB3 seeds only the training environment; an unseeded one starts from a seed of the OS's entropy, so the
    # evaluations are pinned to etank's stream from seed 0 (as docs/results/sb3-crosscheck ran them).
    eval_env.seed(0)
    total_steps = args.episodes * TRAINING_EPISODE_STEPS
    agent = SAC(
        "MlpPolicy", train_env, buffer_size=int(1e6), batch_size=256,
        learning_rate=lambda progress_remaining: progress_remaining * 5e-3, gamma=0.99, tau=3e-3,
        action_noise=NormalActionNoise(mean=np.zeros(1), sigma=0.1 * np.ones(1)),
        learning_starts=TRAINING_EPISODE_STEPS, train_freq=(500, "step"), gradient_steps=500, seed=args.seed,
        use_sde_at_warmup=True, use_sde=True, sde_sample_freq=TRAINING_EPISODE_STEPS, target_update_interval=5,
        ent_coef="auto", policy_kwargs=dict(net_arch=dict(pi=args.hidden, qf=args.hidden)), verbose=0)
    evaluation = UnsyncedEvalCallback(eval_env, eval_freq=args.eval_every * TRAINING_EPISODE_STEPS,
                                      n_eval_episodes=1, deterministic=True, log_path=args.out, verbose=0)
    train_env.reset()
    agent.learn(total_timesteps=total_steps, callback=[EpisodeLog(os.path.join(args.out, "progress.csv")),
                                                       evaluation])
    with open(os.path.join(args.out, "eval.csv"), "w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(["env_steps", "eval_return"])
        for steps, returns in zip(evaluation.evaluations_timesteps, evaluation.evaluations_results):
            writer.writerow([steps, float(np.mean(returns))])


if __name__ == "__main__":
    main()
