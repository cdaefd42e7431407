"""A tank around any policy that outputs joint torques: the torque loop of a real robot, in Python."""
import numpy as np

from ._etank import EnergyTank


class Passivized:
    """Gates a torque policy with an energy tank, given the joint positions at every step.

        guard = Passivized(policy, initial_energy_j=2.0)
        guard.reset()
        tau_bar = guard(observation, q)   # q: joint positions now [rad]; returns the torque to apply [N m]

    Each call first accounts the interval that just ended (the torque applied since the previous call and the
    joints' displacement over it: tank.update), then asks policy(observation) for a torque and gates it
    (tank.gate). The torque must be held constant until the next call, as a torque loop does. Torques from
    elsewhere (no policy) go through filter(tau, q). The tank's keyword arguments are EnergyTank's; with
    power_limit_w the joint velocities qdot are needed too (guard(observation, q, qdot)).
    """

    def __init__(self, policy=None, **tank_config):
        self.policy = policy
        self.tank = EnergyTank(**tank_config)
        self._q_previous = None
        self._tau_applied = None

    def reset(self):
        """A new episode: the tank back to e0, no interval pending."""
        self.tank.reset()
        self._q_previous = None
        self._tau_applied = None

    def filter(self, tau, q, qdot=None):
        """Accounts the interval since the previous call with q, then gates tau (with qdot [rad/s] for a power
        limit); returns the torque to apply."""
        tau = _vector(tau, "tau")
        q = _vector(q, "q")
        if tau.shape != q.shape:
            raise ValueError(f"tau has {tau.size} components but q has {q.size}")
        if self._q_previous is not None:
            if q.shape != self._q_previous.shape:
                raise ValueError(f"q has {q.size} components, {self._q_previous.size} at the previous step")
            self.tank.update(self._tau_applied, self._q_previous, q)
        tau_bar = self.tank.gate(tau, qdot)
        self._q_previous = q
        self._tau_applied = tau_bar
        return tau_bar

    def __call__(self, observation, q, qdot=None):
        if self.policy is None:
            raise ValueError("Passivized: no policy given; use filter(tau, q)")
        return self.filter(self.policy(observation), q, qdot)

    @property
    def level(self):
        return self.tank.level

    @property
    def spent(self):
        return self.tank.spent

    @property
    def depleted(self):
        return self.tank.depleted


def _vector(value, what):
    try:
        array = np.array(value, dtype=np.float64, copy=True)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{what}: expected a 1-D array of numbers ({error})") from None
    if array.ndim != 1:
        raise ValueError(f"{what}: expected a 1-D array, got shape {array.shape}")
    return array
