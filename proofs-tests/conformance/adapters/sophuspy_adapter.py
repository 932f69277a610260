"""sophuspy (Python bindings of Sophus): `SO3`, `SE3`, `SO2`, `SE2` with `exp`, `log`,
composition and inverse. Elements are built from matrices; SE(2) and SE(3) tangents are
translation first (converted here)."""

import numpy as np
import sophuspy as sp

from .common import quat_wxyz, rows, se2_out, se3_out, so2_out, to_rotation_first, to_translation_first

NAME = "sophuspy"


def version():
    from importlib.metadata import version as v

    return v("sophuspy")


def rot(x):
    w, a, b, c = quat_wxyz(x)
    n = np.sqrt(w * w + a * a + b * b + c * c)
    w, a, b, c = w / n, a / n, b / n, c / n
    return np.array([
        [1 - 2 * (b * b + c * c), 2 * (a * b - w * c), 2 * (a * c + w * b)],
        [2 * (a * b + w * c), 1 - 2 * (a * a + c * c), 2 * (b * c - w * a)],
        [2 * (a * c - w * b), 2 * (b * c + w * a), 1 - 2 * (a * a + b * b)],
    ])


def so3(x):
    return sp.SO3(rot(x))


def se3(x):
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = rot(x[:4]), x[4:]
    return sp.SE3(m)


def so2(x):
    r = np.hypot(x[0], x[1])
    return sp.SO2(np.array([[x[0] / r, -x[1] / r], [x[1] / r, x[0] / r]]))


def se2(x):
    m = np.eye(3)
    m[:2, :2] = so2(x[:2]).matrix()
    m[:2, 2] = x[2:]
    return sp.SE2(m)


def functions():
    a = lambda v: np.asarray(v, dtype=float)
    return {
        ("SO2", "exp"): lambda u: so2_out(sp.SO2.exp(u[0]).matrix()),
        ("SO2", "log"): lambda x: [float(so2(x).log())],
        ("SO2", "compose"): lambda x, y: so2_out((so2(x) * so2(y)).matrix()),
        ("SO2", "inverse"): lambda x: so2_out(so2(x).inverse().matrix()),
        ("SE2", "exp"): lambda u: se2_out(sp.SE2.exp(to_translation_first(u)).matrix()),
        ("SE2", "log"): lambda x: to_rotation_first(se2(x).log()),
        ("SE2", "compose"): lambda x, y: se2_out((se2(x) * se2(y)).matrix()),
        ("SE2", "inverse"): lambda x: se2_out(se2(x).inverse().matrix()),
        ("SO3", "exp"): lambda u: rows(sp.SO3.exp(a(u)).matrix()),
        ("SO3", "log"): lambda x: np.ravel(so3(x).log()).tolist(),
        ("SO3", "log_from_matrix"): lambda matrix: np.ravel(sp.SO3(a(matrix).reshape(3, 3)).log()).tolist(),
        ("SO3", "compose"): lambda x, y: rows((so3(x) * so3(y)).matrix()),
        ("SO3", "inverse"): lambda x: rows(so3(x).inverse().matrix()),
        ("SE3", "exp"): lambda u: se3_out(sp.SE3.exp(to_translation_first(u)).matrix()),
        ("SE3", "log"): lambda x: to_rotation_first(se3(x).log()),
        ("SE3", "compose"): lambda x, y: se3_out((se3(x) * se3(y)).matrix()),
        ("SE3", "inverse"): lambda x: se3_out(se3(x).inverse().matrix()),
    }
