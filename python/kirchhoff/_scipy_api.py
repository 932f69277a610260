"""The names a user of ``scipy.spatial.transform.Rotation`` or jaxlie reaches for, on the
compiled group types: Euler angles, random rotations, ``inv``, ``magnitude``, ``mean``,
``approx_equal``, ``concatenate``, interpolation. Each is written once here over the types'
own operations (``exp``, ``log``, ``compose``, quaternions), with scipy's semantics where scipy
has the method, and attached to the types when the package is imported."""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from . import _kirchhoff as _k

_AXIS = {"x": 0, "y": 1, "z": 2}


def _sequence(seq: str) -> tuple[list[int], bool]:
    """The axes of an Euler sequence and whether it is intrinsic (upper case), as scipy reads
    it: one to three of ``xyz``, all lower case (extrinsic) or all upper case (intrinsic), no
    axis twice in a row."""
    if not isinstance(seq, str) or not 1 <= len(seq) <= 3:
        raise ValueError(f"seq: expected 1 to 3 axes from 'xyz' or 'XYZ', got {seq!r}")
    intrinsic = seq.isupper()
    if not (intrinsic or seq.islower()) or any(c.lower() not in _AXIS for c in seq):
        raise ValueError(f"seq: the axes are all from 'xyz' (extrinsic) or all from 'XYZ' (intrinsic), got {seq!r}")
    if any(a == b for a, b in zip(seq, seq[1:])):
        raise ValueError(f"seq: an axis may not follow itself, got {seq!r}")
    return [_AXIS[c.lower()] for c in seq], intrinsic


def from_euler(seq: str, angles: Any, degrees: bool = False) -> Any:
    """Rotations from Euler angles, as ``scipy``'s ``Rotation.from_euler``: ``seq`` of one to
    three axes, lower case for rotations about the fixed frame's axes (extrinsic), upper case
    for the body's (intrinsic; ``"ZYX"`` is yaw, pitch, roll, Fossen's order); ``angles`` of
    shape ``(..., len(seq))`` (or ``(...)`` for one axis), in radians unless ``degrees``.

    Returns
    -------
    SO3
        One rotation or a batch of the angles' leading shape.

    Raises
    ------
    ValueError
        For a malformed sequence, angles of the wrong shape, or angles that are not finite.
    """
    axes, intrinsic = _sequence(seq)
    a = np.asarray(angles, dtype=np.float64)
    if len(axes) == 1 and (a.ndim == 0 or a.shape[-1] != 1):
        a = a[..., None]
    if a.ndim == 0 or a.shape[-1] != len(axes):
        raise ValueError(f"angles: expected shape (..., {len(axes)}) for {seq!r}, got {a.shape}")
    if degrees:
        a = np.deg2rad(a)
    # one or two axes: padded to three with a zero angle about an axis that differs from the
    # last (kirchhoff_lie's EulerSequence has three)
    while len(axes) < 3:
        axes.append(3 - axes[-1] - axes[-2] if len(axes) == 2 else (axes[-1] + 1) % 3)
        a = np.concatenate([a, np.zeros(a.shape[:-1] + (1,))], axis=-1)
    return _k.SO3._from_euler(axes, intrinsic, a)


def as_euler(self: Any, seq: str, degrees: bool = False) -> np.ndarray:
    """Euler angles of the rotations, as ``scipy``'s ``Rotation.as_euler``: a three-axis
    ``seq`` (see :func:`from_euler`), angles in ``[-π, π]`` but the second, which is in
    ``[-π/2, π/2]`` (distinct axes) or ``[0, π]`` (first axis repeated). At gimbal lock the
    third angle is set to zero, with a ``UserWarning``, as scipy does.

    Returns
    -------
    numpy.ndarray
        Shape ``(..., 3)``, in radians unless ``degrees``.
    """
    axes, intrinsic = _sequence(seq)
    if len(axes) != 3:
        raise ValueError(f"seq: as_euler takes three axes, got {seq!r}")
    # kirchhoff_lie::SO3::to_euler: Bernardes and Viollet's quaternion form, every angle
    # from an atan2; the flag says whether any element is at gimbal lock
    out, locked = self._as_euler(axes, intrinsic)
    if locked:
        warnings.warn(
            "Gimbal lock detected. Setting third angle to zero since it is not possible to "
            "uniquely determine all angles.",
            UserWarning,
            stacklevel=2,
        )
    angles: np.ndarray = np.rad2deg(out) if degrees else out
    return angles


