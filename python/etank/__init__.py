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

    policy = etank.Passivized(my_torque_policy, initial_energy_j=2.0)   # gates torques from joint positions

The same C++ code as the `etank` CLI runs underneath: an episode's energy books are the CLI's to the last bit.
Bad arguments raise ValueError. Importing the module sets MuJoCo's error and warning handlers (errors raise,
nothing reads standard input or writes MUJOCO_LOG.TXT). It does not link libtorch, so torch's threads (and a
PyTorch the host imports) are the host's; OpenBLAS's threads change only if initialize_process(blas_threads=N)
asks.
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
    tank_modes,
)
from .envs import Env, make  # noqa: F401
from .passivize import Passivized  # noqa: F401

initialize_process()

__all__ = [
    "EnergyTank",
    "Env",
    "MultiPortTank",
    "Passivized",
    "TaskEnergyEstimator",
    "asset_directory",
    "env_names",
    "initial_energy_above",
    "initialize_process",
    "make",
    "tank_modes",
]
