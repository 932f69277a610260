"""`scipy.spatial.transform`: `Rotation` (SO(3)) and `RigidTransform` (SE(3), scipy ≥ 1.16).
Quaternions are `[x, y, z, w]` like the files'; `RigidTransform`'s exponential coordinates are
rotation first like the files'."""

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

from .common import rows, se3_out

NAME = "scipy.spatial.transform"


def version():
    return scipy.__version__


def functions():
    R = Rotation
    f = {
        ("SO3", "exp"): lambda u: rows(R.from_rotvec(u).as_matrix()),
        ("SO3", "log"): lambda x: R.from_quat(x).as_rotvec().tolist(),
        ("SO3", "log_from_matrix"): lambda matrix: R.from_matrix(np.reshape(matrix, (3, 3))).as_rotvec().tolist(),
        ("SO3", "compose"): lambda x, y: rows((R.from_quat(x) * R.from_quat(y)).as_matrix()),
        ("SO3", "inverse"): lambda x: rows(R.from_quat(x).inv().as_matrix()),
        ("SO3", "act"): lambda x, point: R.from_quat(x).apply(point).tolist(),
    }
    try:
        from scipy.spatial.transform import RigidTransform as T
    except ImportError:
        return f

    def el(x):
        return T.from_components(x[4:], R.from_quat(x[:4]))

    f.update({
        ("SE3", "exp"): lambda u: se3_out(T.from_exp_coords(u).as_matrix()),
        ("SE3", "log"): lambda x: el(x).as_exp_coords().tolist(),
        ("SE3", "log_from_matrix"): lambda matrix: T.from_components(
            matrix[9:], R.from_matrix(np.reshape(matrix[:9], (3, 3)))).as_exp_coords().tolist(),
        ("SE3", "compose"): lambda x, y: se3_out((el(x) * el(y)).as_matrix()),
        ("SE3", "inverse"): lambda x: se3_out(el(x).inv().as_matrix()),
        ("SE3", "act"): lambda x, point: el(x).apply(point).tolist(),
    })
    return f
