"""Pinocchio: exp6 loses two to three digits of the translation between θ = 1.22e-4 and 3e-3

`pin.exp6(m)` computes its translation's coefficients `(1 - cos θ)/θ²` and `(1 - sin θ/θ)/θ²`
by their series below `TaylorSeriesExpansion<double>::precision<3>()` = ε^(1/4) ≈ 1.22e-4 and by
subtraction above, where both still cancel: at θ = 3e-4 and v = (1, 1, 1) the translation is off
by 1.6e-13 (about 700 ulps; 1.6e-13 relative), at 1.25e-4 by 7.6e-14, at 1e-3 by 7.8e-15; from
about 3e-3 it is right to a few ulps. Below the switch it is right to rounding. The error stays
far below 1e-9 relative. `(1 - cos θ)/θ² = 2 sin²(θ/2)/θ²` has no cancellation, and a series for
`(1 - sin θ/θ)/θ²` up to θ ≈ 1 is exact to rounding. The exact value is `V(ω) v` from the
closed form in 60-digit arithmetic (mpmath).

Upstream: related: https://github.com/stack-of-tasks/pinocchio/issues/581 (the thresholds).

Reproduce: pip install pin mpmath; python pinocchio_exp6.py
"""

from importlib.metadata import version

import mpmath
import numpy as np
import pinocchio as pin

mpmath.mp.dps = 60


def exact_translation(w, v):
    """V(ω) v = v + ((1 - cos θ)/θ²) ω × v + ((θ - sin θ)/θ³) ω × (ω × v)."""
    w, v = [mpmath.mpf(x) for x in w], [mpmath.mpf(x) for x in v]
    t = mpmath.sqrt(sum(x * x for x in w))

    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    a, b = (1 - mpmath.cos(t)) / t**2, (t - mpmath.sin(t)) / t**3
    c1 = cross(w, v)
    c2 = cross(w, c1)
    return [float(v[i] + a * c1[i] + b * c2[i]) for i in range(3)]


print("pinocchio", version("pin"))
for theta in (1.2e-4, 1.25e-4, 3e-4, 1e-3, 3e-3):
    got = pin.exp6(pin.Motion(np.array([1.0, 1.0, 1.0, theta, 0.0, 0.0]))).translation.tolist()
    e = exact_translation([theta, 0.0, 0.0], [1.0, 1.0, 1.0])
    err = max(abs(g - x) for g, x in zip(got, e))
    print(f"θ = {theta:g}: translation {got}, exact {e}; absolute error {err:.2g}, relative {err / max(map(abs, e)):.2g}")
