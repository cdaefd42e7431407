#!/usr/bin/env python3
"""Your own robot from Python: examples/custom_task's reacher.xml (a two-link arm) with its observation and reward
written as Python callbacks, made a task of etank's (etank.register_task), then run with the tank gating it and,
when Stable-Baselines3 is importable, trained briefly with SAC by its Gymnasium id.

    PYTHONPATH=<prefix>/lib/python3/dist-packages python3 examples/python/custom_task.py [--sac-steps 1000]

Prints the episode's return and energy with the tank off (its task energy e*), then gated at e0 = e*/2 (the tank
runs empty and the arm stops being driven), then SB3's result if it ran.
"""
import argparse
import os

import numpy as np

import etank

MODEL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "custom_task", "reacher.xml")


def fingertip_offset(state):
    """Fingertip minus target in the arm's plane [m]; state.sites are read-only views of MuJoCo's site_xpos."""
    return state.sites["fingertip"][:2] - state.sites["target"][:2]


def observe(state):
    return np.concatenate([np.cos(state.qpos), np.sin(state.qpos), np.tanh(state.qvel), fingertip_offset(state)])


def reward(state, torque):
    distance = float(np.linalg.norm(fingertip_offset(state)))
    return 1.0 / (1.0 + 10.0 * distance + 0.1 * float(np.dot(torque, torque)))


def reset(rng):
    """The episode's initial (qpos, qvel); rng is seeded from the episode's seed."""
    return np.array([rng.uniform(-np.pi, np.pi), rng.uniform(-2.0, 2.0)]), np.zeros(2)


def episode(env, seed):
    env.reset(seed=seed)
    total, info = 0.0, {}
    for k in range(200):
        _, r, terminated, truncated, info = env.step(np.array([np.sin(0.1 * k), 1.0]))
        total += r
        if terminated or truncated:
            break
    return total, info


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sac-steps", type=int, default=1000, help="SAC steps when Stable-Baselines3 is there")
    args = parser.parse_args()

    gym_id = etank.register_task("py_reacher", MODEL, observation_size=8, observe=observe, reward=reward,
                                 reset=reset, reward_range=(0.0, 1.0), max_episode_steps=200,
                                 joint_groups={"arm": ["shoulder", "elbow"]})
    total, info = episode(etank.make("py_reacher"), seed=0)
    e_star = info["energy_spent_j"]
    print(f"1. tank off: return {total:.1f}, energy spent e* = {e_star:.4f} J")
    total, info = episode(etank.make("py_reacher", tank_mode="inference", initial_energy_j=e_star / 2), seed=0)
    print(f"2. gated at e0 = e*/2: return {total:.1f}, spent {info['energy_spent_j']:.4f} J, "
          f"depleted: {info['tank_depleted']}")
    try:
        from stable_baselines3 import SAC
        from stable_baselines3.common.env_util import make_vec_env
    except ImportError:
        print(f"3. Stable-Baselines3 is not importable: SAC on {gym_id} skipped")
        return
    env = make_vec_env(gym_id, n_envs=1, seed=0, env_kwargs={"tank_mode": "inference", "initial_energy_j": 5.0})
    model = SAC("MlpPolicy", env, learning_starts=200, batch_size=64, policy_kwargs={"net_arch": [32, 32]}, seed=0)
    model.learn(total_timesteps=args.sac_steps)
    print(f"3. SAC trained {args.sac_steps} steps on {gym_id} (tank inference, e0 = 5 J)")


if __name__ == "__main__":
    main()
