"""Kirchhoff: geometric tracking control on Lie groups, from Python.

Conventions, the same as the Rust crates':

* tangent coordinates are rotation first: ``u = (ω, v)`` for SE(3), ``(ω, v₁, v₂)`` for SE(2);
  momenta and wrenches likewise, ``P = (π, p)``, ``W = (τ, f)``;
* quaternions are ``[x, y, z, w]`` (scalar last, as scipy);
* perturbations are on the right: ``X ⊕ u = X exp(u)``, ``exp(u + δ) ≈ exp(u) exp(J_r(u) δ)``;
* ``Ad*_X = Ad_Xᵀ``, ``ad*_u = ad_uᵀ``, so ``⟨Ad*_X P, u⟩ = ⟨P, Ad_X u⟩``;
* every group type is one element or a batch over leading axes, broadcast as numpy broadcasts;
  the loops run in Rust with the GIL released, on every core for large batches
  (``RAYON_NUM_THREADS`` sets how many).

Bad input raises ``ValueError`` naming the argument, the index of the first bad element and the
rule it breaks; no function returns a NaN for finite input.
"""

from __future__ import annotations

# the modules the package uses are bound under private names, so that the namespace (and
# `dir(kirchhoff)`) holds only the API of `__all__`
import abc as _abc
import json as _json_module
from dataclasses import dataclass as _dataclass
import typing as _typing

if _typing.TYPE_CHECKING:
    from typing import Any

import numpy as _np

from kirchhoff import generated
from kirchhoff._kirchhoff import (
    SE2,
    SE3,
    SO2,
    SO3,
    Allocator,
    BatchEnv,
    Inertia,
    SE2Cotangent,
    SE2Gains,
    SE2Tracker,
    SE3Cotangent,
    SE3Gains,
    SE3Tracker,
    SO2Cotangent,
    SO3Cotangent,
    SO3Gains,
    SO3Tracker,
    __version__,
)
from kirchhoff import _kirchhoff as _k
from kirchhoff import _scipy_api
from kirchhoff._scipy_api import Interpolator

_scipy_api._install()


class LieGroup(_abc.ABC):
    """What every group type is: ``isinstance(x, kirchhoff.LieGroup)`` holds for ``SO2``,
    ``SE2``, ``SO3``, ``SE3`` and their cotangent groups (registered here; the compiled types
    share no base class)."""


class MatrixLieGroup(LieGroup):
    """The groups that act on points and have a matrix: ``SO2``, ``SE2``, ``SO3``, ``SE3``."""


for _group in (SO2, SE2, SO3, SE3):
    MatrixLieGroup.register(_group)
for _cotangent in (SO2Cotangent, SE2Cotangent, SO3Cotangent, SE3Cotangent):
    LieGroup.register(_cotangent)

try:  # the gymnasium ids, where gymnasium is installed
    import gymnasium as _gymnasium  # noqa: F401
except ImportError:
    pass
else:
    from kirchhoff import gym as _gym

    _gym.register()

__all__ = [
    "SO2",
    "SE2",
    "SO3",
    "SE3",
    "SO2Cotangent",
    "SE2Cotangent",
    "SO3Cotangent",
    "SE3Cotangent",
    "Inertia",
    "SE3Gains",
    "SO3Gains",
    "SE2Gains",
    "SE3Tracker",
    "SO3Tracker",
    "SE2Tracker",
    "Allocator",
    "BatchEnv",
    "Desired",
    "Interpolator",
    "LieGroup",
    "MatrixLieGroup",
    "Run",
    "SimulationStopped",
    "scenarios",
    "default_config",
    "simulate",
    "sweep",
    "helix",
    "figure_eight",
    "tracker",
    "generated",
    "__version__",
]


def __dir__() -> list[str]:
    """The API: ``dir(kirchhoff)`` lists ``__all__`` (PEP 562)."""
    return sorted(__all__)


def _non_finite(value: Any, at: str) -> str | None:
    """The path of the first NaN or infinity in a config, or None."""
    if isinstance(value, float) and not _np.isfinite(value):
        return f"{at} = {value}"
    if isinstance(value, dict):
        for k, v in value.items():
            found = _non_finite(v, f"{at}[{k!r}]")
            if found:
                return found
    if isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            found = _non_finite(v, f"{at}[{i}]")
            if found:
                return found
    return None


def _json(config: dict[str, Any] | None, what: str = "config") -> str | None:
    """A config dict as JSON: ``None`` stays ``None``; anything but a dict is a ``TypeError``
    (a list would be read as the fields in order), a NaN or an infinity a ``ValueError`` naming
    its key."""
    if config is None:
        return None
    if not isinstance(config, dict):
        raise TypeError(f"{what}: expected a dict of its fields, got {type(config).__name__} {config!r:.80}")
    found = _non_finite(config, what)
    if found:
        raise ValueError(f"{found}: not a finite number (JSON and the schema take finite numbers only)")
    return _json_module.dumps(config, allow_nan=False)


def scenarios() -> list[tuple[str, str]]:
    """The scenarios' names and the groups their vehicles move on."""
    return list(_k.scenarios())


