"""jaxlie, in float64 (`jax_enable_x64`). Quaternions `[x, y, z, w]` through
`from_quaternion_xyzw`; SE(2) and SE(3) tangents are translation first (converted here);
`jlog()` is the right Jacobian's inverse at `log X`, so `right_jacobian_inverse(u)` is
`exp(u).jlog()` (the same for |θ| < π)."""

import jax

jax.config.update("jax_enable_x64", True)
jax.config.update("jax_platforms", "cpu")

import jax.numpy as jnp  # noqa: E402
import jaxlie  # noqa: E402
import numpy as np  # noqa: E402

from .common import (  # noqa: E402
    log_domain,
    matrix_to_rotation_first,
    rows,
    se2_out,
    so2_out,
    se3_out,
    to_rotation_first,
    to_translation_first,
)

NAME = "jaxlie"


def version():
    from importlib.metadata import version as v

    return v("jaxlie")


def a(x):
    return jnp.asarray(np.asarray(x, dtype=float))


# the rotation part's length in each group's rotation-first tangent
ROTATION = {"SO2": 1, "SE2": 1, "SO3": 3, "SE3": 3}


def functions():
    SO2, SE2, SO3, SE3 = jaxlie.SO2, jaxlie.SE2, jaxlie.SO3, jaxlie.SE3

    def so2(x):
        return SO2(unit_complex=a(x) / jnp.linalg.norm(a(x)))

    def se2(x):
        return SE2.from_rotation_and_translation(so2(x[:2]), a(x[2:]))

    def so3(x):
        q = a(x)
        return SO3.from_quaternion_xyzw(q / jnp.linalg.norm(q))

    def se3(x):
        return SE3.from_rotation_and_translation(so3(x[:4]), a(x[4:]))

    tf = lambda u: a(to_translation_first(u))
    f = {}
    for name, cls, el, out, tangent_in, tangent_out, mat_out in [
        ("SO2", SO2, so2, lambda g: so2_out(g.as_matrix()),
         a, lambda v: np.asarray(v).tolist(), lambda m: rows(m)),
        ("SE2", SE2, se2, lambda g: se2_out(g.as_matrix()), tf, lambda v: to_rotation_first(v), matrix_to_rotation_first),
        ("SO3", SO3, so3, lambda g: rows(g.as_matrix()), a, lambda v: np.asarray(v).tolist(), lambda m: rows(m)),
        ("SE3", SE3, se3, lambda g: se3_out(g.as_matrix()), tf, lambda v: to_rotation_first(v), matrix_to_rotation_first),
    ]:
        f.update({
            (name, "exp"): lambda u, cls=cls, out=out, ti=tangent_in: out(cls.exp(ti(u))),
            (name, "log"): lambda x, el=el, to=tangent_out: to(el(x).log()),
            (name, "compose"): lambda x, y, el=el, out=out: out(el(x) @ el(y)),
            (name, "inverse"): lambda x, el=el, out=out: out(el(x).inverse()),
            (name, "act"): lambda x, point, el=el: np.asarray(el(x).apply(a(point))).tolist(),
            (name, "adjoint"): lambda x, el=el, mo=mat_out: mo(np.asarray(el(x).adjoint())),
            (name, "right_jacobian_inverse"): lambda u, cls=cls, ti=tangent_in, mo=mat_out, k=ROTATION[name]: mo(
                np.asarray(cls.exp(ti(log_domain(u, k))).jlog())),
        })
    return f
