"""Sophus (sophuspy): SE3::exp drops or doubles the translation's first-order term below θ ≈ 1e-7

`SE3::exp` with a rotation angle θ between 1e-10 and about 1e-7 returns the translation `v`
itself, dropping the first-order term `½ ω × v` (at θ = 1e-8 and v = (1, 1, 1): `[1, 1, 1]`
where the exact value is `[1, 0.999999995, 1.000000005]`, 5e-9 absolute and relative). Below
θ = 1e-10 it doubles the term instead, as jaxlie does (`[1, 0.999999999999, 1.000000000001]` at
1e-12, exact `[1, 0.9999999999995, 1.0000000000005]`). Just above 1e-7 the closed form
`(1 - cos θ)/θ²` cancels (1.2e-10 relative at 3e-7). A series below θ ≈ 1e-3 for `V` (with
`½ ω^×` as its first-order term) would be exact to rounding. The exact value is `V(ω) v` from
its closed form in 60-digit arithmetic (mpmath). Checked with sophuspy 1.2.0 (Sophus' C++
through pybind11), which needs numpy < 2.

Upstream: https://github.com/strasdat/Sophus/issues/186 reports the `V = R` branch below ε
(the doubling), closed; the dropped term between 1e-10 and 1e-7 is not reported.

Reproduce: pip install "numpy<2" sophuspy mpmath; python sophuspy_se3_exp.py
"""

from importlib.metadata import version

import mpmath
import numpy as np
import sophuspy as sp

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


print("sophuspy", version("sophuspy"), "numpy", np.__version__)
for theta in (1e-12, 1e-9, 1e-8, 3e-7):
    w, v = [theta, 0.0, 0.0], [1.0, 1.0, 1.0]
    got = sp.SE3.exp(np.array(v + w)).matrix()[:3, 3].tolist()
    e = exact_translation(w, v)
    err = max(abs(g - x) for g, x in zip(got, e))
    print(f"θ = {theta:g}: translation {got}, exact {e}; absolute error {err:.2g}, relative {err / max(map(abs, e)):.2g}")
