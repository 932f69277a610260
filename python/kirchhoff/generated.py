"""The generated functions of ``kirchhoff-generated`` on batches, in float64 or float32.

Each function takes the fields of its argument struct as keyword arrays (each ``(...,
*field_shape)``, broadcast against each other in Rust) or one packed ``storage`` array ``(...,
LEN)``,
and returns its outputs with the same leading shape, each element bit for bit the scalar
generated function on that element's arguments. ``control_law`` also runs through its lanes
forms (``lanes=2, 4, 8``: that many states per call, bit for bit the same); the default,
``lanes=0``, is the scalar function, the faster from Python (``docs/python.md``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kirchhoff import _kirchhoff as _k

FUNCTIONS: tuple[str, ...] = tuple(_k.GENERATED_FUNCTIONS)

__all__ = ["FUNCTIONS", "fields", "pack", "call", *FUNCTIONS]


def fields(function: str) -> list[tuple[str, tuple[int, ...], str, str]]:
    """The argument fields of a function, in storage order: ``(name, shape, layout, doc)``."""
    return [(n, tuple(s), lay, d) for (n, s, lay, d) in _k.fields(function)]


def pack(function: str, **values: Any) -> np.ndarray:
    """Packs the fields of a function's arguments into storage ``(..., LEN)``, broadcasting
    their leading axes. Every field must be given; an unknown one is refused."""
    spec = fields(function)
    names = [f[0] for f in spec]
    unknown = sorted(set(values) - set(names))
    missing = [n for n in names if n not in values]
    if unknown or missing:
        raise ValueError(f"{function}: unknown fields {unknown}, missing fields {missing}; its fields are {names}")
    arrays = []
    leads = []
    for name, shape, _, _ in spec:
        a = np.asarray(values[name], dtype=np.float64)
        if a.shape[a.ndim - len(shape):] != shape or a.ndim < len(shape):
            raise ValueError(f"{function}: field {name} must have shape (..., {', '.join(map(str, shape))}), got {a.shape}")
        arrays.append(a)
        leads.append(a.shape[: a.ndim - len(shape)])
    lead = np.broadcast_shapes(*leads)
    flat = [np.broadcast_to(a, lead + s).reshape(lead + (-1,)) for a, (_, s, _, _) in zip(arrays, spec)]
    return np.ascontiguousarray(np.concatenate(flat, axis=-1))


def _normalized(function: str, storage: Any, values: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    """The quaternion fields divided by their norms (a zero quaternion refused)."""
    spec = fields(function)
    at = 0
    if storage is not None:
        storage = np.array(storage, dtype=np.float64)
    for name, shape, layout, _ in spec:
        width = int(np.prod(shape)) if shape else 1
        if layout.startswith("unit quaternion"):
            q = storage[..., at : at + width] if storage is not None else np.asarray(values[name], dtype=np.float64)
            norm = np.linalg.norm(q, axis=-1, keepdims=True)
            if not np.all(norm > 0):
                raise ValueError(f"{function}: {name} has a zero quaternion, which has no direction to normalise")
            if storage is not None:
                storage[..., at : at + width] = q / norm
            else:
                values = {**values, name: q / norm}
        at += width
    return storage, values


def call(function: str, storage: Any = None, *, dtype: Any = np.float64, lanes: int = 0, normalize: bool = False, **values: Any) -> tuple[np.ndarray, ...]:
    """Calls a generated function on packed storage ``(..., LEN)`` or on its fields (each
    ``(..., *field_shape)``, broadcast in Rust: a constant such as the inertia is given once,
    not per state); returns its outputs (value, then Jacobian or gradient).

    Every value is checked against what its field promises (``fields``' docs): a unit
    quaternion within 1e-6 (``normalize=True`` divides each by its norm first), positive-definite
    inertia and gain matrices, the gains' signs; a ``ValueError`` names the field and the index.
    Complex arrays are refused (``TypeError``)."""
    if normalize:
        storage, values = _normalized(function, storage, values)
    if storage is not None:
        if values:
            raise ValueError(f"{function}: give either storage or fields, not both")
        args = [storage]
    else:
        names = [f[0] for f in fields(function)]
        unknown = sorted(set(values) - set(names))
        missing = [n for n in names if n not in values]
        if unknown or missing:
            raise ValueError(f"{function}: unknown fields {unknown}, missing fields {missing}; its fields are {names}")
        args = [values[n] for n in names]
    return tuple(_k.call(function, args, np.dtype(dtype).name, lanes))


def _one(function: str):  # type: ignore[no-untyped-def]
    def f(storage: Any = None, *, dtype: Any = np.float64, lanes: int = 0, normalize: bool = False, **values: Any) -> Any:
        out = call(function, storage, dtype=dtype, lanes=lanes, normalize=normalize, **values)
        return out[0] if len(out) == 1 else out

    f.__name__ = function
    f.__doc__ = f"The generated ``{function}`` on a batch (see :func:`call`)."
    return f


control_law = _one("control_law")
control_law_jacobian = _one("control_law_jacobian")
lyapunov = _one("lyapunov")
lyapunov_gradient = _one("lyapunov_gradient")
closed_loop = _one("closed_loop")
closed_loop_jacobian = _one("closed_loop_jacobian")
planar_law = _one("planar_law")
planar_law_jacobian = _one("planar_law_jacobian")
