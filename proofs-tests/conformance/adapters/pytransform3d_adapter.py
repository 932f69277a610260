"""pytransform3d: compact axis-angle (rotation vectors), exponential coordinates (rotation
first, like the files'), `adjoint_from_transform` (rotation first), the left Jacobians of SO(3)
and SE(3) and their inverses. Quaternions are scalar first (converted here)."""

import numpy as np
import pytransform3d.rotations as pr
import pytransform3d.transformations as pt

from .common import quat_wxyz, rows, se3_out

NAME = "pytransform3d"


def version():
    from importlib.metadata import version as v

    return v("pytransform3d")


def rot(x):
    return pr.matrix_from_quaternion(np.asarray(quat_wxyz(x), dtype=float))


def tf(x):
    return pt.transform_from(rot(x[:4]), np.asarray(x[4:], dtype=float))


def functions():
    a = lambda v: np.asarray(v, dtype=float)
    return {
        ("SO3", "exp"): lambda u: rows(pr.matrix_from_compact_axis_angle(a(u))),
        ("SO3", "log"): lambda x: pr.compact_axis_angle_from_quaternion(a(quat_wxyz(x))).tolist(),
        ("SO3", "log_from_matrix"): lambda matrix: pr.compact_axis_angle_from_matrix(a(matrix).reshape(3, 3)).tolist(),
        ("SO3", "compose"): lambda x, y: rows(rot(x) @ rot(y)),
        ("SO3", "inverse"): lambda x: rows(rot(x).T),
        ("SO3", "act"): lambda x, point: (rot(x) @ a(point)).tolist(),
        ("SO3", "left_jacobian"): lambda u: rows(pr.left_jacobian_SO3(a(u))),
        ("SO3", "left_jacobian_inverse"): lambda u: rows(pr.left_jacobian_SO3_inv(a(u))),
        ("SE3", "exp"): lambda u: se3_out(pt.transform_from_exponential_coordinates(a(u))),
        ("SE3", "log"): lambda x: pt.exponential_coordinates_from_transform(tf(x)).tolist(),
        ("SE3", "log_from_matrix"): lambda matrix: pt.exponential_coordinates_from_transform(
            pt.transform_from(a(matrix[:9]).reshape(3, 3), a(matrix[9:])), check=False).tolist(),
        ("SE3", "compose"): lambda x, y: se3_out(pt.concat(tf(y), tf(x))),
        ("SE3", "inverse"): lambda x: se3_out(pt.invert_transform(tf(x))),
        ("SE3", "act"): lambda x, point: pt.transform(tf(x), pt.vector_to_point(a(point)))[:3].tolist(),
        ("SE3", "adjoint"): lambda x: rows(pt.adjoint_from_transform(tf(x))),
        ("SE3", "left_jacobian"): lambda u: rows(pt.left_jacobian_SE3(a(u))),
        ("SE3", "left_jacobian_inverse"): lambda u: rows(pt.left_jacobian_SE3_inv(a(u))),
    }
