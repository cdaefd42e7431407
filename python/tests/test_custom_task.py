"""Tasks from outside etank in Python (etank.register_task, etank.load_plugin): the user's MJCF with Python
callbacks makes an environment with the tank modes and energy books of a built-in task, the same seed gives the
same episode, and a callback that raises or returns a wrong-sized observation or a non-finite reward is an
exception naming the task, the callback and the cause — at registration, where nothing is registered, and later."""
import math
import os

import numpy as np
import pytest

import custom_tasks
import etank


def test_a_python_task_runs_with_the_tank_and_its_energy_books():
    env = etank.make(custom_tasks.NAME, tank_mode="inference", initial_energy_j=0.05, tank_ports="arm:2")
    obs, info = env.reset(seed=3)
    assert obs.shape == (8,) and env.action_size == 2
    assert info["metrics"]["distance_m"] == pytest.approx(np.hypot(obs[6], obs[7]))
    depleted = False
    for _ in range(100):
        obs, reward, terminated, truncated, info = env.step(np.ones(2))
        assert 0.0 < reward <= 1.0
        depleted = depleted or info["tank_depleted"]
    assert depleted, "a 0.05 J tank driven at full torque runs empty"
    assert info["port_energy_spent_j"]["arm"] == pytest.approx(info["energy_spent_j"])
    assert info["energy_spent_j"] <= 0.05 + 0.05  # e0 plus at most the step in which it ran empty


def test_the_same_seed_gives_the_same_episode_and_another_seed_another():
    def episode(seed):
        env = etank.make(custom_tasks.NAME)
        observations = [env.reset(seed=seed)[0]]
        for k in range(30):
            observations.append(env.step(np.array([math.sin(k), math.cos(k)]))[0])
        return np.array(observations)

    assert np.array_equal(episode(5), episode(5))
    assert not np.array_equal(episode(5), episode(6))


def test_the_state_views_are_read_only():
    seen = {}

    def observe(state):
        seen["qpos"] = state.qpos
        return custom_tasks.observe(state)

    etank.register_task("py_reacher_views", custom_tasks.MODEL, observation_size=8, observe=observe,
                        reward=custom_tasks.reward)
    with pytest.raises(ValueError, match="read-only"):
        seen["qpos"][0] = 1.0


def register_broken(name, **callbacks):
    arguments = dict(observation_size=8, observe=custom_tasks.observe, reward=custom_tasks.reward)
    arguments.update(callbacks)
    etank.register_task(name, custom_tasks.MODEL, **arguments)


def test_a_callback_that_raises_is_named_with_its_cause_and_nothing_is_registered():
    def observe(state):
        raise ZeroDivisionError("no observation today")

    with pytest.raises(RuntimeError, match=r"task 'py_raises': the observe callback raised ZeroDivisionError: "
                                           r"no observation today") as raised:
        register_broken("py_raises", observe=observe)
    assert isinstance(raised.value.__cause__, ZeroDivisionError)
    assert "py_raises" not in etank.env_names()


def test_a_wrong_sized_observation_is_named():
    with pytest.raises(ValueError, match=r"task 'py_short': the observe callback returned 7 observation values, "
                                         r"the task declares 8"):
        register_broken("py_short", observe=lambda state: custom_tasks.observe(state)[:7])
    assert "py_short" not in etank.env_names()


@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_a_non_finite_reward_is_named(bad):
    name = "py_nonfinite_" + ("nan" if math.isnan(bad) else "inf")
    with pytest.raises(ValueError, match=rf"task '{name}': the reward callback returned {bad}"):
        register_broken(name, reward=lambda state, torque: bad)


def test_a_reward_outside_the_declared_range_is_named():
    with pytest.raises(ValueError, match=r"outside the declared reward_range \(0, 1\)"):
        register_broken("py_range", reward=lambda state, torque: -1.0, reward_range=(0.0, 1.0))


def test_a_failure_after_registration_surfaces_from_step():
    calls = {"n": 0}

    def reward(state, torque):
        calls["n"] += 1
        if calls["n"] > 5:
            raise KeyError("late")
        return 0.5

    register_broken("py_late", reward=reward)
    env = etank.make("py_late")
    env.reset(seed=0)
    with pytest.raises(RuntimeError, match="task 'py_late': the reward callback raised KeyError") as raised:
        for _ in range(10):
            env.step(np.zeros(2))
    assert isinstance(raised.value.__cause__, KeyError)


def test_a_name_registered_twice_is_refused():
    with pytest.raises(ValueError, match=r"task 'pendulum' from Python is already registered \(by built-in\)"):
        register_broken("pendulum")


def test_a_model_etank_cannot_gate_is_refused_with_the_reason(tmp_path):
    servo = open(custom_tasks.MODEL).read().replace(
        '<motor name="shoulder" joint="shoulder" ctrllimited="true" ctrlrange="-1 1" gear="0.2"/>',
        '<position name="shoulder" joint="shoulder" kp="1" ctrllimited="true" ctrlrange="-1 1"/>')
    model = tmp_path / "servo.xml"
    model.write_text(servo)
    with pytest.raises(ValueError, match="actuator 'shoulder' has activation dynamics or a bias term"):
        etank.register_task("py_servo", model, observation_size=8, observe=custom_tasks.observe,
                            reward=custom_tasks.reward)


def test_a_missing_plugin_is_a_value_error_naming_it(tmp_path):
    with pytest.raises(ValueError, match=r"plugin '.*missing.so': no such file"):
        etank.load_plugin(tmp_path / "missing.so")


@pytest.mark.skipif("ETANK_TEST_REACHER_PLUGIN" not in os.environ, reason="the example plugin's path is not given")
def test_the_example_plugin_loads_into_python():
    assert etank.load_plugin(os.environ["ETANK_TEST_REACHER_PLUGIN"]) == ["reacher"]
    obs, _ = etank.make("reacher").reset(seed=1)
    assert obs.shape == (8,)


def test_the_python_example_runs_as_documented():
    """examples/python/custom_task.py in a process of its own (its task name is its own): the gated episode runs
    the tank empty."""
    import subprocess
    import sys

    example = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python", "custom_task.py")
    result = subprocess.run([sys.executable, example, "--sac-steps", "200"], capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith("1. tank off: return ") and "e* = " in lines[0]
    assert lines[1].startswith("2. gated at e0 = e*/2: ") and lines[1].endswith("depleted: True")
