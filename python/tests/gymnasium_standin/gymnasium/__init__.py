"""A stand-in for the few parts of Gymnasium 1.x that etank and its tests use, for machines without Gymnasium
(it is not a Debian package, so CI has none): Env, spaces.Box, register / registry / make with EnvSpec, and the
TimeLimit that make applies. Written from Gymnasium's documented behaviour, not from its code; the same tests run
against the real Gymnasium when ETANK_GYMNASIUM_SOURCES names one (python/CMakeLists.txt). Tests only."""
import numpy as np

from . import spaces  # noqa: F401  (gymnasium.spaces)
from .envs.registration import EnvSpec, make, register, registry  # noqa: F401

STANDIN = True  # what tests ask to tell this module from the real one
__version__ = "stand-in"


class Env:
    """gymnasium.Env's seeding contract: reset(seed=s) makes np_random PCG64 from s's SeedSequence; without a
    seed np_random is kept (or drawn from the OS's entropy when first used)."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    _np_random = None

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random = np.random.Generator(np.random.PCG64(np.random.SeedSequence()))
        return self._np_random

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            if not isinstance(seed, int) or seed < 0:
                raise ValueError(f"stand-in gymnasium: seed must be a non-negative int, got {seed!r}")
            self._np_random = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))

    def render(self):
        raise NotImplementedError

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self

    def __enter__(self):
        return self

    def __exit__(self, *exception):
        self.close()
        return False


class Wrapper(Env):
    """Forwards everything to the wrapped environment; attributes it does not have are the inner one's."""

    def __init__(self, env):
        self.env = env

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self.env, name)

    @property
    def spec(self):
        return self.env.spec

    @property
    def metadata(self):
        return self.env.metadata

    @property
    def render_mode(self):
        return self.env.render_mode

    @property
    def unwrapped(self):
        return self.env.unwrapped

    @property
    def np_random(self):
        return self.env.np_random

    def reset(self, *, seed=None, options=None):
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        return self.env.step(action)

    def render(self):
        return self.env.render()

    def close(self):
        return self.env.close()


from . import wrappers  # noqa: E402,F401  (after Wrapper, which it uses)
