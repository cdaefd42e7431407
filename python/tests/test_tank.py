"""etank.EnergyTank and task-energy estimation from Python: the C++ tank's rules, its validation as ValueError,
and no crash on arguments numpy cannot make a 1-D float array of."""
import math

import numpy as np
import pytest

import etank


def test_keyword_arguments_are_the_cpp_config_fields():
    tank = etank.EnergyTank(initial_energy_j=3.0, threshold_j=0.5, rule="exact", max_energy_j=4.0)
    assert (tank.initial_energy_j, tank.threshold_j, tank.rule, tank.max_energy_j) == (3.0, 0.5, "exact", 4.0)
    assert tank.level == 3.0 and tank.spent == 0.0 and not tank.depleted
    with pytest.raises(TypeError):
        etank.EnergyTank(3.0, 0.5)  # keywords only: a swapped e0 and threshold cannot pass silently


def test_update_takes_the_positive_work_and_the_gate_closes_at_the_threshold():
    tank = etank.EnergyTank(initial_energy_j=1.0, threshold_j=0.0)
    w = np.array([2.0, -1.0])
    assert np.array_equal(tank.gate(w), w)
    # w·Δq = 2·0.3 + (−1)·(−0.1) = 0.7 J leaves the tank
    assert tank.update(w, [0.0, 0.0], [0.3, -0.1]) == pytest.approx(0.7, abs=1e-15)
    assert tank.level == pytest.approx(0.3, abs=1e-15)
    # negative power does not refill with the paper's rule
    assert tank.update(w, [0.3, -0.1], [0.2, -0.1]) == 0.0
    assert tank.level == pytest.approx(0.3, abs=1e-15)
    tank.update(w, [0.2, -0.1], [0.4, -0.1])  # 0.4 J more: the level overshoots to −0.1 J and is not clamped
    assert tank.depleted and tank.level == pytest.approx(-0.1, abs=1e-15)
    assert tank.spent == pytest.approx(1.1, abs=1e-15)
    assert np.array_equal(tank.gate(w), np.zeros(2))
    tank.reset()
    assert tank.level == 1.0 and tank.spent == 0.0 and not tank.depleted


def test_exact_rule_refills_up_to_max_energy():
    tank = etank.EnergyTank(initial_energy_j=1.0, rule="exact", max_energy_j=1.2)
    assert tank.update([1.0], [0.0], [-0.5]) == pytest.approx(-0.2)  # 0.5 J offered, 0.2 J fit
    assert tank.level == pytest.approx(1.2) and tank.refilled == pytest.approx(0.2)


def test_update_with_displacement_matches_update():
    a = etank.EnergyTank(initial_energy_j=5.0)
    b = etank.EnergyTank(initial_energy_j=5.0)
    a.update([1.5, 2.0], [0.1, 0.2], [0.4, 0.1])
    b.update_with_displacement([1.5, 2.0], [0.4 - 0.1, 0.1 - 0.2])
    assert a.level == b.level and a.spent == b.spent


@pytest.mark.parametrize("kwargs, field", [
    ({"initial_energy_j": -1.0}, "initial_energy_j"),
    ({"initial_energy_j": math.nan}, "initial_energy_j"),
    ({"initial_energy_j": 1.0, "threshold_j": 1.0}, "threshold_j"),
    ({"threshold_j": -0.1}, "threshold_j"),
    ({"rule": "no_refill", "max_energy_j": 2.0}, "max_energy_j"),
    ({"rule": "exact", "max_energy_j": 0.5}, "max_energy_j"),
    ({"rule": "sometimes"}, "sometimes"),
])
def test_bad_configs_raise_value_error_naming_the_field(kwargs, field):
    with pytest.raises(ValueError, match=field):
        etank.EnergyTank(**kwargs)


def test_arrays_numpy_can_convert_are_accepted():
    tank = etank.EnergyTank(initial_energy_j=10.0)
    for w in ([1, 2], np.array([1, 2], dtype=np.int32), np.array([1.0, 2.0], dtype=np.float32), (1.0, 2.0)):
        assert tank.gate(w).dtype == np.float64
    assert tank.update(np.array([1, 1], dtype=np.int64), [0, 0], np.array([1, 1], dtype=np.float32)) == 2.0
    strided = np.arange(6.0)[::2]  # not contiguous: copied, not misread
    assert np.array_equal(tank.gate(strided), [0.0, 2.0, 4.0])


@pytest.mark.parametrize("w", [np.zeros((2, 2)), "abc", 3.0, None, {"a": 1}, [[1.0], [2.0]], ["x", "y"]])
def test_wrong_shapes_and_types_raise_value_error(w):
    tank = etank.EnergyTank(initial_energy_j=1.0)
    with pytest.raises(ValueError, match="w"):
        tank.gate(w)
    with pytest.raises(ValueError):
        tank.update(w, [0.0, 0.0], [0.0, 0.0])


def test_size_mismatch_and_non_finite_input_raise_value_error_and_leave_the_tank_unchanged():
    tank = etank.EnergyTank(initial_energy_j=1.0)
    with pytest.raises(ValueError, match="entries"):
        tank.update([1.0, 2.0], [0.0], [0.0])
    assert tank.fault == "fault_size_mismatch"
    tank.reset()
    with pytest.raises(ValueError, match="not finite"):
        tank.update([math.nan], [0.0], [1.0])
    tank.reset()
    with pytest.raises(ValueError, match="torque is not finite"):
        tank.gate([math.inf])
    assert tank.level == 1.0 and tank.spent == 0.0
    assert tank.fault_count == 3


def test_a_fault_closes_the_tank_until_reset():
    tank = etank.EnergyTank(initial_energy_j=10.0)
    assert tank.fault is None and tank.fault_count == 0
    with pytest.raises(ValueError, match="joint position"):
        tank.update([1.0], [0.0], [math.nan])
    assert tank.fault == "fault_nonfinite_position" and tank.gate_factor == 0.0
    with pytest.raises(ValueError, match="closed by an earlier fault .fault_nonfinite_position"):
        tank.gate([1.0])  # a good torque is refused too: the tank is closed
    with pytest.raises(ValueError, match="closed"):
        tank.update([1.0], [0.0], [0.5])
    assert tank.spent == 0.0 and tank.fault_count == 1
    tank.reset()
    assert tank.fault is None and tank.fault_count == 1
    assert np.array_equal(tank.gate([1.0]), [1.0])


def test_task_energy_estimator_and_initial_energy_above():
    estimator = etank.TaskEnergyEstimator()
    with pytest.raises(RuntimeError):
        _ = estimator.task_energy_j  # no episode yet
    for spent in (1.0, 3.0, 2.0):
        estimator.add_episode(spent)
    assert estimator.episodes == 3 and estimator.task_energy_j == 3.0 and estimator.mean_j == 2.0
    assert etank.initial_energy_above(3.0, 0.1) == pytest.approx(3.3)
    with pytest.raises(ValueError):
        estimator.add_episode(-1.0)
    with pytest.raises(ValueError):
        etank.initial_energy_above(3.0, -0.5)
    with pytest.raises(ValueError):
        etank.initial_energy_above(0.0, 0.1)
