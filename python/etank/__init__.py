"""etank from Python: the virtual energy tank, the environments by name, and a tank around any policy.

    import etank
    tank = etank.EnergyTank(initial_energy_j=3.0, threshold_j=0.0)
    w_bar = tank.gate(w)                       # w while the tank holds energy, zeros once it is empty
    tank.update(w_bar, q_before, q_after)      # the energy the torque put in over the interval [J]
    # a NaN/Inf or a wrong size raises ValueError and closes the tank (tank.fault names why) until reset()
    # beyond the paper: a fade-out band, a power limit (the gate then takes qdot), named ports
    tank = etank.EnergyTank(initial_energy_j=3.0, smooth_band_j=0.5, power_limit_w=20.0)
    w_bar = tank.gate(w, qdot)
    arm = etank.MultiPortTank("arm:7@50,gripper:2", initial_energy_j=10.0)   # arm.port_spent: ê by port

    env = etank.make("pendulum", tank_mode="inference", initial_energy_j=2.0, max_episode_steps=200)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(action)
    # with gymnasium installed, every task is registered as etank/<Task>-v0 when etank is imported
    env = gymnasium.make("etank/Pendulum-v0", tank_mode="inference", initial_energy_j=2.0, render_mode="rgb_array")
    frame = env.render()                       # H x W x 3 uint8, the tank gauge drawn over the scene

    policy = etank.Passivized(my_torque_policy, initial_energy_j=2.0)   # gates torques from joint positions

    etank.register_task("mine", "robot.xml", observation_size=8, observe=f, reward=g)   # your MJCF, Python reward
    etank.load_plugin("libmy_task.so")                                                 # a C++ task plugin

The same C++ code as the `etank` CLI runs underneath: an episode's energy books are the CLI's to the last bit.
Bad arguments raise ValueError. Without gymnasium, etank.make's environments keep the same API on a class of
their own (spaces with shape, dtype, bounds, sample and contains; np_random seeded as Gymnasium seeds it).
Importing the module sets MuJoCo's error and warning handlers (errors raise, nothing reads standard input or
writes MUJOCO_LOG.TXT). It does not link libtorch, so torch's threads (and a PyTorch the host imports) are the
host's; OpenBLAS's threads change only if initialize_process(blas_threads=N) asks.
"""
from ._etank import (  # noqa: F401  (the public names)
    EnergyTank,
    MultiPortTank,
    TaskEnergyEstimator,
    __version__,
    asset_directory,
    env_names,
    initial_energy_above,
    initialize_process,
    tank_fields,
    tank_modes,
)
from .envs import Env, gymnasium_id, make, register_gymnasium_ids  # noqa: F401
from .passivize import Passivized  # noqa: F401
from .tasks import load_plugin, register_task  # noqa: F401

initialize_process()
register_gymnasium_ids()  # after the handlers: it reads each task's time limit from its model

__all__ = [
    "EnergyTank",
    "Env",
    "MultiPortTank",
    "Passivized",
    "TaskEnergyEstimator",
    "asset_directory",
    "env_names",
    "gymnasium_id",
    "initial_energy_above",
    "initialize_process",
    "load_plugin",
    "make",
    "register_gymnasium_ids",
    "register_task",
    "tank_fields",
    "tank_modes",
]
