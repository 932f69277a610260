"""The paper's scenario from Python: the BlueROV2 Heavy on the helix from a 4.8 rad attitude
error, simulated by Kirchhoff, plotted with matplotlib.

    python python/examples/paper.py [OUT.png]
"""

from __future__ import annotations

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import kirchhoff  # noqa: E402


def main(out: str) -> None:
    run = kirchhoff.simulate(kirchhoff.default_config("bluerov2-helix"))
    c = run.columns
    t = c["t"]
    x = np.stack([c["x1"], c["x2"], c["x3"]], axis=1)
    xd = np.stack([c["xd1"], c["xd2"], c["xd3"]], axis=1)
    r = np.stack([np.stack([c[f"R{i}{j}"] for j in (1, 2, 3)], axis=1) for i in (1, 2, 3)], axis=1)
    rd = np.stack([np.stack([c[f"Rd{i}{j}"] for j in (1, 2, 3)], axis=1) for i in (1, 2, 3)], axis=1)
    # the attitude error: the angle of R_dᵀ R, by the package's SO3
    attitude = np.linalg.norm((kirchhoff.SO3.from_matrix(rd).inverse() @ kirchhoff.SO3.from_matrix(r)).log(), axis=1)

    fig, ax = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    ax[0].plot(t, np.linalg.norm(x - xd, axis=1), label="position error (m)")
    ax[0].plot(t, attitude, label="attitude error (rad)")
    ax[0].legend()
    ax[1].semilogy(t, c["L"])
    ax[1].set_ylabel("L_E")
    for name in ("tau1", "tau2", "tau3", "f1", "f2", "f3"):
        ax[2].plot(t, c[name], label=name)
    ax[2].set_ylabel("wrench (N m, N)")
    ax[2].set_xlabel("t (s)")
    ax[2].legend(ncol=3)
    fig.suptitle("BlueROV2 Heavy tracking a helix (Hampsey et al., IFAC 2026)")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    s = run.summary
    print(f"{s['samples']} samples to t = {s['t_last']} s; L_E from {s['lyapunov_first']:.1f} to {s['lyapunov_last']:.2e}")
    print(f"final errors: position {s['final_position_error']:.2e} m, attitude {s['final_attitude_error']:.2e} rad; plot in {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "paper.png")
