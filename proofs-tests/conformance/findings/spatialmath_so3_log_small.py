"""spatialmath-python: SO3.log returns zero for rotations below about 1.5e-8 rad

`SO3.Exp(w).log(twist=True)` is `[0, 0, 0]` for every rotation angle below about 1.5e-8 rad (at
1e-8: `[0, 0, 0]`, exact `[1e-8, 0, 0]`; relative error 1, absolute 1e-8); at 2e-8 it is right.
`trlog` takes the angle as `acos((tr R - 1)/2)`, and below about 1.5e-8 the trace rounds to 3,
so the angle is 0 and the log is returned as zero. The skew part `(R - Rᵀ)/2` still holds the
rotation to full precision: `atan2(|(R - Rᵀ)^∨|/2, (tr R - 1)/2)` is exact at every angle. SE3
logs use the same `trlog`, so their translation comes back as `t` instead of `V⁻¹ t`. The exact
value is the log of the same matrix, `(R - Rᵀ)^∨ θ/(2 sin θ)` with `θ` from `atan2`, in 60-digit
arithmetic (mpmath).

Upstream: related, not the same: https://github.com/bdaiinstitute/spatialmath-python/pull/63,
https://github.com/bdaiinstitute/spatialmath-python/pull/86 and
https://github.com/bdaiinstitute/spatialmath-python/pull/208 (a division by zero and an acos
domain error near the identity).

Reproduce: pip install spatialmath-python mpmath; python spatialmath_so3_log_small.py
"""

from importlib.metadata import version

import mpmath
import numpy as np
import spatialmath as sm

mpmath.mp.dps = 60


def exact_log(r):
    s = [(r[2][1] - r[1][2]) / 2, (r[0][2] - r[2][0]) / 2, (r[1][0] - r[0][1]) / 2]
    s = [mpmath.mpf(x) for x in s]
    n = mpmath.sqrt(sum(x * x for x in s))
    c = (mpmath.mpf(r[0][0]) + mpmath.mpf(r[1][1]) + mpmath.mpf(r[2][2]) - 1) / 2
    t = mpmath.atan2(n, c)
    return [float(x * t / n) if n else 0.0 for x in s]


print("spatialmath-python", version("spatialmath-python"))
for theta in (1e-12, 1e-8, 2e-8):
    R = sm.SO3.Exp(np.array([theta, 0.0, 0.0]))
    got = R.log(twist=True).tolist()
    e = exact_log(R.A.tolist())
    err = max(abs(g - x) for g, x in zip(got, e))
    print(f"θ = {theta:g}: log {got}, exact {e}; absolute error {err:.2g}, relative {err / max(map(abs, e)):.2g}")
