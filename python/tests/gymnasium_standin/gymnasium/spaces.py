"""gymnasium.spaces.Box as etank's spaces use it: bounds broadcast to the shape, sample, contains, seed."""
import numpy as np


class Space:
    pass


class Box(Space):
    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        self.shape = tuple(shape) if shape is not None else np.shape(low)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    def seed(self, seed=None):
        self._np_random = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
        return [seed]

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def sample(self):
        bounded = np.isfinite(self.low) & np.isfinite(self.high)
        uniform = self.np_random.uniform(np.where(bounded, self.low, 0.0), np.where(bounded, self.high, 1.0))
        return np.where(bounded, uniform, self.np_random.standard_normal(self.shape)).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return bool(x.shape == self.shape and np.can_cast(x.dtype, self.dtype) and np.all(x >= self.low) and
                    np.all(x <= self.high))

    __contains__ = contains
