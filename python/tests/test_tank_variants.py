"""The tank beyond the paper from Python: the fade-out band, the power limit, the refill stop and named ports,
as EnergyTank / MultiPortTank keywords and as etank.make(...) keywords, with the C++ validation as ValueError."""
import math

import numpy as np
import pytest

import etank


def test_every_config_field_is_a_keyword_and_reads_back():
    tank = etank.EnergyTank(initial_energy_j=3.0, threshold_j=0.5, rule="exact", max_energy_j=4.0,
                            smooth_band_j=0.25, smooth_profile="linear", power_limit_w=7.0, refill_stop_j=3.5)
    assert (tank.smooth_band_j, tank.smooth_profile, tank.power_limit_w, tank.refill_stop_j) == (0.25, "linear", 7.0, 3.5)
    plain = etank.EnergyTank()
    assert (plain.smooth_band_j, plain.smooth_profile, plain.power_limit_w, plain.refill_stop_j) == (0.0, "cosine", None, None)


@pytest.mark.parametrize("profile, expected", [("linear", 0.25), ("cosine", 0.5 * (1.0 - math.cos(math.pi / 4)))])
def test_the_band_fades_the_torque_with_its_profile(profile, expected):
    tank = etank.EnergyTank(initial_energy_j=1.0, threshold_j=0.0, smooth_band_j=0.5, smooth_profile=profile)
    assert tank.gate_factor == 1.0 and np.array_equal(tank.gate([2.0]), [2.0])
    tank.update_with_displacement([1.0], [0.875])  # level 0.125 J: a quarter into the band
    assert tank.level == pytest.approx(0.125, abs=1e-15)
    assert tank.gate_factor == pytest.approx(expected, abs=1e-15)
    assert tank.gate([2.0])[0] == pytest.approx(2.0 * expected, abs=1e-15)


def test_a_zero_band_is_the_hard_switch_bit_for_bit():
    hard, banded = etank.EnergyTank(initial_energy_j=1.0), etank.EnergyTank(initial_energy_j=1.0, smooth_band_j=0.0)
    rng = np.random.default_rng(3)
    for _ in range(200):
        w, dq = rng.normal(size=3), rng.normal(scale=0.05, size=3)
        assert np.array_equal(hard.gate(w), banded.gate(w))
        assert hard.update_with_displacement(hard.gate(w), dq) == banded.update_with_displacement(banded.gate(w), dq)
    assert hard.level == banded.level and hard.depleted


def test_the_power_limit_needs_the_velocity_and_scales_the_predicted_outflow_to_the_limit():
    tank = etank.EnergyTank(initial_energy_j=100.0, power_limit_w=5.0)
    with pytest.raises(ValueError, match="qdot"):
        tank.gate([2.0])
    assert tank.fault == "fault_velocity_required"  # failed closed: the tank stays shut until reset()
    tank.reset()
    # wᵀq̇ = 20 W predicted; the one factor that brings it to 5 W is 0.25
    assert tank.gate([2.0], [10.0])[0] == pytest.approx(0.5, abs=1e-15)
    assert tank.gate([2.0], [1.0])[0] == 2.0  # 2 W: within the limit
    assert tank.gate([2.0], [-10.0])[0] == 2.0  # energy coming back is not limited
    with pytest.raises(ValueError, match="joint velocity"):
        tank.gate([2.0], [1.0, 2.0])


def test_refills_stop_at_the_refill_stop():
    tank = etank.EnergyTank(initial_energy_j=1.0, rule="exact", refill_stop_j=1.2)
    tank.update_with_displacement([1.0], [-0.5])
    assert tank.level == pytest.approx(1.5)  # below the stop when offered: the whole refill is accepted
    tank.update_with_displacement([1.0], [-0.5])
    assert tank.level == pytest.approx(1.5)  # at or above it: refused


@pytest.mark.parametrize("kwargs, field", [
    ({"smooth_band_j": -1.0}, "smooth_band_j"),
    ({"smooth_band_j": math.inf}, "smooth_band_j"),
    ({"smooth_profile": "square"}, "square"),
    ({"power_limit_w": 0.0}, "power_limit_w"),
    ({"power_limit_w": math.nan}, "power_limit_w"),
    ({"refill_stop_j": 2.0}, "refill_stop_j"),  # no_refill never refills
    ({"rule": "exact", "refill_stop_j": 0.0}, "refill_stop_j"),
])
def test_bad_variant_configs_raise_value_error_naming_the_field(kwargs, field):
    with pytest.raises(ValueError, match=field):
        etank.EnergyTank(**kwargs)


def test_ports_from_text_or_tuples_keep_their_own_books():
    from_text = etank.MultiPortTank("arm:2@50,gripper:1", initial_energy_j=10.0)
    from_list = etank.MultiPortTank([("arm", 2, 50.0), ("gripper", 1)], initial_energy_j=10.0)
    assert from_text.ports == from_list.ports == "arm:2@50,gripper:1"
    assert from_text.port_names == ["arm", "gripper"] and from_text.dofs == 3
    for tank in (from_text, from_list):
        w = tank.gate([1.0, 2.0, -3.0], [0.0, 0.0, 0.0])
        tank.update(w, [0.0, 0.0, 0.0], [0.1, 0.1, 0.1])  # arm 0.3 J out; the gripper's −0.3 J does not refill
    assert from_text.port_spent == pytest.approx({"arm": 0.3, "gripper": 0.0}, abs=1e-15)
    assert from_text.spent == pytest.approx(0.3, abs=1e-15) and from_text.level == pytest.approx(9.7, abs=1e-15)
    assert from_text.level == from_list.level


