"""jaxlie: SE2.exp and SE2.log lose the translation's accuracy at small angles

`SE2.exp` forms `(1 - cos θ)/θ` by subtraction, which cancels at small angles: at θ = 1e-8 the
translation is `[1, 0]` where the exact value is `[1, 5e-9]` (5e-9 relative and absolute); the
error is 1e-9 relative or more from θ ≈ 2e-9 to 3e-8. `(1 - cos θ)/θ = 2 sin²(θ/2)/θ` has no
cancellation. `SE2.log` forms `(θ/2) cot(θ/2)` as `-(θ/2) sin θ/(cos θ - 1)`, whose
denominator cancels, and takes its Taylor branch only where `|cos θ - 1| < 1e-10` (θ < 1.4e-5):
at θ = 1.54e-5 the log's translation part is off by 2e-7 to 3e-7 relative, and by 1e-9 or more up to
θ ≈ 2.5e-4. Sophus' SE2 (sophuspy 1.2.0), from which this code is ported, gives the same values.
The exact values are `V(θ) v` with `V(θ) = [[sin θ/θ, -(1 - cos θ)/θ], [(1 - cos θ)/θ, sin θ/θ]]`
and `V(θ)⁻¹ t` at the log's angle `atan2(s, c)`, in 60-digit arithmetic (mpmath).

Upstream: none found in jaxlie's or Sophus' tracker.

Reproduce: pip install jaxlie mpmath; python jaxlie_se2_exp.py
"""

import jax

jax.config.update("jax_enable_x64", True)
import jax.numpy as jnp  # noqa: E402
import jaxlie  # noqa: E402
import mpmath  # noqa: E402
import numpy as np  # noqa: E402
from importlib.metadata import version  # noqa: E402

mpmath.mp.dps = 60


def exact(theta, v):
    t = mpmath.mpf(theta)
    a, b = mpmath.sin(t) / t, (1 - mpmath.cos(t)) / t
    return [float(a * v[0] - b * v[1]), float(b * v[0] + a * v[1])]


def exact_log(c, s, t):
    theta = mpmath.atan2(mpmath.mpf(s), mpmath.mpf(c))
    a, b = mpmath.sin(theta) / theta, (1 - mpmath.cos(theta)) / theta
    det = a * a + b * b
    return [float((a * t[0] + b * t[1]) / det), float((-b * t[0] + a * t[1]) / det)]


print("jaxlie", version("jaxlie"))
for theta in (1.54e-5, 1e-4):
    c, s, t = float(np.cos(theta)), float(np.sin(theta)), [1.0, 0.5]
    x = jaxlie.SE2.from_rotation_and_translation(jaxlie.SO2(jnp.array([c, s])), jnp.array(t))
    got = [float(v) for v in x.log()[:2]]
    e = exact_log(c, s, t)
    err = max(abs(g - v) for g, v in zip(got, e))
    print(f"log at θ = {theta:g}: translation part {got}, exact {e}; absolute error {err:.2g}, relative {err / max(map(abs, e)):.2g}")
for theta in (1e-8, 1e-6, 1e-4):
    v = [1.0, 0.0]
    got = [float(x) for x in jaxlie.SE2.exp(jnp.array([v[0], v[1], theta])).translation()]
    e = exact(theta, v)
    err = max(abs(g - x) for g, x in zip(got, e))
    print(f"θ = {theta:g}: translation {got}, exact {e}; absolute error {err:.2g}, relative {err / max(map(abs, e)):.2g}")
