"""Pinocchio: Jexp6 and Jlog6 lose four to five digits just above θ = 1.22e-4

`pin.Jexp6(m)` (the right Jacobian of exp on SE(3)) and `pin.Jlog6` use the coefficients
`beta = 1/θ² - sin θ/(2θ(1 - cos θ))` (→ 1/12) and `beta_dot_over_theta = -2/θ⁴ + (1 + sin θ/θ)
/(2θ²(1 - cos θ))` (→ 1/360), which subtract terms of order 1/θ² and 1/θ⁴. Their Taylor branch
is taken only below `TaylorSeriesExpansion<double>::precision<3>()` = ε^(1/4) ≈ 1.22e-4, where
the second has lost all its digits. At θ = 1.26e-4 the relative error of `Jexp6` (largest entry
error over the largest entry) is 4.6e-5; it falls as the angle grows (1.4e-5 at 2e-4, 1.6e-8 at
1e-3, 1.2e-9 at 2.5e-3). `Jlog6(exp6(m))` is off by 1.1e-5 just above 1.22e-4, falling to 7.4e-9
at 2.4e-3, and right from 2.5e-3. Below the switch both are right to rounding. A series up to
θ ≈ 1 (or a switch placed for the 1/θ⁴ cancellation, ε^(1/8) or more) would keep them exact to
rounding. The exact value is the series J_r(u) = Σₖ (-ad_u)ᵏ/(k+1)! in 60-digit arithmetic
(mpmath), in Pinocchio's linear-first coordinates, and its inverse.

Upstream: related: https://github.com/stack-of-tasks/pinocchio/issues/581 made the Taylor
thresholds uniform (the ε^(1/4) above); the cancellation above them is not reported.

Reproduce: pip install pin mpmath; python pinocchio_jexp6_jlog6.py
"""

from importlib.metadata import version

import mpmath
import numpy as np
import pinocchio as pin

mpmath.mp.dps = 60


def exact_jr(u):
    v, w = [mpmath.mpf(x) for x in u[:3]], [mpmath.mpf(x) for x in u[3:]]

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
    return jr


def f64(m):
    return np.array([[float(m[i, j]) for j in range(6)] for i in range(6)])


print("pinocchio", version("pin"))
for theta in (1.2e-4, 1.26e-4, 2e-4, 1e-3, 2.4e-3, 2.5e-3):
    u = np.array([1.0, 1.0, 1.0, theta, 0.0, 0.0])
    jr = exact_jr(u)
    e, ei = f64(jr), f64(jr**-1)
    j = pin.Jexp6(pin.Motion(u))
    ji = pin.Jlog6(pin.exp6(pin.Motion(u)))
    rel = np.abs(j - e).max() / np.abs(e).max()
    rel_i = np.abs(ji - ei).max() / np.abs(ei).max()
    print(f"θ = {theta:g}: Jexp6 relative error {rel:.2g} (absolute {np.abs(j - e).max():.2g}), "
          f"Jlog6 {rel_i:.2g} (absolute {np.abs(ji - ei).max():.2g})")