def random(num: int | None = None, rng: Any = None) -> Any:
    """Rotations drawn uniformly (Haar measure), as scipy's ``Rotation.random``: one, or
    ``num``; ``rng`` a ``numpy.random.Generator`` or a seed."""
    g = np.random.default_rng(rng)
    q = g.normal(size=(4,) if num is None else (num, 4))
    return _from_quat(q)


def magnitude(self: Any) -> np.ndarray:
    """The rotation angle in ``[0, π]``, as scipy's ``Rotation.magnitude``."""
    v = self.log()
    out: np.ndarray = np.linalg.norm(v, axis=-1)
    return out


def approx_equal(self: Any, other: Any, atol: float | None = None, degrees: bool = False) -> Any:
    """Whether ``other ⊗ self⁻¹`` rotates by at most ``atol`` (default ``1e-8`` rad), as
    scipy's ``Rotation.approx_equal``."""
    tol = 1e-8 if atol is None else (np.deg2rad(atol) if degrees else atol)
    return magnitude(other @ self.inverse()) <= tol


def mean(self: Any, weights: Any = None) -> Any:
    """The rotation that minimises the weighted sum of squared chordal distances ``‖R − Rᵢ‖²``
    (the eigenvector of ``Σ wᵢ qᵢ qᵢᵀ`` of the largest eigenvalue), as scipy's
    ``Rotation.mean``."""
    q = _as_quat(self).reshape(-1, 4)
    w = np.ones(len(q)) if weights is None else np.asarray(weights, dtype=np.float64).reshape(-1)
    if w.shape != (len(q),):
        raise ValueError(f"weights: expected {len(q)} weights, got {w.shape}")
    if not np.all(np.isfinite(w)) or np.any(w < 0) or not np.any(w > 0):
        raise ValueError("weights: expected finite non-negative weights, not all zero")
    k = (q * w[:, None]).T @ q
    _, vectors = np.linalg.eigh(k)
    return _from_quat(vectors[:, -1])


def concatenate(cls: Any, elements: Any) -> Any:
    """One batch of the elements of several (single elements or batches of one axis)."""
    arrays = [np.asarray(e.as_array()).reshape(-1, cls.PARAMS) for e in elements]
    if not arrays:
        raise ValueError("concatenate: nothing to concatenate")
    return cls.from_array(np.concatenate(arrays, axis=0))


def interpolate(self: Any, other: Any, t: Any) -> Any:
    """``X exp(t log(X⁻¹ Y))`` for ``X = self``, ``Y = other``: the geodesic of the group's
    exponential through ``X`` (``t = 0``) and ``Y`` (``t = 1``), broadcast over ``t`` (slerp on
    SO(3); on SE(3) the screw motion). ``t`` of shape ``(...)``."""
    d = other.rminus(self)
    tt = np.asarray(t, dtype=np.float64)
    return self.rplus(tt[..., None] * d)


