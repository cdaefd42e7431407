"""etank.Passivized: a tank around a Python torque policy on a plant simulated in Python, fed the joint
positions each step — the same books as a hand-written EnergyTank loop, and a destabilising policy bounded."""
import math

import numpy as np
import pytest

import etank

MASS_KG, LENGTH_M, G = 1.0, 0.5, 9.81
INERTIA = MASS_KG * LENGTH_M ** 2
FRICTION = 0.05
DT_S, SUBSTEPS = 1e-3, 10


def energy_j(q, qdot):
    return 0.5 * INERTIA * qdot ** 2 + MASS_KG * G * LENGTH_M * (1.0 - math.cos(q))


def advance(q, qdot, tau):
    h = DT_S / SUBSTEPS
    for _ in range(SUBSTEPS):
        qdot += h * (tau - FRICTION * qdot - MASS_KG * G * LENGTH_M * math.sin(q)) / INERTIA
        q += h * qdot
    return q, qdot


def pumping_policy(observation):
    q, qdot = observation
    return np.array([2.0 * qdot + 0.5 * math.copysign(1.0, qdot if qdot else 1.0)])  # pushes along the motion


def run(guard, periods):
    q, qdot = 0.2, 0.0
    peak = energy_j(q, qdot)
    for _ in range(periods):
        tau = guard((q, qdot), [q])
        q, qdot = advance(q, qdot, float(tau[0]))
        peak = max(peak, energy_j(q, qdot))
    guard.filter([0.0], [q])  # accounts the last interval
    return peak


def test_matches_a_hand_written_tank_loop():
    guard = etank.Passivized(pumping_policy, initial_energy_j=0.8)
    run(guard, 2000)
    tank = etank.EnergyTank(initial_energy_j=0.8)
    q, qdot = 0.2, 0.0
    for _ in range(2000):
        tau = tank.gate(pumping_policy((q, qdot)))
        q_next, qdot = advance(q, qdot, float(tau[0]))
        tank.update(tau, [q], [q_next])
        q = q_next
    assert guard.spent == tank.spent and guard.level == tank.level and guard.depleted == tank.depleted


def test_destabilising_policy_is_bounded_by_what_left_the_tank():
    unbounded = etank.Passivized(pumping_policy, initial_energy_j=1e12)
    peak_free = run(unbounded, 5000)
    guard = etank.Passivized(pumping_policy, initial_energy_j=0.8)
    peak = run(guard, 5000)
    start = energy_j(0.2, 0.0)
    assert guard.depleted
    assert peak <= start + guard.spent  # the arm holds no more than it had plus what the tank gave
    assert peak_free > 10.0 * (start + guard.spent)  # and without a budget the policy pumps far more in
    guard.reset()
    assert guard.level == 0.8 and guard.spent == 0.0


def test_bad_arguments():
    guard = etank.Passivized(pumping_policy, initial_energy_j=1.0)
    with pytest.raises(ValueError):
        guard.filter([1.0, 2.0], [0.0])
    with pytest.raises(ValueError):
        guard.filter("a", [0.0])
    with pytest.raises(ValueError):
        guard.filter([[1.0]], [[0.0]])
    guard.filter([1.0], [0.0])
    with pytest.raises(ValueError):
        guard.filter([1.0, 1.0], [0.0, 0.0])  # the joint count changed mid-episode
    with pytest.raises(ValueError):
        etank.Passivized(None, initial_energy_j=1.0)((0.0, 0.0), [0.0])
    with pytest.raises(ValueError):
        etank.Passivized(pumping_policy, initial_energy_j=-1.0)
