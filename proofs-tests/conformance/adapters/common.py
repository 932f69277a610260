"""Layout conversions the adapters share."""

import numpy as np


def rows(m):
    """A matrix as the files lay it out: row-major."""
    return np.asarray(m, dtype=float).reshape(-1).tolist()


def se3_out(m):
    """A 4x4 homogeneous matrix (or 3x4) as `[R row-major, t]`."""
    m = np.asarray(m, dtype=float)
    return rows(m[:3, :3]) + m[:3, 3].tolist()


def so2_out(m):
    """A 2x2 rotation matrix as `[cos θ, sin θ]`."""
    m = np.asarray(m, dtype=float)
    return [m[0, 0], m[1, 0]]


def se2_out(m):
    """A 3x3 homogeneous matrix as `[cos θ, sin θ, x, y]`."""
    m = np.asarray(m, dtype=float)
    return [m[0, 0], m[1, 0], m[0, 2], m[1, 2]]


def translation_first(n):
    """The permutation matrix taking rotation-first coordinates to translation-first ones:
    `(ω, v) → (v, ω)` for SE(3) (n = 6), `(ω, v_x, v_y) → (v_x, v_y, ω)` for SE(2) (n = 3)."""
    k = 3 if n == 6 else 1
    order = list(range(k, n)) + list(range(k))
    return np.eye(n)[order]


def to_translation_first(u):
    u = np.asarray(u, dtype=float)
    return translation_first(len(u)) @ u


def to_rotation_first(u):
    u = np.asarray(u, dtype=float)
    return (translation_first(len(u)).T @ u).tolist()


def matrix_to_rotation_first(m):
    """A translation-first matrix (an adjoint or Jacobian) in rotation-first coordinates."""
    m = np.asarray(m, dtype=float)
    p = translation_first(len(m))
    return rows(p.T @ m @ p)


def quat_wxyz(q):
    """`[x, y, z, w]` as `[w, x, y, z]`."""
    return [q[3], q[0], q[1], q[2]]


def log_domain(u, rotation):
    """For a quantity an adapter can only form through `log(exp u)`, such as `J_r(u)⁻¹` from a
    library's `jlog(exp u)`: `u`, whose first `rotation` entries are the rotation part, when its
    angle is below π − 1e-6. At π and beyond, `log(exp u)` is not `u`; within 1e-6 of π, an
    element rounded to f64 fixes the rotation's axis only to about ε/(π − θ), so the log of the
    library's own `exp u` is not `u` to f64's precision either."""
    from vectors import Skip

    u = np.asarray(u, dtype=float)
    if np.linalg.norm(u[:rotation]) >= np.pi - 1e-6:
        raise Skip("rotation angle within 1e-6 of π or above, where log(exp u) ≠ u to f64's precision")
    return u
