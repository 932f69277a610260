"""The three benchmark functions declared in wrenfold and generated as C++ (Eigen arguments).

The same math as `src/functions.rs`: rotations are quaternions `[x, y, z, w]`, a rotation's
Jacobian columns (and rows) its right tangent `q ⊗ exp(δθ)`; the log through `acos` (wrenfold's
own benchmark choice), its small-angle branch at `ε = 1e-16`.
"""
import pathlib
import sys

from wrenfold import code_generation, sym
from wrenfold.code_generation import OutputArg
from wrenfold.geometry import Quaternion
from wrenfold.type_annotations import FloatScalar, Vector3, Vector4, Vector9

from projection import opencv_project  # noqa: E402

EPS = 1.0e-16


def jac(out, q_or_x):
    """∂out/∂arg: a rotation's columns (and a rotation output's rows) in its tangent."""
    out_v = out.to_vector_wxyz() if isinstance(out, Quaternion) else out
    x = q_or_x.to_vector_wxyz() if isinstance(q_or_x, Quaternion) else q_or_x
    d = sym.jacobian(out_v, x)
    if isinstance(out, Quaternion):
        d = out.right_local_coordinates_derivative() * d
    if isinstance(q_or_x, Quaternion):
        d = d * q_or_x.right_retract_derivative()
    return d


def quat_interpolation(q0_xyzw: Vector4, q1_xyzw: Vector4, alpha: FloatScalar):
    q0 = Quaternion.from_xyzw(q0_xyzw)
    q1 = Quaternion.from_xyzw(q1_xyzw)
    w = (q0.conjugate() * q1).to_rotation_vector(epsilon=EPS, use_atan2=False)
    q = q0 * Quaternion.from_rotation_vector(w * alpha, epsilon=EPS)
    return (
        OutputArg(q.to_vector_xyzw(), name="q_out"),
        OutputArg(sym.hstack([jac(q, q0), jac(q, q1)]), name="d"),
    )


def imu_integration(i_R_j_xyzw: Vector4, i_p_j: Vector3, i_v_j: Vector3, gyro_bias: Vector3,
                    accelerometer_bias: Vector3, angular_velocity: Vector3,
                    linear_acceleration: Vector3, dt: FloatScalar):
    r = Quaternion.from_xyzw(i_R_j_xyzw)
    j_r_k = Quaternion.from_rotation_vector((angular_velocity - gyro_bias) * dt, epsilon=EPS)
    accel = r.to_rotation_matrix() * (linear_acceleration - accelerometer_bias)
    p = i_p_j + i_v_j * dt + accel * (sym.abs(dt) * dt / 2)
    v = i_v_j + accel * dt
    q = r * j_r_k
    outs = (q, p, v)
    ins = (r, i_p_j, i_v_j, gyro_bias, accelerometer_bias, angular_velocity, linear_acceleration)
    d = sym.vstack([sym.hstack([jac(o, i) for i in ins]) for o in outs])
    return (
        OutputArg(q.to_vector_xyzw(), name="i_R_k"),
        OutputArg(p, name="i_p_k"),
        OutputArg(v, name="i_v_k"),
        OutputArg(d, name="d"),
    )


def rolling_shutter_camera(world_R_imu_xyzw: Vector4, world_t_imu: Vector3,
                           imu_R_cam_xyzw: Vector4, imu_t_cam: Vector3,
                           angular_velocity_imu: Vector3, world_v_imu: Vector3,
                           p_world: Vector3, row_time: FloatScalar, camera: Vector9):
    r_wi = Quaternion.from_xyzw(world_R_imu_xyzw)
    r_ic = Quaternion.from_xyzw(imu_R_cam_xyzw)
    r_row = r_wi * Quaternion.from_rotation_vector(angular_velocity_imu * row_time, epsilon=EPS)
    t_row = world_t_imu + world_v_imu * row_time
    r_cam = r_row * r_ic
    t_cam = t_row + r_row.to_rotation_matrix() * imu_t_cam
    p = r_cam.to_rotation_matrix().transpose() * (p_world - t_cam)
    pix = opencv_project(p, camera, sym.vector)
    ins = (r_wi, world_t_imu, r_ic, imu_t_cam, angular_velocity_imu, world_v_imu, p_world)
    return (
        OutputArg(pix, name="p_image"),
        OutputArg(sym.hstack([jac(pix, i) for i in ins]), name="d"),
    )


def main(out: pathlib.Path):
    out.mkdir(parents=True, exist_ok=True)
    gen = code_generation.CppGenerator(code_generation.CppMatrixTypeBehavior.Eigen)
    for f in (quat_interpolation, imu_integration, rolling_shutter_camera):
        code = code_generation.generate_function(func=f, generator=gen)
        code = gen.apply_preamble(code, namespace="wf_gen")
        (out / f"wf_{f.__name__}.h").write_text(code)
        print(f"wrenfold: {f.__name__}")


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1]))
