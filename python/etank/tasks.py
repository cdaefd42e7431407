"""Tasks from outside etank: your own MJCF with a Python observation and reward, or a C++ task plugin.

    def observe(state):                       # state: read-only views of the simulation (see register_task)
        tip, target = state.sites["fingertip"], state.sites["target"]
        return np.concatenate([np.cos(state.qpos), np.sin(state.qpos), np.tanh(state.qvel), tip[:2] - target[:2]])

    def reward(state, torque):                # torque: the joint torque applied over the step [N m]
        return 1.0 / (1.0 + 10.0 * np.linalg.norm(state.sites["fingertip"][:2] - state.sites["target"][:2]))

    etank.register_task("my_reacher", "reacher.xml", observation_size=8, observe=observe, reward=reward,
                        reward_range=(0.0, 1.0))
    env = etank.make("my_reacher", tank_mode="inference", initial_energy_j=2.0)   # or gymnasium.make(
    # "etank/MyReacher-v0", ...): a gymnasium.Env, so Stable-Baselines3's SAC("MlpPolicy", env) trains on it

    etank.load_plugin("build/libreacher_task.so")                                # a C++ plugin's tasks
"""
import numbers
import os

from . import _etank
from .envs import register_gymnasium_ids


def register_task(name, model_file, *, observation_size, observe, reward, reset=None, metrics=None,
                  metric_names=(), terminated=None, control_dt_s=0.02, max_episode_steps=500,
                  reward_range=(float("-inf"), float("inf")), joint_groups=None):
    """Registers the task `name` on the MJCF `model_file`, with Python callbacks; etank.make(name, ...) and, with
    gymnasium installed, gymnasium.make(etank.gymnasium_id(name), ...) then build it with any tank mode.

    Callbacks (each gets `state`: read-only numpy views of the simulation, valid while the environment lives and
    updated in place — state.qpos, qvel, sensordata, xpos (bodies x 3), site_xpos (sites x 3), time (0-d),
    bodies / sites: {name: position view}):
      observe(state) -> observation_size numbers
      reward(state, torque) -> a finite number within reward_range (torque: the applied joint torque [N m])
      reset(rng) -> (qpos, qvel) or None [None: the model's qpos0 at rest]; rng is a numpy Generator seeded from
          the episode's seed, so the same seed gives the same episode
      metrics(state) -> len(metric_names) numbers [None: no metrics]
      terminated(state) -> bool [None: episodes end at the time limit only]
    control_dt_s: the agent's period, a whole number of the model's timesteps; max_episode_steps: the time limit;
    reward_range (low, high): declared bounds (Extended Termination needs low >= 0); joint_groups: {name: [joint,
    ...]} for tank ports, in the order of the model's actuated joints.

    The model must satisfy what etank accounts and gates (the README's "Bring your own robot": motors on hinge
    or slide joints). The task is built and stepped once here, so a model etank refuses, a callback that raises
    (RuntimeError naming the callback, the original as __cause__), a wrong-sized or non-finite observation or a
    non-finite reward (ValueError) is reported by register_task, and nothing is registered. The same checks run on
    every later call. A name already registered is a ValueError. Returns the Gymnasium id (registered when
    gymnasium is importable)."""
    if not isinstance(name, str):
        raise ValueError(f"register_task: name must be a string, got {name!r}")
    if not isinstance(model_file, (str, os.PathLike)):
        raise ValueError(f"register_task: model_file must be a path, got {model_file!r}")
    model_path = os.path.abspath(os.fspath(model_file))
    if not os.path.isfile(model_path):
        raise ValueError(f"register_task: model_file {model_path}: no such file")
    if not isinstance(observation_size, numbers.Integral) or isinstance(observation_size, bool):
        raise ValueError(f"register_task: observation_size must be an integer, got {observation_size!r}")
    if not isinstance(max_episode_steps, numbers.Integral) or isinstance(max_episode_steps, bool):
        raise ValueError(f"register_task: max_episode_steps must be an integer, got {max_episode_steps!r}")
    try:
        reward_min, reward_max = (float(bound) for bound in reward_range)
    except (TypeError, ValueError):
        raise ValueError(f"register_task: reward_range must be (low, high), got {reward_range!r}") from None
    groups = [(str(group), [str(joint) for joint in joints]) for group, joints in (joint_groups or {}).items()]
    _etank.register_task(name=name, model_file=model_path, observation_size=int(observation_size), observe=observe,
                         reward=reward, reset=reset, metrics=metrics, metric_names=[str(m) for m in metric_names],
                         terminated=terminated, control_dt_s=float(control_dt_s),
                         max_episode_steps=int(max_episode_steps), reward_min=reward_min, reward_max=reward_max,
                         joint_groups=groups)
    register_gymnasium_ids()
    from .envs import gymnasium_id
    return gymnasium_id(name)


def load_plugin(path):
    """Loads a C++ task plugin (a shared library declaring ETANK_TASK_PLUGIN, as `etank --plugin` loads it) and
    registers its tasks, with Gymnasium too; returns their names. ValueError naming the path and the cause for a
    missing file, a library that is not a plugin, or a task name registered already."""
    names = _etank.load_plugin(os.fspath(path))
    register_gymnasium_ids()
    return names


__all__ = ["load_plugin", "register_task"]
