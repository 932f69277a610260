"""jaxlie: SO3.log returns an angle of exactly π for rotations within about 1e-10 of π

`SO3.log` treats a quaternion whose `|w|` is below its epsilon as `w = 0`, so every rotation
within about 2e-10 rad of a half turn logs to the angle π exactly. At θ = π - 1e-10 the log is
`[3.141592653589793, 0, 0]` where the exact value is `[3.141592653489793, 0, 0]`: 1e-10 absolute,
3.2e-11 relative. The angle is exact as `2 atan2(|v|, w)` for every `w ≥ 0`, π included. The
exact value is the input angle: the quaternion below is rounded from `(sin(θ/2), 0, 0,
cos(θ/2))` and its own angle `2 atan2(|v|, w)` is computed in 60-digit arithmetic (mpmath).
Sophus' `SO3::log` (sophuspy 1.2.0) gives the same.

Upstream: none found in jaxlie's or Sophus' tracker.

Reproduce: pip install jaxlie mpmath; python jaxlie_so3_log_near_pi.py
"""

import jax

jax.config.update("jax_enable_x64", True)
import jax.numpy as jnp  # noqa: E402
import jaxlie  # noqa: E402
import mpmath  # noqa: E402
import numpy as np  # noqa: E402
from importlib.metadata import version  # noqa: E402

mpmath.mp.dps = 60
print("jaxlie", version("jaxlie"))
for gap in (1e-12, 1e-10, 1e-9):
    th = np.pi - gap
    q = [np.sin(th / 2), 0.0, 0.0, np.cos(th / 2)]  # x, y, z, w
    got = float(jaxlie.SO3.from_quaternion_xyzw(jnp.array(q)).log()[0])
    exact = float(2 * mpmath.atan2(mpmath.mpf(q[0]), mpmath.mpf(q[3])))
    print(f"π - {gap:g}: log {got!r}, exact {exact!r}; absolute error {abs(got - exact):.2g}, relative {abs(got - exact) / exact:.2g}")
