"""etank's tasks in Gymnasium's registry: every task of etank's list is etank/<Task>-v0 with its time limit;
gymnasium.make passes etank's keywords and its TimeLimit is the episodes' one limit; etank.make's spec rebuilds
the same environment; frames through gymnasium.make. Needs a Gymnasium: CTest runs it against the stand-in in
gymnasium_standin/ and, when ETANK_GYMNASIUM_SOURCES names one, the real one (which also runs its check_env)."""
import warnings

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

import etank  # noqa: E402  (after gymnasium: etank registers its ids when gymnasium is importable)
import custom_tasks  # noqa: E402  (a task with Python callbacks: registered by id like the built-in ones)

TASKS = etank.env_names()
REAL_GYMNASIUM = not getattr(gymnasium, "STANDIN", False)


def run(env, seed, steps, action_value=0.3):
    """The books of `steps` constant-action steps from reset(seed): a list of (obs, reward, terminated,
    truncated, energy_spent_j)."""
    env.reset(seed=seed)
    action = np.full(env.action_space.shape, action_value)
    books = []
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(action)
        books.append((obs.tolist(), reward, terminated, truncated, info["energy_spent_j"]))
    return books


@pytest.mark.parametrize("task", TASKS)
def test_every_task_is_registered_with_its_own_time_limit(task):
    env_id = etank.gymnasium_id(task)
    spec = gymnasium.registry[env_id]
    assert spec.entry_point == "etank.envs:make_registered" and spec.kwargs == {"name": task}
    assert spec.max_episode_steps == etank.make(task).max_episode_steps >= 1
    assert [i for i in gymnasium.registry if i.startswith("etank/")] == [etank.gymnasium_id(t) for t in TASKS]


def test_a_task_with_python_callbacks_is_made_by_id_with_etanks_keywords():
    env = gymnasium.make("etank/PyReacher-v0", tank_mode="inference", initial_energy_j=0.05)
    obs, _ = env.reset(seed=0)
    assert obs.shape == (8,) and env.spec.max_episode_steps == 200
    depleted = False
    for _ in range(100):
        obs, reward, terminated, truncated, info = env.step(np.ones(2))
        depleted = depleted or info["tank_depleted"]
    assert depleted and 0.0 < reward <= 1.0


def test_ids_are_the_task_names_in_camel_case():
    assert etank.gymnasium_id("pendulum") == "etank/Pendulum-v0"
    assert etank.gymnasium_id("door") == "etank/Door-v0"
    assert etank.gymnasium_id("door_field") == "etank/DoorField-v0"


def test_registering_again_keeps_the_ids_as_they_are():
    before = {i: s for i, s in gymnasium.registry.items() if i.startswith("etank/")}
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # Gymnasium warns when an id is registered over
        etank.register_gymnasium_ids()
    assert {i: s for i, s in gymnasium.registry.items() if i.startswith("etank/")} == before


@pytest.mark.parametrize("task", TASKS)
def test_gymnasium_make_builds_the_task_with_etanks_keywords(task):
    env = gymnasium.make(etank.gymnasium_id(task), tank_mode="extended_state", initial_energy_j=2.0)
    assert isinstance(env.unwrapped, etank.Env) and env.unwrapped.name == task
    obs, _ = env.reset(seed=0)
    assert obs.shape == (etank.make(task).observation_size + 1,) and obs[-1] == 1.0  # e_k / e0 appended
    assert env.spec.id == etank.gymnasium_id(task)
    assert env.spec.max_episode_steps == gymnasium.registry[etank.gymnasium_id(task)].max_episode_steps
    assert env.spec.kwargs["tank_mode"] == "extended_state"
    env.close()


def test_gymnasiums_time_limit_is_the_one_limit_shorter_or_longer_than_the_tasks():
    short = gymnasium.make("etank/Pendulum-v0", max_episode_steps=3)
    assert [step[3] for step in run(short, 0, 3)] == [False, False, True]
    task_limit = etank.make("pendulum").max_episode_steps
    longer = gymnasium.make("etank/Pendulum-v0", max_episode_steps=task_limit + 2)
    truncations = [step[3] for step in run(longer, 0, task_limit + 2)]
    assert not any(truncations[:-1]) and truncations[-1], "etank's own limit must not cut gymnasium's short"
    assert longer.unwrapped.max_episode_steps is None  # the limit is gymnasium's TimeLimit


def test_gymnasium_make_runs_etanks_episode_to_the_last_bit():
    through_gymnasium = gymnasium.make("etank/Pendulum-v0", tank_mode="inference", initial_energy_j=0.2,
                                       max_episode_steps=40)
    direct = etank.make("pendulum", tank_mode="inference", initial_energy_j=0.2, max_episode_steps=40)
    assert run(through_gymnasium, 5, 40, 1.0) == run(direct, 5, 40, 1.0)


def test_etank_make_has_a_spec_that_rebuilds_the_same_environment():
    env = etank.make("pendulum", tank_mode="inference", initial_energy_j=0.3, max_episode_steps=7)
    assert env.spec.id == "etank/Pendulum-v0" and env.spec.max_episode_steps == 7
    assert env.spec.kwargs == {"name": "pendulum", "tank_mode": "inference", "initial_energy_j": 0.3}
    again = env.spec.make()
    assert run(again, 3, 7, 1.0) == run(env, 3, 7, 1.0)
    assert run(again, 3, 7)[-1][3] is True  # truncated at the spec's 7 steps


def test_gymnasium_make_renders_rgb_arrays():
    env = gymnasium.make("etank/Door-v0", render_mode="rgb_array", render_size=(40, 30))
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (30, 40, 3) and frame.dtype == np.uint8
    assert env.unwrapped.metadata["render_fps"] == pytest.approx(1.0 / env.unwrapped.control_dt_s)
    env.close()


@pytest.mark.parametrize("kwargs, message", [
    ({"tank": {"initial_energy_j": 1.0}}, "unknown keyword 'tank'"),
    ({"tank_mode": "sometimes"}, "sometimes"),
    ({"render_mode": "ansi"}, "render_mode"),
])
def test_bad_keywords_through_gymnasium_make_are_one_line_value_errors(kwargs, message):
    with pytest.raises(ValueError, match=message) as error:
        gymnasium.make("etank/Pendulum-v0", **kwargs)
    assert "\n" not in str(error.value)


@pytest.mark.skipif(not REAL_GYMNASIUM, reason="the stand-in has no env_checker")
@pytest.mark.parametrize("task", TASKS)
@pytest.mark.parametrize("made_by", ["etank.make", "gymnasium.make"])
def test_gymnasiums_own_check_env_passes(task, made_by):
    from gymnasium.utils.env_checker import check_env

    if made_by == "etank.make":
        env = etank.make(task)
    else:
        env = gymnasium.make(etank.gymnasium_id(task), render_mode="rgb_array", render_size=(64, 48)).unwrapped
    with pytest.warns(UserWarning) as caught:
        check_env(env)
    # the only warnings: the observations' unbounded Box (as Gymnasium's own MuJoCo tasks have)
    assert all("infinity" in str(w.message) for w in caught), [str(w.message) for w in caught]
