"""Kirchhoff's Python package (`python/`), whose layouts are the files' own."""

import numpy as np

from vectors import Skip

import kirchhoff as k

NAME = "kirchhoff (Python)"


def version():
    from importlib.metadata import version as v

    return v("kirchhoff")


BASE = {"SO2": k.SO2, "SE2": k.SE2, "SO3": k.SO3, "SE3": k.SE3}
COTANGENT = {"SO2": k.SO2Cotangent, "SE2": k.SE2Cotangent, "SO3": k.SO3Cotangent, "SE3": k.SE3Cotangent}
ELEMENT_LEN = {"SO2": 2, "SE2": 4, "SO3": 4, "SE3": 7}


def base(name, x):
    if name == "SO3":
        return k.SO3.from_quat(x)
    if name == "SE3":
        return k.SE3.from_rotation_translation(k.SO3.from_quat(x[:4]), x[4:])
    return BASE[name].from_array(x)


def _jacobian(cls, name, u):
    """A Jacobian; the inverse ones are refused where J is singular to f64's precision (a
    rotation angle within rounding of 2πk, k ≠ 0): outside what the package defines."""
    try:
        return getattr(cls, name)(u).reshape(-1).tolist()
    except ValueError as e:
        if "whole turn" in str(e):
            raise Skip(f"{cls.__name__}.{name} refuses an angle within rounding of 2πk, where J is singular") from e
        raise


def functions():
    f = {}
    for name, cls in BASE.items():
        el = lambda x, name=name: base(name, x)
        f.update({
            (name, "exp"): lambda u, cls=cls: cls.exp(u).as_array().tolist(),
            (name, "log"): lambda x, el=el: el(x).log().tolist(),
            (name, "compose"): lambda x, y, el=el: (el(x) @ el(y)).as_array().tolist(),
            (name, "inverse"): lambda x, el=el: el(x).inverse().as_array().tolist(),
            (name, "act"): lambda x, point, el=el: el(x).act(point).tolist(),
            (name, "adjoint"): lambda x, el=el: el(x).adjoint_matrix().reshape(-1).tolist(),
            (name, "coadjoint"): lambda x, el=el: el(x).coadjoint_matrix().reshape(-1).tolist(),
            (name, "ad"): lambda u, cls=cls: cls.ad_matrix(u).reshape(-1).tolist(),
            (name, "coad"): lambda u, cls=cls: cls.coad_matrix(u).reshape(-1).tolist(),
            (name, "bracket"): lambda u, v, cls=cls: cls.bracket(u, v).tolist(),
        })
        for j in ("left_jacobian", "right_jacobian", "left_jacobian_inverse", "right_jacobian_inverse"):
            f[(name, j)] = lambda u, cls=cls, j=j: _jacobian(cls, j, u)
    f[("SO3", "log_from_matrix")] = lambda matrix: k.SO3.from_matrix(np.reshape(matrix, (3, 3))).log().tolist()
    f[("SE3", "log_from_matrix")] = lambda matrix: k.SE3.from_rotation_translation(
        k.SO3.from_matrix(np.reshape(matrix[:9], (3, 3))), matrix[9:]).log().tolist()
    for name, cls in COTANGENT.items():
        n = ELEMENT_LEN[name]
        el = lambda x, name=name, cls=cls, n=n: cls.from_parts(base(name, x[:n]), x[n:])
        c = name + "Cotangent"
        f.update({
            (c, "exp"): lambda u, cls=cls: cls.exp(u).as_array().tolist(),
            (c, "log"): lambda x, el=el: el(x).log().tolist(),
            (c, "compose"): lambda x, y, el=el: (el(x) @ el(y)).as_array().tolist(),
            (c, "inverse"): lambda x, el=el: el(x).inverse().as_array().tolist(),
            (c, "adjoint"): lambda x, el=el: el(x).adjoint_matrix().reshape(-1).tolist(),
            (c, "coadjoint"): lambda x, el=el: el(x).coadjoint_matrix().reshape(-1).tolist(),
            (c, "ad"): lambda u, cls=cls: cls.ad_matrix(u).reshape(-1).tolist(),
            (c, "coad"): lambda u, cls=cls: cls.coad_matrix(u).reshape(-1).tolist(),
            (c, "bracket"): lambda u, v, cls=cls: cls.bracket(u, v).tolist(),
        })
        for j in ("left_jacobian", "right_jacobian", "left_jacobian_inverse", "right_jacobian_inverse"):
            f[(c, j)] = lambda u, cls=cls, j=j: _jacobian(cls, j, u)
    f.update(trackers())
    return f


def trackers():
    """The three trackers' wrench, L_E and dissipation (the closed loop is the crates' only)."""
    def make(name, inertia, k_rp, k_rd, k_xp=None, k_xd=None):
        n = {"SE3": 6, "SO3": 3, "SE2": 3}[name]
        m = k.Inertia(np.reshape(inertia, (n, n)))
        if name == "SE3":
            return k.SE3Tracker(m, k.SE3Gains(np.diag(k_rp), np.reshape(k_rd, (3, 3)),
                                              np.reshape(k_xp, (3, 3)), np.reshape(k_xd, (3, 3))))
        if name == "SO3":
            return k.SO3Tracker(m, k.SO3Gains(np.reshape(k_rp, (3, 3)), np.reshape(k_rd, (3, 3))))
        return k.SE2Tracker(m, k.SE2Gains(k_rp[0], k_rd[0], np.reshape(k_xp, (2, 2)), np.reshape(k_xd, (2, 2))))

    f = {}
    for name in ("SE3", "SO3", "SE2"):
        cls = COTANGENT[name]

        def call(what, name=name, cls=cls):
            def go(x, p, x_d, p_d, w_d, inertia, **gains):
                t = make(name, inertia, **gains)
                state = cls.from_parts(base(name, x), p)
                if what == "wrench":
                    return t.wrench(state, base(name, x_d), p_d, w_d).tolist()
                return [float(getattr(t, what)(state, base(name, x_d), p_d))]
            return go

        for what in ("wrench", "lyapunov", "dissipation"):
            f[(name, what)] = call(what)
    return f
