#!/usr/bin/env python3
"""The fidelity cross-check of issue 14: the authors' own algorithm (Stable-Baselines3 SAC + gSDE with their
configuration, zanellar/passive_rl run/pendulum/pendulum_configs.py) trained on etank's Pendulum through the
etank Python module, to compare with etank's SAC on the same schedule and seeds.

Not part of the product or of CI: Stable-Baselines3 and Gymnasium are not Debian packages. Point --sb3 at a
directory holding their sources (stable_baselines3/ and gymnasium/ side by side, e.g. SB3 v2.3.2 and Gymnasium
v0.29.1, the last versions that run on Debian's python3-torch 1.13); Debian's python3-torch, python3-pandas and
python3-cloudpickle must be installed. Writes progress.csv with the columns etank's progress.csv uses for Fig. 6a/b
(epoch, env_steps, epoch_return, episodes, mean_episode_return, mean_episode_energy, epoch_energy_spent).

    /usr/bin/python3 scripts/crosscheck/sb3_pendulum.py --sb3 /work/sb3env --seed 0 --epochs 40 \
        --out out/sb3-crosscheck/phi_inf/seed_0 [--tank extended_termination --tank-init 12.3]
"""

import argparse
import csv
import os
import sys


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sb3", required=True, help="directory with stable_baselines3/ and gymnasium/ sources")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--epochs", type=int, default=40, help="training episodes of 2500 steps to run (of 200)")
    parser.add_argument("--tank", default="off", choices=["off", "extended_termination"])
    parser.add_argument("--tank-init", type=float, default=1e6, help="e0 [J]")
    parser.add_argument("--out", required=True)
    return parser.parse_args()


def main():
    args = parse_arguments()
    sys.path.insert(0, os.path.abspath(args.sb3))
    import numpy as np
    import torch
    import gymnasium
    from stable_baselines3 import SAC
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.noise import NormalActionNoise
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    import etank

    torch.set_num_threads(1)  # as etank: one intra-op thread, the BLAS thread count from the environment

    episode_steps, training_episodes = 2500, 200  # EXPL_EPISODE_HORIZON, TRAINING_EPISODES

    class EtankPendulum(gymnasium.Env):
        """etank's Pendulum (the C++ environment stack, tank included) with Gymnasium spaces for SB3."""

        def __init__(self):
            self.inner = etank.make("pendulum", tank_mode=args.tank, tank={"initial_energy_j": args.tank_init},
                                    max_episode_steps=episode_steps)
            size = self.inner.observation_space.shape
            self.observation_space = gymnasium.spaces.Box(-np.inf, np.inf, shape=size, dtype=np.float64)
            self.action_space = gymnasium.spaces.Box(-1.0, 1.0, shape=self.inner.action_space.shape, dtype=np.float32)

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            if seed is None:
                seed = int(self.np_random.integers(0, 2**63 - 1))
            return self.inner.reset(seed=seed)

        def step(self, action):
            return self.inner.step(np.asarray(action, dtype=np.float64))

    def linear_schedule(initial):
        return lambda progress_remaining: progress_remaining * initial

    env = DummyVecEnv([EtankPendulum])
    env = VecNormalize(env, training=True, norm_obs=True, norm_reward=True, clip_obs=1.0, clip_reward=10.0)
    env.seed(args.seed)

    class EpochLog(BaseCallback):
        """One row per 2500 env steps, as etank's progress.csv; stops after --epochs."""

        def __init__(self):
            super().__init__()
            self.rows, self.epoch_return, self.epoch_energy, self.returns, self.energies = [], 0.0, 0.0, [], []
            self.episode_return = 0.0

        def _on_step(self):
            info = self.locals["infos"][0]
            reward = float(self.training_env.get_original_reward()[0])
            self.epoch_return += reward
            self.episode_return += reward
            self.epoch_energy += info["delta_e_j"]
            if self.locals["dones"][0]:
                self.returns.append(self.episode_return)
                self.energies.append(info["energy_spent_j"])
                self.episode_return = 0.0
            if self.num_timesteps % episode_steps == 0:
                epoch = self.num_timesteps // episode_steps
                nan = float("nan")
                self.rows.append([epoch, self.num_timesteps, self.epoch_return, len(self.returns),
                                  np.mean(self.returns) if self.returns else nan,
                                  np.mean(self.energies) if self.energies else nan, self.epoch_energy])
                print(f"epoch {epoch}: return {self.epoch_return:.1f}, episodes {len(self.returns)}, "
                      f"energy {self.epoch_energy:.3f} J", flush=True)
                self.epoch_return, self.epoch_energy, self.returns, self.energies = 0.0, 0.0, [], []
                return epoch < args.epochs
            return True

    model = SAC(
        "MlpPolicy", env, buffer_size=int(1e6), batch_size=256, learning_starts=episode_steps,
        train_freq=(500, "step"), gradient_steps=500, learning_rate=linear_schedule(5e-3), gamma=0.99, tau=3e-3,
        action_noise=NormalActionNoise(mean=np.zeros(1), sigma=0.1 * np.ones(1)),
        policy_kwargs=dict(net_arch=dict(pi=[256, 256], qf=[256, 256])), use_sde=True, use_sde_at_warmup=True,
        sde_sample_freq=episode_steps, ent_coef="auto", target_update_interval=5, seed=args.seed, device="cpu",
        verbose=0)
    log = EpochLog()
    # total_timesteps is the whole run (200 episodes) so that the linear learning-rate schedule is the authors'.
    model.learn(total_timesteps=training_episodes * episode_steps, callback=log)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "progress.csv"), "w", newline="") as out:
        writer = csv.writer(out)
        writer.writerow(["epoch", "env_steps", "epoch_return", "episodes", "mean_episode_return",
                         "mean_episode_energy", "epoch_energy_spent"])
        writer.writerows(log.rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
