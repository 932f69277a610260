"""Pinocchio (`pip install pin`): `exp3`/`log3`, `exp6`/`log6`, `Jexp3`/`Jlog3`,
`Jexp6`/`Jlog6`, `SE3.action`. Its motions are linear first (converted here); `Jexp` is the
right Jacobian and `Jlog(exp u)` its inverse (the same for |θ| < π). Its `dualAction` is
`Ad_{X⁻¹}ᵀ`, the action on forces, so the files' `Ad*_X = Ad_Xᵀ` is `X⁻¹.dualAction`."""

import numpy as np
import pinocchio as pin

from .common import log_domain, matrix_to_rotation_first, quat_wxyz, rows, se3_out, to_rotation_first, to_translation_first

NAME = "pinocchio"


def version():
    return pin.__version__


def rot(q):
    w, x, y, z = quat_wxyz(q)
    quat = pin.Quaternion(w, x, y, z)
    quat.normalize()
    return quat.toRotationMatrix()


def se3(x):
    return pin.SE3(rot(x[:4]), np.asarray(x[4:], dtype=float))


def motion(u):
    return pin.Motion(to_translation_first(u))


def functions():
    return {
        ("SO3", "exp"): lambda u: rows(pin.exp3(np.asarray(u, dtype=float))),
        ("SO3", "log"): lambda x: pin.log3(rot(x)).tolist(),
        ("SO3", "log_from_matrix"): lambda matrix: pin.log3(np.reshape(matrix, (3, 3))).tolist(),
        ("SO3", "compose"): lambda x, y: rows(rot(x) @ rot(y)),
        ("SO3", "inverse"): lambda x: rows(rot(x).T),
        ("SO3", "act"): lambda x, point: (rot(x) @ np.asarray(point)).tolist(),
        ("SO3", "right_jacobian"): lambda u: rows(pin.Jexp3(np.asarray(u, dtype=float))),
        ("SO3", "right_jacobian_inverse"): lambda u: rows(pin.Jlog3(pin.exp3(log_domain(u, 3)))),
        ("SE3", "exp"): lambda u: se3_out(pin.exp6(motion(u)).homogeneous),
        ("SE3", "log"): lambda x: to_rotation_first(pin.log6(se3(x)).vector),
        ("SE3", "log_from_matrix"): lambda matrix: to_rotation_first(
            pin.log6(pin.SE3(np.reshape(matrix[:9], (3, 3)), np.asarray(matrix[9:]))).vector),
        ("SE3", "compose"): lambda x, y: se3_out((se3(x) * se3(y)).homogeneous),
        ("SE3", "inverse"): lambda x: se3_out(se3(x).inverse().homogeneous),
        ("SE3", "act"): lambda x, point: se3(x).act(np.asarray(point, dtype=float)).tolist(),
        ("SE3", "adjoint"): lambda x: matrix_to_rotation_first(se3(x).action),
        ("SE3", "coadjoint"): lambda x: matrix_to_rotation_first(se3(x).inverse().dualAction),
        ("SE3", "ad"): lambda u: matrix_to_rotation_first(motion(u).action),
        ("SE3", "bracket"): lambda u, v: to_rotation_first(motion(u).cross(motion(v)).vector),
        ("SE3", "right_jacobian"): lambda u: matrix_to_rotation_first(pin.Jexp6(motion(u))),
        ("SE3", "right_jacobian_inverse"): lambda u: matrix_to_rotation_first(pin.Jlog6(pin.exp6(motion(log_domain(u, 3))))),
    }
