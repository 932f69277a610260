"""jaxlie: SE3.jlog() is wrong by up to 0.05 just above θ = 1e-5

For rotation angles from 1e-5 to about 1e-3 rad, `SE3.jlog()` (the inverse of the right Jacobian
at `log(T)`) is far from the exact value. At θ = 1.26e-5 an entry is -0.0529 where the exact
value is -2.1e-6: an absolute error of 0.053 in a matrix whose entries are of order 1. The
coefficients `beta = 1/θ² - sin θ/(2θ(1 - cos θ))` and `beta_dot_over_theta` subtract terms of
order 1/θ² and 1/θ⁴ whose difference is of order 1, and the Taylor branch is taken only below
θ = 1e-5 (`theta_squared < 1e-10`). The error falls as θ grows: 5.2e-5 at 1e-4, 1.6e-8 at 1e-3.
Below 1e-5 the Taylor branch is used and the error is of order θ (2.9e-7 at 1e-6). The exact
value is the series `J_r⁻¹ = (Σₖ (-ad_u)ᵏ/(k+1)!)⁻¹` summed in 60-digit arithmetic (mpmath) at the
same twist, in jaxlie's translation-first coordinates.

Upstream: none found (jlog came in https://github.com/brentyi/jaxlie/pull/22).

Reproduce: pip install jaxlie mpmath; python jaxlie_se3_jlog.py
"""

import jax

jax.config.update("jax_enable_x64", True)
import jax.numpy as jnp  # noqa: E402
import jaxlie  # noqa: E402
import mpmath  # noqa: E402
import numpy as np  # noqa: E402
from importlib.metadata import version  # noqa: E402

mpmath.mp.dps = 60


def exact_jlog(tangent):
    """J_r(u)⁻¹ for u = (v, ω), from the series of ad in 60 digits."""
    v, w = [mpmath.mpf(x) for x in tangent[:3]], [mpmath.mpf(x) for x in tangent[3:]]

    def skew(a):
        return mpmath.matrix([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])

    ad = mpmath.zeros(6, 6)
    for i in range(3):
        for j in range(3):
            ad[i, j] = ad[i + 3, j + 3] = skew(w)[i, j]
            ad[i, j + 3] = skew(v)[i, j]
    term, jr = mpmath.eye(6), mpmath.eye(6)
    for k in range(1, 80):
        term = term * (-ad) / (k + 1)
        jr += term
    inv = jr**-1
    return np.array([[float(inv[i, j]) for j in range(6)] for i in range(6)])


print("jaxlie", version("jaxlie"))
for theta in (1e-6, 1.26e-5, 1e-4, 1e-3):
    tangent = np.array([1.0, -0.5, 0.3, theta, 0.0, 0.0])
    got = np.asarray(jaxlie.SE3.exp(jnp.asarray(tangent)).jlog())
    exact = exact_jlog(tangent)
    err = np.abs(got - exact)
    i = np.unravel_index(err.argmax(), err.shape)
    print(f"θ = {theta:g}: entry {tuple(int(k) for k in i)} is {got[i]:.6g}, exact {exact[i]:.6g}; "
          f"largest absolute error {err.max():.2g}, relative to the largest entry {err.max() / np.abs(exact).max():.2g}")