class Interpolator:
    """Interpolation of a sequence of group elements at increasing times by the geodesic on
    each interval, as scipy's ``Slerp`` for rotations and for every group here: ``f(t)`` at
    times within ``[times[0], times[-1]]``.

    Parameters
    ----------
    times : array_like
        Strictly increasing, shape ``(n,)``, ``n ≥ 2``.
    elements : a group batch of shape ``(n,)``
        The elements at those times.
    """

    def __init__(self, times: Any, elements: Any) -> None:
        t = np.asarray(times, dtype=np.float64)
        if t.ndim != 1 or len(t) < 2 or not np.all(np.isfinite(t)) or not np.all(np.diff(t) > 0):
            raise ValueError("times: expected at least two finite, strictly increasing times")
        if tuple(elements.shape) != t.shape:
            raise ValueError(f"elements: expected a batch of shape {t.shape}, got {tuple(elements.shape)}")
        self.times = t
        self.elements = elements
        # each interval's step in the tangent, once
        self._steps = elements[1:].rminus(elements[:-1])

    def __call__(self, t: Any) -> Any:
        """The interpolated elements at ``t`` (a number, or an array: a batch of its shape)."""
        tt = np.asarray(t, dtype=np.float64)
        flat = tt.reshape(-1)
        if not np.all((flat >= self.times[0]) & (flat <= self.times[-1])):
            raise ValueError(f"t: outside the interpolation range [{self.times[0]}, {self.times[-1]}]")
        i = np.clip(np.searchsorted(self.times, flat, side="right") - 1, 0, len(self.times) - 2)
        s = (flat - self.times[i]) / (self.times[i + 1] - self.times[i])
        out = self.elements[i].rplus(s[:, None] * self._steps[i])
        if tt.ndim == 0:
            return out[0]
        return out if tt.ndim == 1 else out[np.arange(len(flat)).reshape(tt.shape)]


_as_quat = _k.SO3.as_quat
_from_quat = _k.SO3.from_quat


def as_quat(self: Any, canonical: bool = True, scalar_first: bool = False) -> np.ndarray:
    """Unit quaternions, ``[x, y, z, w]`` (or ``[w, x, y, z]`` with ``scalar_first``), shape
    ``(..., 4)``. They are canonical (``w ≥ 0``) whatever ``canonical`` says: a rotation is
    stored as its matrix, which has no sign to keep (scipy keeps the sign it was given)."""
    q: np.ndarray = _as_quat(self)
    return q[..., [3, 0, 1, 2]] if scalar_first else q


def from_quat(quat: Any, scalar_first: bool = False) -> Any:
    """Rotations of quaternions ``[x, y, z, w]`` (``[w, x, y, z]`` with ``scalar_first``), any
    nonzero finite ones, normalised, shape ``(..., 4)``."""
    q = np.asarray(quat, dtype=np.float64)
    return _from_quat(q[..., [1, 2, 3, 0]] if scalar_first and q.ndim else q)


def _repr(self: Any) -> str:
    """numpy's style: ``SO3.from_array([[...], ...])`` with the stored numbers, each printed
    as the shortest decimal that reads back to it, so that a small batch evaluates back to the
    same elements exactly (numpy's summary, with ``...``, for a large one)."""
    name = f"{type(self).__name__}.from_array("
    body = np.array2string(np.asarray(self.as_array()), separator=", ", prefix=name, floatmode="unique")
    return f"{name}{body})"


def _install() -> None:
    """Attaches the methods to the compiled types (their stub declares them)."""
    so3 = _k.SO3
    methods: list[tuple[Any, str, Any]] = [
        (so3, "as_quat", as_quat),
        (so3, "from_quat", staticmethod(from_quat)),
        (so3, "from_euler", staticmethod(from_euler)),
        (so3, "as_euler", as_euler),
        (so3, "random", staticmethod(random)),
        (so3, "sample_uniform", staticmethod(random)),
        (so3, "magnitude", magnitude),
        (so3, "approx_equal", approx_equal),
        (so3, "mean", mean),
        (so3, "as_rotvec", so3.log),
        (_k.SE3, "from_rotation_and_translation", _k.SE3.from_rotation_translation),
        (_k.SE2, "from_rotation_and_translation", _k.SE2.from_rotation_translation),
    ]
    for g in (_k.SO2, _k.SE2, _k.SO3, _k.SE3, _k.SO2Cotangent, _k.SE2Cotangent, _k.SO3Cotangent, _k.SE3Cotangent):
        methods += [
            (g, "inv", g.inverse),
            (g, "concatenate", classmethod(concatenate)),
            (g, "interpolate", interpolate),
            (g, "__repr__", _repr),
        ]
    for g, name, f in methods:
        setattr(g, name, f)
