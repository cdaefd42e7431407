"""Environments by name with Gymnasium's API: reset(seed=None, options=None) -> (obs, info), step(action) ->
(obs, reward, terminated, truncated, info), render() -> an H x W x 3 uint8 frame with render_mode="rgb_array".

With gymnasium installed, Env is a gymnasium.Env with Box spaces and every task of etank's list is registered as
etank/<Task>-v0 (register_gymnasium_ids, called when etank is imported), so that gymnasium.make and
Stable-Baselines3's make_vec_env take it by id. Without gymnasium the same class stands alone: its spaces are a
small Box of this module (shape, dtype, low, high, sample, contains) and np_random is seeded as Gymnasium seeds it.
"""
import numbers
import os
import warnings

import numpy as np

from . import _etank

try:  # optional: the base class, the spaces and the registry
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
    from gymnasium.envs.registration import EnvSpec as _EnvSpec
except ImportError:  # pragma: no cover - depends on the host
    _gym = None

_SEED_LIMIT = 2**64  # seeds are unsigned 64-bit integers, as in the CLI
# Through gymnasium.make, gymnasium's TimeLimit (the registered limit, or make's max_episode_steps) ends the
# episodes, so etank's own limit is put beyond any episode: a longer limit asked of gymnasium must not be cut short.
_BEYOND_ANY_EPISODE = 2**31 - 1
_DEFAULT_RENDER_SIZE = (640, 480)


class _Box:
    """The part of gymnasium.spaces.Box that etank's spaces need when gymnasium is absent."""

    def __init__(self, low, high, shape, dtype):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self._np_random = None

    def seed(self, seed=None):
        self._np_random = np.random.default_rng(seed)
        return [seed]

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def sample(self):
        """Uniform where both bounds are finite, normal elsewhere (as gymnasium's Box)."""
        bounded = np.isfinite(self.low) & np.isfinite(self.high)
        uniform = self.np_random.uniform(np.where(bounded, self.low, 0.0), np.where(bounded, self.high, 1.0))
        normal = self.np_random.standard_normal(self.shape)
        return np.where(bounded, uniform, normal).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return bool(x.shape == self.shape and np.can_cast(x.dtype, self.dtype) and np.all(x >= self.low) and
                    np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class _StandaloneEnv:
    """What gymnasium.Env gives etank.Env, for when gymnasium is absent: np_random, seeded by reset(seed) as
    Gymnasium seeds it (PCG64 from the seed's SeedSequence), unwrapped, close, and use in a with statement."""

    spec = None
    _np_random = None

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._np_random = np.random.default_rng(seed)

    @property
    def unwrapped(self):
        return self

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exception):
        self.close()
        return False


if _gym is not None:
    _Base, _Space = _gym.Env, _spaces.Box
else:
    _Base, _Space = _StandaloneEnv, _Box


class Env(_Base):
    """One etank environment stack (task, tank mode, wrappers) as the CLI composes it; made by etank.make or
    gymnasium.make("etank/<Task>-v0").

    Observations and actions are float64 arrays; actions are normalised to [-1, 1]^action_size. The info dict
    carries the energy books of the step: delta_e_j, tank_level_j, energy_spent_j, tank_depleted, mech_energy_j,
    port_work_j, passivity_residual_j, port_energy_spent_j (ê of each named tank port, by name; empty without
    ports), the joints' q [rad], qdot [rad/s], tau [N m] and the task's metrics. max_episode_steps is etank's own
    time limit, None when gymnasium's TimeLimit ends the episodes (gymnasium.make).
    """

    # render_fps is the task's agent rate, known once the task is built: each instance's metadata has it.
    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, core_env, render_mode=None):
        self._env = core_env
        self.render_mode = render_mode
        self.metadata = {"render_modes": ["rgb_array"], "render_fps": 1.0 / core_env.control_dt_s}
        self.name = core_env.name
        self.observation_size = core_env.observation_size
        self.action_size = core_env.action_size
        self.max_episode_steps = core_env.max_episode_steps
        self.control_dt_s = core_env.control_dt_s
        self.physics_dt_s = core_env.physics_dt_s
        self.joint_count = core_env.joint_count
        self.metric_names = list(core_env.metric_names)
        self.tank_port_names = list(core_env.tank_port_names)
        self.observation_space = _Space(-np.inf, np.inf, shape=(self.observation_size,), dtype=np.float64)
        self.action_space = _Space(-1.0, 1.0, shape=(self.action_size,), dtype=np.float64)
        self._seeded = False

    def reset(self, *, seed=None, options=None):
        """Starts an episode. A seed (an integer in [0, 2^64)) seeds np_random and restarts etank's random
        stream from that same seed (the CLI's --seed); without one the stream goes on, and the first episode of
        an environment never seeded draws its seed from np_random (so that unseeded copies differ, as
        Gymnasium's do)."""
        seed = _checked_seed(seed)
        if options:
            raise ValueError(f"reset: options are not supported, got {options!r}")
        core_env = self._core()
        super().reset(seed=seed)
        if seed is None and not self._seeded:
            seed = int(self.np_random.integers(0, _SEED_LIMIT, dtype=np.uint64))
        self._seeded = self._seeded or seed is not None
        return core_env.reset(seed)

    def step(self, action):
        """One agent step; raises ValueError for a wrong-sized, non-numeric or non-finite action."""
        return self._core().step(action)

    def render(self):
        """The current state as an H x W x 3 uint8 array with render_mode="rgb_array"; None (with a warning)
        without a render mode, as Gymnasium's environments do. The first frame makes the renderer: ValueError
        for an unknown camera, a size beyond the model's offscreen buffer, or no OpenGL."""
        if self.render_mode is None:
            warnings.warn(f"{self!r}.render(): no render_mode was given to make (render_mode=\"rgb_array\" "
                          "renders frames)", stacklevel=2)
            return None
        return self._core().render()

    def close(self):
        """Frees the simulation and the renderer's OpenGL context; closing twice is allowed."""
        self._env = None

    def _core(self):
        if self._env is None:
            raise ValueError(f"etank.Env({self.name!r}) is closed")
        return self._env

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"etank.Env({self.name!r}, obs={self.observation_size}, act={self.action_size})"


