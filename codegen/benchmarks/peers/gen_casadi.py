"""CasADi's C for the paper's tracking law `u` with its 6x12 Jacobian, for compare.py.

The law is the form with body-frame gains (`kirchhoff_dynamics::equal_forms::se3_body_frame_law`,
the form Kirchhoff differentiates), written here in CasADi's SX:

    b = R_dᵀ x_d,  K_R = R_dᵀ K^R_d R_d,  K_x = R_dᵀ K^x_d R_d,
    δP = P - P_d,  δU = 𝕀⁻¹ δP = (ω̃, ṽ),  U_d = 𝕀⁻¹ P_d,
    f = K_x (b × ω̃ + ṽ) + Rᵀ K^x_p (x - R b),
    τ = K_R ω̃ + vee(skew(R_dᵀ K^R_p R)) - b × f,
    u = W_d - ad*_{U_d} δP - ad*_{δU} P_d - (τ, f),

with `ad*_(ω,v)(π, p) = (π × ω + p × v, p × ω)`. The Jacobian is in `(δθ, x, π, p)`, the
rotation perturbed on the right, `R (I + δθ^×)` at `δθ = 0`. The argument is the 98 entries of
Kirchhoff's `TrackingArgs` in order (quaternions `[x, y, z, w]`, matrices row-major); the
outputs are `u` (6) and the Jacobian (72, row-major).

    python gen_casadi.py WORK  ->  WORK/cas_control_law{,_cse}.{c,h} and WORK/cas_ops.json
"""
import json
import pathlib
import sys

import casadi as ca


def quat_matrix(q):
    x, y, z, w = q[0], q[1], q[2], q[3]
    return ca.vertcat(
        ca.horzcat(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
        ca.horzcat(2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
        ca.horzcat(2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)))


def skew(w):
    return ca.vertcat(ca.horzcat(0, -w[2], w[1]), ca.horzcat(w[2], 0, -w[0]),
                      ca.horzcat(-w[1], w[0], 0))


def row_major(a, rows, cols):
    return ca.reshape(a, cols, rows).T


def coad(u, m):
    w, v, pi, p = u[0:3], u[3:6], m[0:3], m[3:6]
    return ca.vertcat(ca.cross(pi, w) + ca.cross(p, v), ca.cross(p, w))


def law():
    z = ca.SX.sym("args", 98)
    fields, k = {}, 0
    for name, n in (("q", 4), ("x", 3), ("pi", 3), ("p", 3), ("q_d", 4), ("x_d", 3),
                    ("pi_d", 3), ("p_d", 3), ("tau_d", 3), ("f_d", 3), ("i_inv", 36),
                    ("k_rp", 3), ("k_rd", 9), ("k_xp", 9), ("k_xd", 9)):
        fields[name] = z[k:k + n]
        k += n
    f = fields
    dth = ca.SX.sym("dtheta", 3)
    r = ca.mtimes(quat_matrix(f["q"]), ca.SX.eye(3) + skew(dth))
    rd = quat_matrix(f["q_d"])
    i_inv = row_major(f["i_inv"], 6, 6)
    k_rd, k_xp, k_xd = (row_major(f[n], 3, 3) for n in ("k_rd", "k_xp", "k_xd"))
    b = ca.mtimes(rd.T, f["x_d"])
    kr = ca.mtimes([rd.T, k_rd, rd])
    kx = ca.mtimes([rd.T, k_xd, rd])
    pd = ca.vertcat(f["pi_d"], f["p_d"])
    dp = ca.vertcat(f["pi"], f["p"]) - pd
    du = ca.mtimes(i_inv, dp)
    ud = ca.mtimes(i_inv, pd)
    wt, vt = du[0:3], du[3:6]
    x_e = f["x"] - ca.mtimes(r, b)
    force = ca.mtimes(kx, ca.cross(b, wt) + vt) + ca.mtimes(r.T, ca.mtimes(k_xp, x_e))
    a = ca.mtimes([rd.T, ca.diag(f["k_rp"]), r])
    vee = 0.5 * ca.vertcat(a[2, 1] - a[1, 2], a[0, 2] - a[2, 0], a[1, 0] - a[0, 1])
    tau = ca.mtimes(kr, wt) + vee - ca.cross(b, force)
    u = ca.vertcat(f["tau_d"], f["f_d"]) - coad(ud, dp) - coad(du, pd) - ca.vertcat(tau, force)
    wrt = ca.vertcat(dth, f["x"], f["pi"], f["p"])
    jac = ca.jacobian(u, wrt)
    u0, j0 = ca.substitute([u, jac], [dth], [ca.DM.zeros(3)])
    return z, u0, ca.vec(j0.T)


ARITHMETIC = {ca.OP_ADD: "add", ca.OP_SUB: "add", ca.OP_MUL: "mul", ca.OP_DIV: "div",
              ca.OP_NEG: "neg"}


def count(fun):
    """The arithmetic instructions of an SX function (inputs, outputs, constants and
    assignments are not operations)."""
    total = 0
    for k in range(fun.n_instructions()):
        if fun.instruction_id(k) in ARITHMETIC:
            total += 1
    return total


def main():
    work = pathlib.Path(sys.argv[1])
    z, u, jac = law()
    ops = {}
    for suffix, opts in (("", {}), ("_cse", {"cse": True})):
        name = f"cas_control_law{suffix}"
        fun = ca.Function(name, [z], [u, jac], ["args"], ["u", "jacobian"], opts)
        ops[name] = count(fun)
        gen = ca.CodeGenerator(f"{name}.c", {"with_header": True, "casadi_real": "double"})
        gen.add(fun)
        gen.generate(str(work) + "/")
    (work / "cas_ops.json").write_text(json.dumps(ops) + "\n")
    print(json.dumps(ops))


if __name__ == "__main__":
    main()
