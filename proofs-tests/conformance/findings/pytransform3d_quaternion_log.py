"""pytransform3d: compact_axis_angle_from_quaternion returns zero below θ ≈ 4.4e-16

`compact_axis_angle_from_quaternion(q)` is `[0, 0, 0]` for a rotation angle below about 4.4e-16
rad (|v| below machine epsilon): at θ = 4e-16 it returns `[0, 0, 0]` where the exact value is
`[4e-16, 0, 0]` (relative error 1, absolute 4e-16). The angle `2 atan2(|v|, w)` and the axis
`v/|v|` are exact to rounding for every nonzero `v`. `compact_axis_angle_from_matrix` is right
there (and down to 1e-155). The exact value is `2 atan2(|v|, w) v/|v|` of the same quaternion in
60-digit arithmetic (mpmath).

Upstream: none found.

Reproduce: pip install pytransform3d mpmath; python pytransform3d_quaternion_log.py
"""

from importlib.metadata import version

import mpmath
import numpy as np
import pytransform3d.rotations as pr

mpmath.mp.dps = 60


def exact(q):
    w, v = mpmath.mpf(q[0]), [mpmath.mpf(x) for x in q[1:]]
    n = mpmath.sqrt(sum(x * x for x in v))
    return [float(2 * mpmath.atan2(n, w) * x / n) for x in v]


print("pytransform3d", version("pytransform3d"))
for theta in (1e-15, 4e-16, 1e-16):
    q = pr.quaternion_from_compact_axis_angle(np.array([theta, 0.0, 0.0]))  # w, x, y, z
    got = pr.compact_axis_angle_from_quaternion(q).tolist()
    e = exact(q.tolist())
    err = max(abs(g - x) for g, x in zip(got, e))
    print(f"θ = {theta:g}: quaternion {q.tolist()}, log {got}, exact {e}; absolute error {err:.2g}, relative {err / max(map(abs, e)):.2g}")