def default_config(name: str = "bluerov2-helix") -> dict[str, Any]:
    """A scenario's every parameter as a dict, in the schema of the CLI's TOML files
    (``kirchhoff default-config NAME``), with ``"scenario": name``. Change any value and pass
    it to :func:`simulate`; keys left out keep their defaults."""
    out: dict[str, Any] = _json_module.loads(_k.default_config_json(name))
    return out


@_dataclass(frozen=True)
class Run:
    """A simulated run: ``columns`` are those of the CLI's ``trajectory.csv`` (one numpy
    array per column, bit for bit the numbers the CLI writes), ``manifest`` what it writes as
    ``manifest.json`` (every parameter, the status), ``summary`` the numbers its summary
    prints."""

    columns: dict[str, _np.ndarray]
    manifest: dict[str, Any]
    summary: dict[str, Any]

    @property
    def complete(self) -> bool:
        """Whether the run reached its horizon."""
        return self.summary["stopped"] is None


class SimulationStopped(RuntimeError):
    """A run stopped before its horizon (diverged, not finite, or the integrator gave up).
    ``run`` holds what it computed up to then, marked incomplete in its manifest, as the CLI's
    exit 1 keeps its output."""

    def __init__(self, message: str, run: Run) -> None:
        super().__init__(message)
        self.run = run


def simulate(config: dict[str, Any] | None = None, *, max_steps: float = 1e10) -> Run:
    """Runs a scenario: a dict in the CLI's schema (``default_config(name)``, or only the keys
    to change, with ``"scenario"`` naming the base; by default the paper's ``bluerov2-helix``).

    Raises ``ValueError`` for an invalid configuration or a run of more than ``max_steps``
    fixed steps, ``MemoryError`` for one whose rows cannot fit (nothing run), ``KeyboardInterrupt``
    on Ctrl-C, and :class:`SimulationStopped`, carrying the partial run, when the run stops
    early."""
    columns, manifest, summary, stopped = _k.simulate_json(_json(config), max_steps)
    run = Run(columns=dict(columns), manifest=_json_module.loads(manifest), summary=_json_module.loads(summary))
    if stopped is not None:
        raise SimulationStopped(f"the simulation stopped: {stopped}", run)
    return run


def sweep(spec: dict[str, Any] | None = None) -> dict[str, Any]:
    """Runs a sweep (a dict in the schema of a sweep file; by default 100 attitude errors up
    to π on the paper's scenario), on every core, and returns the table of the CLI's
    ``sweep.csv`` as columns: numbers as float arrays (absent values, such as the settling time
    of a run that did not converge, as NaN), ``converged`` and ``certified`` (``L0 < c_star`` with the
    certificate's hypotheses holding) as bools, ``hypotheses`` (``"hold"``,
    ``"unbounded_lever_arm"`` or ``"outside_theorem"``) and ``failure`` as strings (empty when the
    run did not fail). Ctrl-C stops it (``KeyboardInterrupt``); a sweep whose rows cannot fit
    is a ``MemoryError`` before it starts."""
    text = _json({} if spec is None else spec, "spec")
    assert text is not None
    return dict(_k.sweep_json(text))


@_dataclass(frozen=True)
class Desired:
    """A reference sampled at times: pose ``Q_d``, body twist ``U_d``, momentum ``P_d`` and
    feed-forward wrench ``W_d = Ṗ_d − ad*_{U_d} P_d`` (arrays ``(..., N)``)."""

    pose: Any
    U_d: _np.ndarray
    P_d: _np.ndarray
    W_d: _np.ndarray


def _taking_desired(name: str, arity: int) -> None:
    """Lets the trackers' ``name`` take a :class:`Desired` in place of its ``q_d, p_d[, w_d]``."""
    for cls in (SE3Tracker, SO3Tracker, SE2Tracker):
        plain = getattr(cls, name)

        def method(self: Any, state: Any, q_d: Any, *rest: Any, _plain: Any = plain) -> Any:
            if isinstance(q_d, Desired):
                if rest:
                    raise TypeError(f"{name}: a Desired carries P_d and W_d; pass nothing after it")
                return _plain(self, state, *(q_d.pose, q_d.P_d, q_d.W_d)[:arity])
            return _plain(self, state, q_d, *rest)

        method.__doc__ = plain.__doc__
        setattr(cls, name, method)


def helix(t: Any, config: dict[str, Any] | None = None) -> Desired:
    """The paper's helix (or a helix scenario's, given as a dict) at the times ``t`` (any
    shape)."""
    q, u, p, w = _k.helix(_np.asarray(t, dtype=_np.float64), _json(config))
    return Desired(q, u, p, w)


def figure_eight(t: Any, config: dict[str, Any] | None = None) -> Desired:
    """``cybership2-figure-eight``'s reference (or a planar scenario's) at the times ``t``."""
    q, u, p, w = _k.figure_eight(_np.asarray(t, dtype=_np.float64), _json(config))
    return Desired(q, u, p, w)


_taking_desired("wrench", 3)
_taking_desired("lyapunov", 2)
_taking_desired("dissipation", 2)


def tracker(config: dict[str, Any] | None = None) -> SE3Tracker:
    """The SE(3) tracker of a scenario: the paper's (``bluerov2-helix``) by default."""
    return SE3Tracker.from_scenario(_json(config))

# the `from __future__` import binds its feature as a name; the API does not include it
del annotations
