"""SciPy: RigidTransform.from_exp_coords loses two digits just above θ = 1e-3

`RigidTransform.from_exp_coords` computes the translation's coefficients `k1 = (1 - cos θ)/θ²`
and `k2 = (θ - sin θ)/θ³` by their series below θ = 1e-3 and by these closed forms above, which
cancel there (`k1` loses about 4e-10 relative, `k2` 1e-9). At θ = 1.001e-3 and v = (1, 1, 1) the
translation is off by 4.7e-14 (about 200 ulps; 4.7e-14 relative), at 1.5e-3 by 2.8e-14, at
2.4e-3 by 4.9e-15; from about 5e-3 it is right to a few ulps. Below 1e-3 it is right to rounding.
The error stays far below 1e-9 relative. `(1 - cos θ)/θ² = 2 sin²(θ/2)/θ²` has no cancellation,
and the series of `k2` with a few more terms is exact to rounding up to θ ≈ 1. The exact value is `V(ω) v` from the
closed form in 60-digit arithmetic (mpmath).

Upstream: none found.

Reproduce: pip install scipy mpmath; python scipy_rigidtransform_exp.py
"""

import mpmath
import numpy as np
import scipy
from scipy.spatial.transform import RigidTransform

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


print("scipy", scipy.__version__)
for theta in (0.999e-3, 1.001e-3, 1.5e-3, 2.4e-3, 5e-3):
    got = RigidTransform.from_exp_coords(np.array([theta, 0.0, 0.0, 1.0, 1.0, 1.0])).translation.tolist()
    e = exact_translation([theta, 0.0, 0.0], [1.0, 1.0, 1.0])
    err = max(abs(g - x) for g, x in zip(got, e))
    print(f"θ = {theta:g}: translation {got}, exact {e}; absolute error {err:.2g}, relative {err / max(map(abs, e)):.2g}")