# The tank's settings: the one list of tank/tank_fields.hpp (key, unit, default, kind), as EnergyTank's keywords.
_TANK_FIELDS = _etank.tank_fields()

# make()'s keywords beside the name, with their defaults (make's docstring says what each means).
_MAKE_DEFAULTS = {
    "tank_mode": "off", **{field["key"]: field["default"] for field in _TANK_FIELDS},
    "tank_ports": None, "max_episode_steps": None, "force": None, "periodic_force": None,
    "passivity_tolerance_j": 1e-6, "model_file": None, "render_mode": None, "render_size": _DEFAULT_RENDER_SIZE,
    "camera": None, "render_overlay": True,
}


def make(name="pendulum", **options):
    """An environment by name (etank.env_names()) with the tank in one of etank.tank_modes():
    off (ê measured, no gate), inference (gate), extended_termination, extended_state.

    Keywords (defaults in brackets); anything else, or a value of the wrong kind, is a ValueError:
      tank_mode ["off"]; the tank's settings, EnergyTank's keywords and the CLI's --tank-* flags, with the same
      defaults (etank.tank_fields() lists them; initial_energy_j, e0, is effectively unlimited, 1e12 J, so that
      only a budget given on purpose can deplete).
      tank_ports [None]: named ports over the environment's joint groups, as the CLI's text ("arm:7@50,gripper:2")
      or a list of (name, dofs[, power_limit_w]); info["port_energy_spent_j"] then holds each port's ê.
      max_episode_steps [the task's]: etank's time limit. force / periodic_force [None]: the CLI's --force /
      --force-periodic texts. passivity_tolerance_j [1e-6]. model_file [None]: another MJCF for the task.
      render_mode [None] or "rgb_array": render() returns frames of render_size (width, height) [(640, 480)]
      from camera [the model's first], with the tank gauge and the step's energy over them unless
      render_overlay=False, as `etank evaluate --video` films them. The renderer (OpenGL) is made by the first
      render(), which is where an unknown camera or a size beyond the model's offscreen buffer is refused.

    With gymnasium installed the environment's spec is its etank/<Task>-v0 id with these keywords, so
    env.spec.make() builds the same environment again through gymnasium.make.
    """
    env = _make(name, options, own_time_limit=True)
    if _gym is not None:
        env.spec = _EnvSpec(id=gymnasium_id(name), entry_point="etank.envs:make_registered",
                            max_episode_steps=env.max_episode_steps, kwargs=_spec_kwargs(name, options))
    return env


def make_registered(name, **options):
    """What gymnasium.make calls for an etank/<Task>-v0 id: make(name, **options) with gymnasium's TimeLimit as the
    episodes' one limit (gymnasium.make's max_episode_steps, or the registered one: the task's)."""
    if "max_episode_steps" in options:
        raise ValueError("max_episode_steps: give it to gymnasium.make, whose TimeLimit ends the episodes")
    return _make(name, {**options, "max_episode_steps": None}, own_time_limit=False)


make_registered.metadata = Env.metadata  # gymnasium.make reads the render modes from its entry point


def gymnasium_id(name):
    """The Gymnasium id of an etank task: "pendulum" -> "etank/Pendulum-v0", "door_field" -> "etank/DoorField-v0"."""
    return "etank/" + "".join(part.capitalize() for part in name.split("_")) + "-v0"


