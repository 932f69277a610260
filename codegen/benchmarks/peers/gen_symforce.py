"""The three benchmark functions declared in SymForce and generated as C++, with chain-rule and
with first-order Jacobians (`tangent_jacobians_chain_rule`, `tangent_jacobians_first_order`).

The same math as `src/functions.rs` and `gen_wrenfold.py`: quaternions `[x, y, z, w]`
(`Rot3` storage), Jacobians in the right tangent, `ε = 1e-16` where SymForce asks for one.
"""
import pathlib
import sys

import symforce

symforce.set_symbolic_api("symengine")

from symforce import codegen, geo  # noqa: E402
from symforce import symbolic as sm  # noqa: E402
from symforce import typing as T  # noqa: E402
from symforce.jacobian_helpers import (  # noqa: E402
    tangent_jacobians_chain_rule,
    tangent_jacobians_first_order,
)
from symforce.type_helpers import symbolic_inputs  # noqa: E402
from symforce.values import Values  # noqa: E402

from projection import opencv_project  # noqa: E402

EPS = 1.0e-16


def jacobian(out, args, method):
    f = tangent_jacobians_chain_rule if method == "chain" else tangent_jacobians_first_order
    return geo.Matrix.block_matrix([[geo.Matrix(j) for j in f(expr=out, args=list(args))]])


def quat_interpolation(method):
    def f(q0_xyzw: geo.V4, q1_xyzw: geo.V4, alpha: T.Scalar):
        q0 = geo.Rot3.from_storage(q0_xyzw)
        q1 = geo.Rot3.from_storage(q1_xyzw)
        w = geo.V3(q0.local_coordinates(q1, epsilon=EPS))
        q = q0.retract(w * alpha, epsilon=EPS)
        return Values(q_out=geo.V4(q.to_storage()), d=jacobian(q, [q0, q1], method))
    return f


def imu_integration(method):
    def f(i_R_j_xyzw: geo.V4, i_p_j: geo.V3, i_v_j: geo.V3, gyro_bias: geo.V3,
          accelerometer_bias: geo.V3, angular_velocity: geo.V3, linear_acceleration: geo.V3,
          dt: T.Scalar):
        r = geo.Rot3.from_storage(i_R_j_xyzw)
        j_r_k = geo.Rot3.from_tangent((angular_velocity - gyro_bias) * dt, epsilon=EPS)
        accel = r.to_rotation_matrix() * (linear_acceleration - accelerometer_bias)
        p = i_p_j + i_v_j * dt + accel * (sm.Abs(dt) * dt / 2)
        v = i_v_j + accel * dt
        q = r * j_r_k
        ins = [r, i_p_j, i_v_j, gyro_bias, accelerometer_bias, angular_velocity,
               linear_acceleration]
        d = geo.Matrix.block_matrix([[jacobian(o, ins, method)] for o in (q, p, v)])
        return Values(i_R_k=geo.V4(q.to_storage()), i_p_k=p, i_v_k=v, d=d)
    return f


def rolling_shutter_camera(method):
    def f(world_R_imu_xyzw: geo.V4, world_t_imu: geo.V3, imu_R_cam_xyzw: geo.V4,
          imu_t_cam: geo.V3, angular_velocity_imu: geo.V3, world_v_imu: geo.V3,
          p_world: geo.V3, row_time: T.Scalar, camera: geo.V9):
        r_wi = geo.Rot3.from_storage(world_R_imu_xyzw)
        r_ic = geo.Rot3.from_storage(imu_R_cam_xyzw)
        r_row = r_wi * geo.Rot3.from_tangent(angular_velocity_imu * row_time, epsilon=EPS)
        t_row = world_t_imu + world_v_imu * row_time
        r_cam = r_row * r_ic
        t_cam = t_row + r_row.to_rotation_matrix() * imu_t_cam
        p = r_cam.inverse().to_rotation_matrix() * (p_world - t_cam)
        pix = opencv_project(p, camera, geo.V2)
        ins = [r_wi, world_t_imu, r_ic, imu_t_cam, angular_velocity_imu, world_v_imu, p_world]
        return Values(p_image=pix, d=jacobian(pix, ins, method))
    return f


def main(out: pathlib.Path):
    out.mkdir(parents=True, exist_ok=True)
    for make in (quat_interpolation, imu_integration, rolling_shutter_camera):
        for method in ("chain", "first_order"):
            f = make(method)
            name = f"sf_{make.__name__}_{method}"
            ins = symbolic_inputs(f)
            cg = codegen.Codegen(ins, outputs=f(**ins), config=codegen.CppConfig(),
                                 name=name, return_key=None)
            data = cg.generate_function(output_dir=out / "sf_tmp", skip_directory_nesting=True)
            src = pathlib.Path(data.generated_files[0])
            (out / f"{name}.h").write_text(src.read_text())
            print(f"symforce: {name}")


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1]))
