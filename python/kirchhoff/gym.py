"""Gymnasium environments over :class:`kirchhoff.BatchEnv` (needs ``gymnasium``).

* :class:`VectorEnv`: ``num_envs`` vehicles stepped at once in Rust, a
  ``gymnasium.vector.VectorEnv`` with ``NEXT_STEP`` autoreset;
* :class:`Env`: one vehicle, a ``gymnasium.Env``.

Observation: the equivariant error ``(log Q_E, P_E)`` (12 numbers, rotation first), divided by
:data:`OBSERVATION_SCALES` of the scenario (π rad for the rotation, 1 m for the position, the
vehicle's momentum at 1 rad/s and 1 m/s for ``P_E``) and clipped to ``[-10, 10]``; the raw
error is ``info["error"]``. Action: in ``[-1, 1]``, mapped linearly to the body wrench
``(τ, f)`` (6) within what the thrusters can give, or to the eight thrusts (N) within their
bounds. Reward: ``−L_E`` of the paper's tracker at the new state. An episode ends (terminated)
when ``L_E`` exceeds ``divergence`` times its initial value, and is truncated at the scenario's
horizon.

Registered ids (``gymnasium.make`` and ``gymnasium.make_vec`` after ``import kirchhoff``):
``kirchhoff/BlueROV2-v0`` (the paper's ideal vehicle on the helix, wrench actions) and
``kirchhoff/BlueROV2Realistic-v0`` (``bluerov2-realistic``: damping, current and the eight
thrusters, thrust actions). The planar vessel has no environment: the batch flies SE(3).
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from kirchhoff._kirchhoff import Allocator, BatchEnv, SE3Tracker

__all__ = ["VectorEnv", "Env", "observation_scales", "CLIP"]

# the scaled observation's bound
CLIP = 10.0


def observation_scales(config: dict[str, Any] | None = None) -> np.ndarray:
    """What each observation is divided by: π rad for ``log R_E``, 1 m for the position part,
    and for ``P_E`` the diagonal of the vehicle's inertia (its momentum at 1 rad/s and 1 m/s)."""
    inertia = SE3Tracker.from_scenario(config).inertia.matrix()
    return np.concatenate([np.full(3, np.pi), np.ones(3), np.diag(inertia)])


class _Scaled:
    """The map between the normalised spaces and the batch's physical ones."""

    def __init__(self, batch: BatchEnv, config: dict[str, Any] | None, action: str) -> None:
        self.lo, self.hi = batch.action_bounds()
        # the paper's law through the thrusters, for thrust actions
        self.allocator = Allocator(config) if action == "thrusts" else None
        self.scales = observation_scales(config)
        n = len(self.lo)
        self.action_space = spaces.Box(-1.0, 1.0, shape=(n,), dtype=np.float64)
        self.observation_space = spaces.Box(-CLIP, CLIP, shape=(12,), dtype=np.float64)

    def action(self, a: Any) -> np.ndarray:
        x = np.clip(np.asarray(a, dtype=np.float64), -1.0, 1.0)
        out: np.ndarray = self.lo + 0.5 * (x + 1.0) * (self.hi - self.lo)
        return out

    def policy(self, wrench: np.ndarray) -> np.ndarray:
        """The tracker's wrench as a normalised action: the wrench, or the thrusts the
        allocator gives for it, within the bounds."""
        physical = wrench if self.allocator is None else self.allocator.allocate(wrench)[0]
        out: np.ndarray = np.clip(2.0 * (physical - self.lo) / (self.hi - self.lo) - 1.0, -1.0, 1.0)
        return out

    def observation(self, raw: np.ndarray) -> np.ndarray:
        out: np.ndarray = np.clip(raw / self.scales, -CLIP, CLIP)
        return out


class VectorEnv(gymnasium.vector.VectorEnv):
    """``num_envs`` vehicles of a scenario (a dict in the CLI's schema; ``bluerov2-helix`` by
    default, ``{"scenario": "bluerov2-realistic"}`` for the damped vehicle in a current with
    its thrusters), stepped together in Rust. Keywords go to :class:`kirchhoff.BatchEnv`."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int, config: dict[str, Any] | None = None, action: str = "wrench", **kwargs: Any) -> None:
        self.batch = BatchEnv(num_envs, config, action, autoreset=True, **kwargs)
        self.scaled = _Scaled(self.batch, config, action)
        self.num_envs = num_envs
        self.single_observation_space = self.scaled.observation_space
        self.single_action_space = self.scaled.action_space
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        raw = self.batch.reset(seed=seed)
        return self.scaled.observation(raw), {"error": raw}

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        raw, reward, terminated, truncated = self.batch.step(self.scaled.action(actions))
        return self.scaled.observation(raw), reward, terminated, truncated, {"error": raw}

    def tracker_action(self) -> np.ndarray:
        """The paper's law as a normalised action (through the allocator for thrusts)."""
        return self.scaled.policy(self.batch.tracker_wrench())


class Env(gymnasium.Env):
    """One vehicle: the same dynamics as one env of :class:`VectorEnv`."""

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(self, config: dict[str, Any] | None = None, action: str = "wrench", **kwargs: Any) -> None:
        self.batch = BatchEnv(1, config, action, autoreset=False, **kwargs)
        self.scaled = _Scaled(self.batch, config, action)
        self.observation_space = self.scaled.observation_space
        self.action_space = self.scaled.action_space

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        raw = self.batch.reset(seed=seed)[0]
        return self.scaled.observation(raw), {"error": raw}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        raw, reward, terminated, truncated = self.batch.step(self.scaled.action(action)[None, :])
        return self.scaled.observation(raw[0]), float(reward[0]), bool(terminated[0]), bool(truncated[0]), {"error": raw[0]}

    def tracker_action(self) -> np.ndarray:
        """The paper's law as a normalised action (through the allocator for thrusts)."""
        out: np.ndarray = self.scaled.policy(self.batch.tracker_wrench())[0]
        return out


IDS: dict[str, dict[str, Any]] = {
    "kirchhoff/BlueROV2-v0": {"config": None, "action": "wrench"},
    "kirchhoff/BlueROV2Realistic-v0": {"config": {"scenario": "bluerov2-realistic"}, "action": "thrusts"},
}


def register() -> None:
    """Registers :data:`IDS` with gymnasium (``import kirchhoff`` does, where gymnasium is
    installed)."""
    for name, kwargs in IDS.items():
        if name not in gymnasium.registry:
            gymnasium.register(
                id=name,
                entry_point="kirchhoff.gym:Env",
                vector_entry_point="kirchhoff.gym:VectorEnv",
                kwargs=dict(kwargs),
            )
