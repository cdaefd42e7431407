"""gymnasium.wrappers.TimeLimit: truncated once max_episode_steps steps have run since the reset."""
import dataclasses

from . import Wrapper


class TimeLimit(Wrapper):
    def __init__(self, env, max_episode_steps):
        super().__init__(env)
        self._max_episode_steps = max_episode_steps
        self._elapsed_steps = None

    @property
    def spec(self):
        inner = self.env.spec
        return None if inner is None else dataclasses.replace(inner, max_episode_steps=self._max_episode_steps)

    def reset(self, *, seed=None, options=None):
        self._elapsed_steps = 0
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._elapsed_steps += 1
        return obs, reward, terminated, truncated or self._elapsed_steps >= self._max_episode_steps, info