def test_one_port_over_every_joint_is_the_plain_tank():
    plain = etank.EnergyTank(initial_energy_j=2.0, smooth_band_j=0.5)
    ported = etank.MultiPortTank("all:3", initial_energy_j=2.0, smooth_band_j=0.5)
    rng = np.random.default_rng(7)
    for _ in range(300):
        w, dq = rng.normal(size=3), rng.normal(scale=0.02, size=3)
        a, b = plain.gate(w), ported.gate(w)
        assert np.array_equal(a, b)
        plain.update_with_displacement(a, dq)
        ported.update_with_displacement(b, dq)
    assert plain.level == ported.level and plain.spent == ported.spent == ported.port_spent["all"]


@pytest.mark.parametrize("ports, message", [
    ("", "port"), ("arm:0", "arm"), ("arm:2,arm:1", "arm"), ("a-b:1", "a-b"), ("arm:2@-1", "arm"),
    ([("arm",)], "port"), ([("arm", 2.5)], "port"), ([("arm", 0)], "arm"), (7, "ports"),
])
def test_bad_ports_raise_value_error(ports, message):
    with pytest.raises(ValueError, match=message):
        etank.MultiPortTank(ports, initial_energy_j=1.0)


def test_a_ported_tank_refuses_wrong_sizes():
    tank = etank.MultiPortTank("arm:2,gripper:1", initial_energy_j=1.0)
    with pytest.raises(ValueError, match="the ports have 3"):
        tank.gate([1.0, 2.0])
    tank.reset()
    with pytest.raises(ValueError, match="entries"):
        tank.update([1.0, 2.0, 3.0], [0.0, 0.0], [0.0, 0.0, 0.0])


def test_make_takes_the_variants_and_reports_each_ports_energy():
    env = etank.make("door", tank_mode="inference", initial_energy_j=50.0, smooth_band_j=5.0,
                     power_limit_w=200.0, tank_ports="arm:7@100,gripper:2", max_episode_steps=20)
    assert env.tank_port_names == ["arm", "gripper"]
    env.reset(seed=1)
    rng = np.random.default_rng(1)
    for _ in range(20):
        _, _, terminated, truncated, info = env.step(rng.uniform(-1.0, 1.0, size=env.action_size))
        ports = info["port_energy_spent_j"]
        assert set(ports) == {"arm", "gripper"}
        assert ports["arm"] + ports["gripper"] == pytest.approx(info["energy_spent_j"], abs=1e-9)
    assert ports["arm"] > 0.0
    plain = etank.make("pendulum", max_episode_steps=2)
    assert plain.tank_port_names == [] and plain.reset(seed=0)[1]["port_energy_spent_j"] == {}


@pytest.mark.parametrize("kwargs, message", [
    ({"name": "door", "tank_ports": "arm:3"}, "arm"),
    ({"name": "pendulum", "tank_ports": "hinge:1,extra:1"}, "extra"),
    ({"name": "pendulum", "smooth_band_j": -0.5}, "smooth_band_j"),
    ({"name": "pendulum", "smooth_profile": "square"}, "square"),
    ({"name": "pendulum", "power_limit_w": -1.0}, "power_limit_w"),
])
def test_make_refuses_bad_variants(kwargs, message):
    with pytest.raises(ValueError, match=message):
        etank.make(**kwargs)


def test_passivized_passes_the_velocity_to_a_power_limited_tank():
    guard = etank.Passivized(initial_energy_j=100.0, power_limit_w=1.0)
    assert guard.filter([4.0], [0.0], [1.0])[0] == pytest.approx(1.0, abs=1e-15)  # 4 W predicted, 1 W allowed
    with pytest.raises(ValueError, match="qdot"):
        guard.filter([4.0], [0.1])


def test_a_recharging_tank_gains_p_in_t_per_update_up_to_e_max():
    tank = etank.EnergyTank(initial_energy_j=1.0, max_energy_j=1.75, recharge_w=4.0, tick_period_s=0.125)
    assert tank.recharge_w == 4.0
    for level in (1.5, 1.75, 1.75):  # 0.5 J per update, then full
        assert tank.update_with_displacement([0.0], [0.0]) == 0.0  # the port's flow: the charge is apart
        assert tank.level == level
    assert tank.recharged == 0.75 and tank.refilled == 0.75
    with pytest.raises(ValueError, match="tick period"):
        etank.EnergyTank(initial_energy_j=1.0, max_energy_j=2.0, recharge_w=1.0)
    with pytest.raises(ValueError, match="recharge_w = 1 needs max_energy_j"):
        etank.EnergyTank(initial_energy_j=1.0, recharge_w=1.0, tick_period_s=0.01)


def test_an_environment_recharges_at_its_physics_rate_and_the_passivity_check_counts_the_charge():
    env = etank.make("pendulum", tank_mode="inference", initial_energy_j=0.2, max_energy_j=0.5, recharge_w=0.5,
                     max_episode_steps=300)
    env.reset(seed=3)
    rng = np.random.default_rng(3)
    levels = []
    for _ in range(300):
        _, _, terminated, truncated, info = env.step(rng.uniform(-1.0, 1.0, size=env.action_size))
        levels.append(info["tank_level_j"])
        assert info["passivity_residual_j"] <= 1e-6  # the charger's joules are supplied work, not a violation
        if terminated or truncated:
            break
    assert max(levels) <= 0.5
    assert info["energy_spent_j"] > 0.2  # more than e0 has left the tank: the charge paid for the rest
