"""jaxlie: SE3.exp doubles the translation's first-order term below θ = 1e-5

`SE3.exp` multiplies the translation by the left Jacobian `_SO3_jac_left`, which below θ = 1e-5
(`theta_squared < 1e-10`, its Taylor branch) returns the rotation matrix `R = I + ω^× + …`
instead of `J_l = I + ½ ω^× + …`: the first-order term is doubled. The translation is then off by
about θ|v|/2: 5e-6 relative (and absolute, for |v| ≈ 1) just below θ = 1e-5, 5e-9 at 1e-8, 5e-13
at 1e-12. Above the switch the closed form is right (4.5e-12 at 1.1e-5). The Taylor branch of
`J_l` is `I + ½ ω^× + ⅙ ω^×²`. `SE3.log` and `SE3.jlog` use the inverse of the same branch. The
exact value is `J_l(ω) v` from the closed form in 60-digit arithmetic (mpmath).

Upstream: none found in jaxlie's tracker. The code cites Sophus' SE3::exp, whose `V = R`
branch is https://github.com/strasdat/Sophus/issues/186.

Reproduce: pip install jaxlie mpmath; python jaxlie_se3_exp.py
"""

import jax

jax.config.update("jax_enable_x64", True)
import jax.numpy as jnp  # noqa: E402
import jaxlie  # noqa: E402
import mpmath  # noqa: E402
from importlib.metadata import version  # noqa: E402

mpmath.mp.dps = 60


def exact_translation(w, v):
    """V(ω) v = v + ((1 - cos θ)/θ²) ω × v + ((θ - sin θ)/θ³) ω × (ω × v)."""
    w, v = mpmath.matrix([mpmath.mpf(x) for x in w]), mpmath.matrix([mpmath.mpf(x) for x in v])
    t = mpmath.norm(w)

    def cross(a, b):
        return mpmath.matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])

    a, b = (1 - mpmath.cos(t)) / t**2, (t - mpmath.sin(t)) / t**3
    out = v + a * cross(w, v) + b * cross(w, cross(w, v))
    return [float(x) for x in out]


print("jaxlie", version("jaxlie"))
for theta in (1e-12, 1e-8, 1e-6, 9.9e-6, 1.1e-5):
    w, v = [theta, 0.0, 0.0], [1.0, 1.0, 1.0]
    got = [float(x) for x in jaxlie.SE3.exp(jnp.array(v + w)).translation()]
    e = exact_translation(w, v)
    err = max(abs(g - x) for g, x in zip(got, e))
    print(f"θ = {theta:g}: translation {got}, exact {e}; absolute error {err:.2g}, relative {err / max(map(abs, e)):.2g}")
