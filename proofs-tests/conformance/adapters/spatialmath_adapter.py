"""spatialmath-python (Corke): `SO3.Exp`/`log`, `SE3.Exp`/`log`, `SE3.Ad`, `SO2`, `SE2`. Its
twists are translation first (converted here); quaternions through `UnitQuaternion`, scalar
first."""

import numpy as np
import spatialmath as sm

from .common import matrix_to_rotation_first, quat_wxyz, rows, se2_out, se3_out, so2_out, to_rotation_first, to_translation_first

NAME = "spatialmath-python"


def version():
    from importlib.metadata import version as v

    return v("spatialmath-python")


def so3(x):
    return sm.UnitQuaternion(quat_wxyz(x)).SO3()


def se3(x):
    return sm.SE3.Rt(so3(x[:4]).R, np.asarray(x[4:], dtype=float), check=False)


def so2(x):
    return sm.SO2(float(np.arctan2(x[1], x[0])))


def se2(x):
    return sm.SE2(x[2], x[3], float(np.arctan2(x[1], x[0])))


def vee_so3(m):
    m = np.asarray(m)
    return [m[2, 1], m[0, 2], m[1, 0]]


def functions():
    return {
        ("SO2", "exp"): lambda u: so2_out(sm.SO2.Exp(u[0]).A),
        ("SO2", "log"): lambda x: [float(so2(x).log(twist=True))],
        ("SO2", "compose"): lambda x, y: so2_out((so2(x) * so2(y)).A),
        ("SO2", "inverse"): lambda x: so2_out(so2(x).inv().A),
        ("SE2", "exp"): lambda u: se2_out(sm.SE2.Exp(to_translation_first(u)).A),
        ("SE2", "log"): lambda x: to_rotation_first(se2(x).log(twist=True)),
        ("SE2", "compose"): lambda x, y: se2_out((se2(x) * se2(y)).A),
        ("SE2", "inverse"): lambda x: se2_out(se2(x).inv().A),
        ("SO3", "exp"): lambda u: rows(sm.SO3.Exp(np.asarray(u, dtype=float)).A),
        ("SO3", "log"): lambda x: list(so3(x).log(twist=True)),
        ("SO3", "log_from_matrix"): lambda matrix: list(sm.SO3(np.reshape(matrix, (3, 3)), check=False).log(twist=True)),
        ("SO3", "compose"): lambda x, y: rows((so3(x) * so3(y)).A),
        ("SO3", "inverse"): lambda x: rows(so3(x).inv().A),
        ("SO3", "act"): lambda x, point: list(np.ravel(so3(x) * np.asarray(point, dtype=float))),
        ("SE3", "exp"): lambda u: se3_out(sm.SE3.Exp(to_translation_first(u)).A),
        ("SE3", "log"): lambda x: to_rotation_first(se3(x).log(twist=True)),
        ("SE3", "log_from_matrix"): lambda matrix: to_rotation_first(
            sm.SE3.Rt(np.reshape(matrix[:9], (3, 3)), np.asarray(matrix[9:]), check=False).log(twist=True)),
        ("SE3", "compose"): lambda x, y: se3_out((se3(x) * se3(y)).A),
        ("SE3", "inverse"): lambda x: se3_out(se3(x).inv().A),
        ("SE3", "act"): lambda x, point: list(np.ravel(se3(x) * np.asarray(point, dtype=float))),
        ("SE3", "adjoint"): lambda x: matrix_to_rotation_first(se3(x).Ad()),
    }
