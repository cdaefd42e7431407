"""etank.make: environments by name with Gymnasium's reset/step contract, tank modes, and bad arguments."""
import math

import numpy as np
import pytest

import etank


def test_known_names_and_modes():
    assert {"pendulum", "door"} <= set(etank.env_names())
    assert etank.tank_modes() == ["off", "inference", "extended_termination", "extended_state"]


def test_reset_and_step_follow_gymnasium():
    env = etank.make("pendulum", max_episode_steps=3)
    assert env.max_episode_steps == 3 and etank.make("pendulum").max_episode_steps == 500
    obs, info = env.reset(seed=0)
    assert isinstance(obs, np.ndarray) and obs.shape == (env.observation_size,) == (3,)
    assert obs.dtype == np.float64 and info["energy_spent_j"] == 0.0
    for step in range(3):
        obs, reward, terminated, truncated, info = env.step(np.array([0.5]))
        assert obs.shape == (3,) and isinstance(reward, float)
        assert terminated is False and truncated is (step == 2)
    assert info["q"].shape == (1,) and info["tau"].shape == (1,) and "position_error" in info["metrics"]
    assert info["energy_spent_j"] > 0.0  # a torque along the motion spent energy


def test_same_seed_same_episode_other_seed_other_start():
    env = etank.make("pendulum")
    first, _ = env.reset(seed=7)
    again, _ = env.reset(seed=7)
    other, _ = env.reset(seed=8)
    assert np.array_equal(first, again) and not np.array_equal(first, other)


def test_returned_arrays_are_copies_not_views_of_the_next_step():
    env = etank.make("pendulum")
    obs, _ = env.reset(seed=1)
    kept = obs.copy()
    env.step([1.0])
    assert np.array_equal(obs, kept)


def test_inference_mode_gates_after_depletion_and_extended_modes_change_the_contract():
    env = etank.make("pendulum", tank_mode="inference", initial_energy_j=0.05)
    env.reset(seed=0)
    infos = [env.step([1.0])[4] for _ in range(100)]
    depleted = [i for i in infos if i["tank_depleted"]]
    assert depleted, "a 0.05 J tank must run empty under full torque"
    assert all(np.all(i["tau"] == 0.0) for i in depleted[1:])  # after the depleting step: no torque
    assert max(i["energy_spent_j"] for i in infos) == infos[-1]["energy_spent_j"]

    state = etank.make("pendulum", tank_mode="extended_state", initial_energy_j=2.0)
    obs, _ = state.reset(seed=0)
    assert obs.shape == (4,) and obs[3] == 1.0  # e_k / e0 appended

    ending = etank.make("pendulum", tank_mode="extended_termination", initial_energy_j=0.05)
    ending.reset(seed=0)
    terminated = False
    for _ in range(100):
        _, _, terminated, _, _ = ending.step([1.0])
        if terminated:
            break
    assert terminated


@pytest.mark.parametrize("kwargs, message", [
    ({"name": "cartpole"}, "pendulum"),  # the known names are listed
    ({"tank_mode": "sometimes"}, "sometimes"),
    ({"initial_energy_j": -1.0}, "initial_energy_j"),
    ({"rule": "bogus"}, "bogus"),
    ({"max_episode_steps": 0}, "0"),
    ({"max_episode_steps": 2.5}, "max_episode_steps"),
    ({"force": "nobody:1,2"}, "nobody"),
    ({"passivity_tolerance_j": -1.0}, "passivity_tolerance_j"),
    ({"passivity_tolerance_j": math.nan}, "passivity_tolerance_j"),
    ({"model_file": "no_such_model.xml"}, "no_such_model.xml"),
    ({"tank": {"initial_energy_j": 1.0}}, "unknown keyword 'tank'"),  # the tank's keywords are make's own
    ({"tank_mode": 3}, "tank_mode: expected a string"),
    ({"initial_energy_j": "2"}, "initial_energy_j: expected a number"),
    ({"max_episode_steps": True}, "max_episode_steps"),
    ({"render_mode": "human"}, "render_mode 'human'"),
    ({"render_mode": "rgb_array", "render_size": (0, 48)}, "render_size"),
    ({"render_mode": "rgb_array", "render_size": "64x48"}, "render_size"),
    ({"render_overlay": "yes"}, "render_overlay"),
    ({"name": "door", "tank_ports": [5]}, "each port is"),
    ({"name": "door", "tank_ports": ["arm:7"]}, "each port is"),
])
def test_bad_arguments_raise_a_one_line_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message) as error:
        etank.make(**kwargs)
    assert "\n" not in str(error.value)


@pytest.mark.parametrize("kwargs, message", [
    ({"camera": "nowhere"}, "nowhere"),
    ({"render_size": (100000, 100)}, "100000"),
])
def test_the_first_frame_refuses_what_the_renderer_cannot_draw_and_a_good_one_follows(kwargs, message):
    env = etank.make("pendulum", render_mode="rgb_array", **kwargs)  # no OpenGL until a frame is asked for
    env.reset(seed=0)
    with pytest.raises(ValueError, match=message) as error:
        env.render()
    assert "\n" not in str(error.value)
    assert etank.make("pendulum", render_mode="rgb_array", render_size=(32, 24)).render().shape == (24, 32, 3)


@pytest.mark.parametrize("action", [[0.1, 0.2], [], np.zeros((1, 1)), "a", None, [math.nan], [math.inf]])
def test_bad_actions_raise_a_one_line_value_error_and_the_env_goes_on(action):
    env = etank.make("pendulum")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action") as error:
        env.step(action)
    assert "\n" not in str(error.value)
    obs, *_ = env.step(np.array([0.0], dtype=np.float32))
    assert np.all(np.isfinite(obs))


@pytest.mark.parametrize("seed", [-1, 2**64, 1.5, "0", True, np.float64(1.0)])
def test_bad_seeds_raise_value_error_and_leave_the_random_streams_alone(seed):
    env = etank.make("pendulum")
    env.reset(seed=4)
    before = env.np_random.bit_generator.state
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=seed)
    assert env.np_random.bit_generator.state == before


def test_numpy_integer_seeds_are_seeds():
    env = etank.make("pendulum")
    assert np.array_equal(env.reset(seed=np.uint64(2**64 - 1))[0], env.reset(seed=2**64 - 1)[0])


def test_reset_without_seed_continues_the_stream_and_largest_seed_is_accepted():
    env = etank.make("pendulum")
    env.reset(seed=2**64 - 1)
    a, _ = env.reset()
    b, _ = env.reset()
    assert not np.array_equal(a, b)