def register_gymnasium_ids():
    """Registers every task of etank's list (etank.env_names()) with Gymnasium as etank/<Task>-v0, with the task's
    own time limit as max_episode_steps; an id registered already is left alone. Without gymnasium: nothing."""
    if _gym is None:
        return
    for name in _etank.env_names():
        env_id = gymnasium_id(name)
        if env_id not in _gym.registry:
            _gym.register(id=env_id, entry_point="etank.envs:make_registered", kwargs={"name": name},
                          max_episode_steps=_task_time_limit(name))


def _task_time_limit(name):
    # Building the task is how its limit is known (the task files own it); a task whose model cannot be read
    # is still registered, so that gymnasium.make reports why.
    try:
        return _etank.make_env(**_core_arguments(name, _MAKE_DEFAULTS)).max_episode_steps
    except ValueError:
        return None


def _make(name, options, own_time_limit):
    unknown = sorted(set(options) - set(_MAKE_DEFAULTS))
    if unknown:
        raise ValueError(f"make: unknown keyword {unknown[0]!r} (known: {', '.join(_MAKE_DEFAULTS)})")
    settings = {**_MAKE_DEFAULTS, **options}
    if not own_time_limit:
        settings["max_episode_steps"] = _BEYOND_ANY_EPISODE
    env = Env(_etank.make_env(**_core_arguments(name, settings)), render_mode=_render_mode(settings["render_mode"]))
    if not own_time_limit:
        env.max_episode_steps = None
    return env


def _spec_kwargs(name, options):
    """The keywords that rebuild the environment through make_registered (its time limit is the spec's own)."""
    return {"name": name, **{key: value for key, value in options.items() if key != "max_episode_steps"}}


def _core_arguments(name, s):
    """make()'s settings as _etank.make_env's arguments, each checked for its kind (ValueError naming it)."""
    rendering = _render_mode(s["render_mode"]) is not None
    return dict(
        name=_text(name, "name"), tank_mode=_text(s["tank_mode"], "tank_mode"),
        tank={field["key"]: _TANK_KIND_CHECKS[field["kind"]](s, field["key"]) for field in _TANK_FIELDS},
        tank_ports=s["tank_ports"], max_episode_steps=_optional(_count, s, "max_episode_steps"),
        force=_optional(_text, s, "force"), periodic_force=_optional(_text, s, "periodic_force"),
        passivity_tolerance_j=_number(s["passivity_tolerance_j"], "passivity_tolerance_j"),
        model_file=_optional(_path, s, "model_file"),
        render_size=_render_size(s["render_size"]) if rendering else None,
        camera=_optional(_text, s, "camera") or "", render_overlay=_flag(s["render_overlay"], "render_overlay"))


# Each kind of tank setting, checked as make() checks its other keywords (ValueError naming the keyword).
_TANK_KIND_CHECKS = {
    "number": lambda s, key: _number(s[key], key),
    "optional number": lambda s, key: _optional(_number, s, key),
    "choice": lambda s, key: _text(s[key], key),
}


def _render_mode(value):
    if value is not None and value != "rgb_array":
        raise ValueError(f"render_mode {value!r}: etank renders None or 'rgb_array'")
    return value


def _render_size(value):
    if (not isinstance(value, (tuple, list)) or len(value) != 2 or
            not all(_is_integer(v) and v >= 1 for v in value)):
        raise ValueError(f"render_size: expected (width, height) in pixels, got {value!r}")
    return int(value[0]), int(value[1])


def _optional(check, settings, key):
    value = settings[key]
    return None if value is None else check(value, key)


def _text(value, key):
    if not isinstance(value, str):
        raise ValueError(f"{key}: expected a string, got {value!r}")
    return value


def _path(value, key):
    if not isinstance(value, (str, os.PathLike)):
        raise ValueError(f"{key}: expected a path, got {value!r}")
    return os.fspath(value)


def _number(value, key):
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{key}: expected a number, got {value!r}")
    return float(value)


def _count(value, key):
    if not _is_integer(value):
        raise ValueError(f"{key}: expected an integer >= 1, got {value!r}")
    return int(value)


def _flag(value, key):
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{key}: expected True or False, got {value!r}")
    return bool(value)


def _is_integer(value):
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def _checked_seed(seed):
    """None, or the seed as a Python int in [0, 2^64); numpy integers are taken, bools and floats are not."""
    if seed is None:
        return None
    if not _is_integer(seed):
        raise ValueError(f"seed: expected a non-negative integer or None, got {type(seed).__name__}")
    if not 0 <= int(seed) < _SEED_LIMIT:
        raise ValueError(f"seed {seed}: expected an integer in [0, 2^64)")
    return int(seed)


__all__ = ["Env", "gymnasium_id", "make", "make_registered", "register_gymnasium_ids"]
