"""Environments by name with Gymnasium's API: reset(seed=None) -> (obs, info), step(action) -> (obs, reward,
terminated, truncated, info). When gymnasium is installed, Env is a gymnasium.Env with Box spaces (so that
Stable-Baselines3 and Gymnasium's checkers take it as it is); without it, the same class stands alone."""
import numpy as np

from . import _etank

try:  # optional: only for the base class and the spaces
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
except ImportError:  # pragma: no cover - depends on the host
    _gym = None
    _spaces = None

_Base = _gym.Env if _gym is not None else object


class Env(_Base):
    """One etank environment stack (task, tank mode, wrappers) as the CLI composes it.

    Observations and actions are float64 arrays; actions are normalised to [-1, 1]^action_size. The info dict
    carries the energy books of the step: delta_e_j, tank_level_j, energy_spent_j, tank_depleted, mech_energy_j,
    port_work_j, passivity_residual_j, port_energy_spent_j (ê of each named tank port, by name; empty without
    ports), the joints' q [rad], qdot [rad/s], tau [N m] and the task's metrics.
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, core_env):
        self._env = core_env
        self.name = core_env.name
        self.observation_size = core_env.observation_size
        self.action_size = core_env.action_size
        self.reward_range = core_env.reward_range
        self.max_episode_steps = core_env.max_episode_steps
        self.control_dt_s = core_env.control_dt_s
        self.physics_dt_s = core_env.physics_dt_s
        self.joint_count = core_env.joint_count
        self.metric_names = list(core_env.metric_names)
        self.tank_port_names = list(core_env.tank_port_names)
        if _spaces is not None:
            self.observation_space = _spaces.Box(-np.inf, np.inf, shape=(self.observation_size,), dtype=np.float64)
            self.action_space = _spaces.Box(-1.0, 1.0, shape=(self.action_size,), dtype=np.float64)

    def reset(self, *, seed=None, options=None):
        """Starts an episode. With a seed (an integer in [0, 2^64)) the random stream restarts from it."""
        if options:
            raise ValueError(f"reset: options are not supported, got {options!r}")
        return self._env.reset(seed)

    def step(self, action):
        """One agent step; raises ValueError for a wrong-sized, non-numeric or non-finite action."""
        return self._env.step(action)

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"etank.Env({self.name!r}, obs={self.observation_size}, act={self.action_size})"


def make(name="pendulum", *, tank_mode="off", initial_energy_j=None, threshold_j=0.0, rule="no_refill",
         max_energy_j=None, smooth_band_j=0.0, smooth_profile="cosine", power_limit_w=None, refill_stop_j=None,
         tank_ports=None, max_episode_steps=None, force=None, periodic_force=None, passivity_tolerance_j=1e-6,
         model_file=None):
    """An environment by name (etank.env_names()) with the tank in one of etank.tank_modes():
    off (ê measured, no gate), inference (gate), extended_termination, extended_state.

    initial_energy_j: e0 [J]; by default effectively unlimited (1e12 J) as in the CLI, so that only a budget
    given on purpose can deplete. The tank's other keywords are EnergyTank's and the CLI's --tank-* flags:
    smooth_band_j / smooth_profile (fade the torque out over [ε, ε + b]), power_limit_w (P_max [W]),
    refill_stop_j (exact rule). tank_ports: named ports over the environment's joint groups, as the CLI's text
    ("arm:7@50,gripper:2") or a list of (name, dofs[, power_limit_w]); info["port_energy_spent_j"] then holds
    each port's ê. force / periodic_force: the CLI's --force / --force-periodic texts.
    """
    if initial_energy_j is None:
        initial_energy_j = 1e12
    if max_episode_steps is not None and (isinstance(max_episode_steps, bool) or
                                          not isinstance(max_episode_steps, (int, np.integer))):
        raise ValueError(f"max_episode_steps: expected an integer >= 1, got {max_episode_steps!r}")
    return Env(_etank.make_env(name=name, tank_mode=tank_mode, initial_energy_j=float(initial_energy_j),
                               threshold_j=float(threshold_j), rule=rule, max_energy_j=max_energy_j,
                               smooth_band_j=float(smooth_band_j), smooth_profile=smooth_profile,
                               power_limit_w=power_limit_w, refill_stop_j=refill_stop_j, tank_ports=tank_ports,
                               max_episode_steps=None if max_episode_steps is None else int(max_episode_steps),
                               force=force, periodic_force=periodic_force,
                               passivity_tolerance_j=float(passivity_tolerance_j), model_file=model_file))
