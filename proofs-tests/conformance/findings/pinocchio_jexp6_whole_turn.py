"""Pinocchio: Jexp6 is not finite at a rotation angle of 2π

`pin.Jexp6(m)` at `m = (0, 0, 0, 2π, 0, 0)` (linear first) has nine non-finite entries, where
the Jacobian is finite (largest entry 1; it is its inverse that is singular at whole turns).
`pin.Jexp3` at the same angle is finite. `Jexp6` builds its coupling block from `Jexp3` and the
coefficients of `Jlog6`, `beta = 1/θ² - sin θ/(2θ(1 - cos θ))` and `beta_dot_over_theta`, which
are infinite at a whole turn (where `Jlog6` is): at exactly 2π, `1/(2(1 - cos θ))` is `1/0` and
the product is not finite. The coupling block in the forward coefficients
(`(1 - cos θ)/θ²`, `(θ - sin θ)/θ³` and the fifth-order ones of Barfoot's `Q`) is finite at every
angle. The exact value is the series Σₖ (-ad_u)ᵏ/(k+1)! in
60-digit arithmetic (mpmath).

Upstream: none found.

Reproduce: pip install pin mpmath; python pinocchio_jexp6_whole_turn.py
"""

from importlib.metadata import version

import mpmath
import numpy as np
import pinocchio as pin

mpmath.mp.dps = 60

print("pinocchio", version("pin"))
u = np.array([0.0, 0.0, 0.0, 2 * np.pi, 0.0, 0.0])
j = pin.Jexp6(pin.Motion(u))
print("Jexp6 finite:", bool(np.isfinite(j).all()), "; non-finite entries:", int((~np.isfinite(j)).sum()))
print("Jexp3 finite:", bool(np.isfinite(pin.Jexp3(u[3:])).all()))
ad = mpmath.zeros(6, 6)
ad[1, 2], ad[2, 1], ad[4, 5], ad[5, 4] = -u[3], u[3], -u[3], u[3]
term, jr = mpmath.eye(6), mpmath.eye(6)
for k in range(1, 200):
    term = term * (-ad) / (k + 1)
    jr += term
print("exact J_r: finite, largest entry", float(max(abs(x) for x in jr)))
