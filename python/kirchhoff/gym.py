"""Gymnasium environments over :class:`kirchhoff.BatchEnv` (needs ``gymnasium``).

* :class:`VectorEnv`: ``num_envs`` vehicles stepped at once in Rust, a
  ``gymnasium.vector.VectorEnv`` with ``NEXT_STEP`` autoreset;
* :class:`Env`: one vehicle, a ``gymnasium.Env``.

Observation: the equivariant error ``(log Q_E, P_E)`` (12 numbers, rotation first). Action: the
body wrench ``(τ, f)`` (6) or the eight thrusts (N, clipped to the thrusters' bounds). Reward:
``−L_E`` of the paper's tracker at the new state. An episode ends (terminated) when ``L_E``
exceeds ``divergence`` times its initial value, and is truncated at the scenario's horizon.
"""

from __future__ import annotations

import json
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from kirchhoff._kirchhoff import BatchEnv

__all__ = ["VectorEnv", "Env"]


def _spaces(env: BatchEnv) -> tuple[spaces.Box, spaces.Box]:
    lo, hi = env.action_bounds()
    action = spaces.Box(lo, hi, dtype=np.float64)
    observation = spaces.Box(-np.inf, np.inf, shape=(12,), dtype=np.float64)
    return observation, action


class VectorEnv(gymnasium.vector.VectorEnv):
    """``num_envs`` vehicles of a scenario (a dict in the CLI's schema; ``bluerov2-helix`` by
    default, ``{"scenario": "bluerov2-realistic"}`` for the damped vehicle in a current with
    its thrusters), stepped together in Rust. Keywords go to :class:`kirchhoff.BatchEnv`."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int, config: dict[str, Any] | None = None, action: str = "wrench", **kwargs: Any) -> None:
        cfg = None if config is None else json.dumps(config)
        self.batch = BatchEnv(num_envs, cfg, action, autoreset=True, **kwargs)
        self.num_envs = num_envs
        self.single_observation_space, self.single_action_space = _spaces(self.batch)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        return self.batch.reset(seed=seed), {}

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        obs, reward, terminated, truncated = self.batch.step(np.asarray(actions, dtype=np.float64))
        return obs, reward, terminated, truncated, {}


class Env(gymnasium.Env):
    """One vehicle: the same dynamics as one env of :class:`VectorEnv`."""

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(self, config: dict[str, Any] | None = None, action: str = "wrench", **kwargs: Any) -> None:
        cfg = None if config is None else json.dumps(config)
        self.batch = BatchEnv(1, cfg, action, autoreset=False, **kwargs)
        self.observation_space, self.action_space = _spaces(self.batch)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        return self.batch.reset(seed=seed)[0], {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated = self.batch.step(np.asarray(action, dtype=np.float64)[None, :])
        return obs[0], float(reward[0]), bool(terminated[0]), bool(truncated[0]), {}
