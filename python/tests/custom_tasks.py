"""A task from outside etank for the Python tests: examples/custom_task's reacher.xml with its observation and
reward as Python callbacks (the example's C++ plugin computes the same), registered once per process as
"py_reacher". Importing this module registers it, so test_gymnasium_contract.py holds it to Gymnasium's checks
(what Stable-Baselines3 relies on) beside the built-in tasks."""
import os

import numpy as np

import etank

MODEL = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "custom_task", "reacher.xml")
NAME = "py_reacher"


def offset(state):
    return state.sites["fingertip"][:2] - state.sites["target"][:2]


def observe(state):
    return np.concatenate([np.cos(state.qpos), np.sin(state.qpos), np.tanh(state.qvel), offset(state)])


def reward(state, torque):
    return 1.0 / (1.0 + 10.0 * float(np.linalg.norm(offset(state))) + 0.1 * float(np.dot(torque, torque)))


def reset(rng):
    return np.array([rng.uniform(-np.pi, np.pi), rng.uniform(-2.0, 2.0)]), np.zeros(2)


def metrics(state):
    return [float(np.linalg.norm(offset(state)))]


def register():
    if NAME not in etank.env_names():
        etank.register_task(NAME, MODEL, observation_size=8, observe=observe, reward=reward, reset=reset,
                            metrics=metrics, metric_names=["distance_m"], reward_range=(0.0, 1.0),
                            max_episode_steps=200, joint_groups={"arm": ["shoulder", "elbow"]})


register()
