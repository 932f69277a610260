"""The batch environment: gymnasium's own checker on one vehicle, the vector env's autoreset,
envs independent of the batch they are in, determinism in the seed, and the error paths."""

from __future__ import annotations

import numpy as np
import pytest

import kirchhoff as k

gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

from kirchhoff.gym import Env, VectorEnv, observation_scales  # noqa: E402


IDS = ["kirchhoff/BlueROV2-v0", "kirchhoff/BlueROV2Realistic-v0"]


@pytest.mark.parametrize("config, action", [(None, "wrench"), ({"scenario": "bluerov2-realistic"}, "thrusts")])
def test_gymnasium_checker(config, action) -> None:  # type: ignore[no-untyped-def]
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(Env(config, action), skip_render_check=True)
    assert not caught, [str(w.message) for w in caught]


@pytest.mark.parametrize("name", IDS)
def test_registered_ids_make_checked_bounded_normalised_envs(name: str) -> None:
    import warnings

    env = gymnasium.make(name)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped, skip_render_check=True)
    assert not caught, [str(w.message) for w in caught]
    assert np.all(env.action_space.low == -1.0) and np.all(env.action_space.high == 1.0)
    assert np.all(np.isfinite(env.observation_space.low)) and np.all(np.isfinite(env.observation_space.high))
    obs, info = env.reset(seed=4)
    # the observation is the raw error over the documented scales
    scales = observation_scales(env.unwrapped.spec.kwargs["config"])
    assert np.allclose(obs, np.clip(info["error"] / scales, -10, 10))
    vec = gymnasium.make_vec(name, num_envs=4, vectorization_mode="vector_entry_point")
    o, _ = vec.reset(seed=0)
    assert o.shape == (4, 12) and vec.single_action_space == env.action_space


@pytest.mark.parametrize("name", IDS)
def test_the_papers_law_earns_more_than_a_random_policy(name: str) -> None:
    """A training smoke test: 1000 steps of a random policy and of the paper's law (the
    tracker's wrench as a normalised action); the law's return is higher."""
    returns = {}
    for policy in ("random", "law"):
        env = gymnasium.make(name)
        env.reset(seed=1)
        rng = np.random.default_rng(0)
        total = 0.0
        for _ in range(1000):
            a = env.unwrapped.tracker_action() if policy == "law" else rng.uniform(-1, 1, env.action_space.shape)
            _, r, terminated, truncated, _ = env.step(a)
            total += float(r)
            if terminated or truncated:
                env.reset()
        returns[policy] = total
    assert returns["law"] > returns["random"], returns


def test_vector_env_steps_and_autoresets() -> None:
    env = VectorEnv(8, config={"integrator": {"horizon": 0.05}}, dt=0.01)
    obs, _ = env.reset(seed=3)
    assert obs.shape == (8, 12) and env.action_space.shape == (8, 6)
    for step in range(5):
        obs, reward, terminated, truncated, _ = env.step(np.zeros((8, 6)))
        assert not terminated.any()
        assert truncated.all() == (step == 4)
    # the next step starts the next episode: reward 0, new initial errors
    obs2, reward, terminated, truncated, _ = env.step(np.zeros((8, 6)))
    assert np.all(reward == 0.0) and not truncated.any()
    first, _ = env.reset(seed=3)
    assert not np.array_equal(obs2, first)


def test_envs_are_independent_of_their_batch_and_deterministic() -> None:
    a, b = k.BatchEnv(100, seed=9), k.BatchEnv(300, seed=9)
    oa, ob = a.reset(), b.reset()
    assert np.array_equal(oa, ob[:100])
    for _ in range(20):
        wa, wb = a.tracker_wrench(), b.tracker_wrench()
        ra, rb = a.step(wa), b.step(wb)
        assert np.array_equal(ra[0], rb[0][:100]) and np.array_equal(ra[1], rb[1][:100])
    # the paper's law as the policy: L_E falls on the ideal plant (sampled at 1 kHz; at 100 Hz
    # its stiffness about the inertial origin needs the re-anchoring of bluerov2-realistic)
    c = k.BatchEnv(16, seed=2, dt=1e-3)
    l0 = -c.step(np.zeros((16, 6)))[1]
    for _ in range(300):
        _, r, term, _ = c.step(c.tracker_wrench())
        assert not term.any()
    assert np.all(-r < l0)


def test_env_errors() -> None:
    with pytest.raises(ValueError, match="action"):
        k.BatchEnv(2, action="torque")
    with pytest.raises(ValueError, match="dt"):
        k.BatchEnv(2, dt=0.0)
    with pytest.raises(ValueError, match=r"SE\(3\) vehicle"):
        k.BatchEnv(2, '{"scenario": "cybership2-figure-eight"}')
    env = k.BatchEnv(2)
    with pytest.raises(ValueError, match=r"actions: expected shape \(2, 6\)"):
        env.step(np.zeros((3, 6)))
    with pytest.raises(ValueError, match=r"actions\[1\]: is not finite"):
        env.step(np.array([np.zeros(6), np.full(6, np.nan)]))
