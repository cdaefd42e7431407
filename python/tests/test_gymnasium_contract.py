"""Gymnasium's environment checker (gymnasium.utils.env_checker.check_env, 1.2.x), replicated check by check on
every task of etank's list (a task with Python callbacks too, custom_tasks.py): the spaces, reset's return and seeding, step's return and determinism, the render
modes and frames, close, and no deprecated API. Gymnasium is not a Debian package, so CI runs these on whatever
is importable: etank's own class without gymnasium, the stand-in in gymnasium_standin/ (CTest's *.standin
variants), or a real Gymnasium (ETANK_GYMNASIUM_SOURCES, or one installed)."""
import copy
import inspect
import warnings

import numpy as np
import pytest

import custom_tasks  # noqa: F401  (registers a task with Python callbacks: held to the same checks)
import etank

try:
    import gymnasium
except ImportError:
    gymnasium = None

TASKS = etank.env_names()
SMALL_FRAME = (64, 48)  # width, height: enough to see the scene, cheap on the CPU renderer


def same_data(a, b):
    """Gymnasium's data_equivalence with exact=True: the same types, keys, shapes, dtypes and values."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same_data(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(same_data(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and a.dtype == b.dtype and bool(np.all(a == b))
    return a == b


def rng_state(env):
    return copy.deepcopy(env.unwrapped._np_random.bit_generator.state)


@pytest.fixture(params=TASKS)
def env(request):
    made = etank.make(request.param)
    yield made
    made.close()


def test_the_environment_is_a_gymnasium_env_when_gymnasium_is_there():
    made = etank.make("pendulum")
    if gymnasium is not None:
        assert isinstance(made, gymnasium.Env)
        assert isinstance(made.observation_space, gymnasium.spaces.Box)
    assert made.unwrapped is made


def test_spaces_are_float64_boxes_of_the_tasks_sizes(env):
    for space, size in ((env.observation_space, env.observation_size), (env.action_space, env.action_size)):
        assert space.shape == (size,) and size >= 1
        assert space.dtype == np.float64
        assert space.low.shape == space.shape and space.high.shape == space.shape
        assert np.all(space.low < space.high)
    # normalised actions, as check_env recommends and the transducers expect
    assert np.all(env.action_space.low == -1.0) and np.all(env.action_space.high == 1.0)


def test_reset_returns_an_observation_of_the_space_and_an_info_dict(env):
    result = env.reset()
    assert isinstance(result, tuple) and len(result) == 2
    obs, info = result
    assert isinstance(obs, np.ndarray) and obs.dtype == env.observation_space.dtype
    assert obs in env.observation_space
    assert isinstance(info, dict) and "energy_spent_j" in info


def test_reset_with_a_seed_seeds_np_random_and_the_episode(env):
    # check_reset_seed_determinism, step by step
    obs_1, _ = env.reset(seed=123)
    assert env.unwrapped._np_random is not None, "reset(seed) must call super().reset(seed=seed)"
    rng_1 = rng_state(env)
    obs_2, _ = env.reset()
    obs_3, _ = env.reset(seed=123)
    rng_3 = rng_state(env)
    obs_4, _ = env.reset()
    assert all(o in env.observation_space for o in (obs_1, obs_2, obs_3, obs_4))
    assert same_data(obs_1, obs_3), "the same seed must give the same first observation"
    assert same_data(obs_2, obs_4), "reset() after reset(seed=123) must go on the same way"
    assert rng_1 == rng_3
    obs_5, _ = env.reset(seed=456)
    assert rng_state(env) != rng_1 and not same_data(obs_5, obs_1)
    # seeded as Gymnasium seeds it: PCG64 from the seed's SeedSequence
    assert rng_1 == np.random.default_rng(123).bit_generator.state


def test_unseeded_copies_start_apart_and_seeded_copies_together():
    first, second = etank.make("pendulum"), etank.make("pendulum")
    assert not same_data(first.reset()[0], second.reset()[0]), "unseeded environments must not share a stream"
    assert same_data(first.reset(seed=9)[0], second.reset(seed=9)[0])


def test_reset_has_gymnasiums_keywords_and_nothing_deprecated(env):
    parameters = inspect.signature(env.reset).parameters
    assert parameters["seed"].default is None and parameters["options"].default is None
    assert parameters["seed"].kind is inspect.Parameter.KEYWORD_ONLY
    assert "return_info" not in parameters
    assert not callable(getattr(env, "seed", None)), "seeding is reset(seed=...), not env.seed"
    assert not hasattr(env, "reward_range"), "reward_range is gone from Gymnasium 1.0"


def test_reset_takes_empty_options_and_refuses_others(env):
    obs, _ = env.reset(options={})
    assert obs in env.observation_space
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"start": 0})


def test_sampled_actions_lie_in_the_action_space_and_step(env):
    env.action_space.seed(0)
    env.reset(seed=0)
    for _ in range(20):
        action = env.action_space.sample()
        assert action in env.action_space and action.dtype == np.float64
        obs, reward, terminated, truncated, info = env.step(action)
        assert obs in env.observation_space


def test_step_returns_gymnasiums_five_tuple(env):
    env.reset(seed=0)
    result = env.step(env.action_space.sample())
    assert isinstance(result, tuple) and len(result) == 5
    obs, reward, terminated, truncated, info = result
    assert isinstance(obs, np.ndarray) and obs.dtype == env.observation_space.dtype and obs in env.observation_space
    assert isinstance(reward, float) and np.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict)
    assert {"delta_e_j", "tank_level_j", "energy_spent_j", "tank_depleted", "q", "tau", "metrics"} <= info.keys()


def test_step_is_deterministic_for_a_seed_and_leaves_np_random_alone(env):
    # check_step_determinism, and (stricter: etank's randomness is its own stream) np_random untouched by step
    env.action_space.seed(123)
    action = env.action_space.sample()
    env.reset(seed=123)
    rng = rng_state(env)
    first = env.step(action)
    assert rng_state(env) == rng, "step must not draw from np_random"
    env.reset(seed=123)
    again = env.step(action)
    assert rng_state(env) == rng
    for a, b, what in zip(first, again, ("obs", "reward", "terminated", "truncated", "info")):
        assert same_data(a, b), what
    assert first[3] is False, "an episode must not be truncated after one step"


def test_metadata_declares_rgb_array_at_the_agents_rate(env):
    assert env.metadata["render_modes"] == ["rgb_array"]
    assert all(isinstance(mode, str) for mode in env.metadata["render_modes"])
    fps = env.metadata["render_fps"]
    assert isinstance(fps, float) and fps == pytest.approx(1.0 / env.control_dt_s) and fps > 0
    assert env.render_mode is None


@pytest.mark.parametrize("task", TASKS)
def test_rgb_array_frames_are_height_by_width_by_3_uint8(task):
    env = etank.make(task, render_mode="rgb_array", render_size=SMALL_FRAME, tank_mode="inference",
                     initial_energy_j=1.0)
    assert env.render_mode == "rgb_array" and env.render_mode in env.metadata["render_modes"]
    env.reset(seed=0)
    frame = env.render()
    assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8
    assert frame.shape == (SMALL_FRAME[1], SMALL_FRAME[0], 3)
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 10, "a frame of the scene, not a blank"
    kept = frame.copy()
    for _ in range(25):
        env.step(np.ones(env.action_size))
    moved = env.render()
    assert np.array_equal(frame, kept), "a frame is a copy that later frames leave alone"
    assert not np.array_equal(moved, frame), "the frame follows the state"
    env.close()


def test_render_without_a_mode_warns_and_returns_none(env):
    env.reset(seed=0)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert env.render() is None
    assert any("render_mode" in str(w.message) for w in caught)


def test_close_twice_is_allowed_and_a_closed_environment_refuses_to_step(env):
    env.reset(seed=0)
    env.close()
    env.close()
    with pytest.raises(ValueError, match="closed"):
        env.step(np.zeros(env.action_size))
    with pytest.raises(ValueError, match="closed"):
        env.reset()
