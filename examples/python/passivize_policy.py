#!/usr/bin/env python3
"""Wrapping a Python policy with etank's energy tank, and estimating its task energy e* (paper Sec. IV-A).

    PYTHONPATH=<prefix>/lib/python3/dist-packages python3 examples/python/passivize_policy.py

1. e* of a Python policy on etank's pendulum: episodes with the tank measuring but not gating (tank_mode="off");
   e* = the largest energy an episode spent.
2. The same episodes with the gate and e0 slightly above e* (tank_mode="inference"): the tank never runs empty.
3. The policy's torques passivized from Python (etank.Passivized, fed the joint positions each step), with a
   budget below e*: the tank stops the torque once the budget is spent, whatever the policy asks.
"""
import numpy as np

import etank

EPISODES = 5
STEPS = 200
GEAR_NM = 5.0  # the pendulum's actuator: torque = 5 N·m × action


def swing_up_policy(observation):
    """Pushes along the motion (energy pumping) — a policy whose energy use we want to know."""
    sin_q, cos_q, tanh_qdot = observation
    return np.array([np.clip(3.0 * tanh_qdot + 0.3 * cos_q, -1.0, 1.0)])


def run(env, seed, guard=None):
    obs, info = env.reset(seed=seed)
    if guard is not None:
        guard.reset()
    for _ in range(STEPS):
        action = swing_up_policy(obs)
        if guard is not None:  # gate the torque from Python, from the joint positions the env reports
            action = guard.filter(GEAR_NM * action, info["q"]) / GEAR_NM
        obs, reward, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            break
    if guard is not None:
        guard.filter(np.zeros(1), info["q"])  # account the last interval
    return info


def main():
    seeds = range(EPISODES)

    measuring = etank.make("pendulum", tank_mode="off", max_episode_steps=STEPS)
    estimator = etank.TaskEnergyEstimator()
    for seed in seeds:
        estimator.add_episode(run(measuring, seed)["energy_spent_j"])
    e_star = estimator.task_energy_j
    print(f"1. task energy e* = {e_star:.4f} J (max of {estimator.episodes} episodes; mean {estimator.mean_j:.4f} J)")

    e0 = etank.initial_energy_above(e_star, 0.05)
    gated = etank.make("pendulum", tank_mode="inference", initial_energy_j=e0, max_episode_steps=STEPS)
    depleted = sum(run(gated, seed)["tank_depleted"] for seed in seeds)
    print(f"2. gated with e0 = 1.05 e* = {e0:.4f} J: {depleted} of {EPISODES} episodes ran the tank empty")

    budget = 0.5 * e_star
    guard = etank.Passivized(initial_energy_j=budget)
    for seed in seeds:
        info = run(measuring, seed, guard)
        print(f"3. seed {seed}: Python-side tank of {budget:.4f} J spent {guard.spent:.4f} J, depleted: "
              f"{guard.depleted}; the environment measured {info['energy_spent_j']:.4f} J")
    return 0 if depleted == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
