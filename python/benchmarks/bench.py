"""Speed of the Python package against its peers, measured side by side in one run.

    RAYON_NUM_THREADS=1 python python/benchmarks/bench.py [--n 1000000] [--rust]

Best of 5 per entry, in ns per element on arrays of N elements (float64). Peers: scipy's
``Rotation`` and jaxlie (jit, CPU, float64), when installed. With ``--rust``, the Rust lanes
benchmark of the generated controller (``cargo bench -p kirchhoff-generated``) runs too, for the
batched controller's comparison. The batch environment is measured with every core (unset
``RAYON_NUM_THREADS`` for that line to mean what it says).
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Callable

import numpy as np

import kirchhoff as k
from kirchhoff import generated as g

ROOT = Path(__file__).resolve().parents[2]


def best(f: Callable[[], Any], repeat: int = 5) -> float:
    f()
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def row(name: str, n: int, ours: float, peers: dict[str, float | None]) -> None:
    per = lambda s: f"{s / n * 1e9:9.1f}"  # noqa: E731
    cells = "".join(f" {per(v) if v is not None else '        -'} |" for v in peers.values())
    best_peer = min((v for v in peers.values() if v is not None), default=None)
    ratio = f"{ours / best_peer:6.2f}" if best_peer else "     -"
    print(f"| {name:<22} | {per(ours)} |{cells} {ratio} |")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--rust", action="store_true", help="also run the Rust lanes benchmark")
    a = ap.parse_args()
    n = a.n
    rng = np.random.default_rng(0)
    w = rng.normal(size=(n, 3))
    xi = rng.normal(size=(n, 6))
    pts = rng.normal(size=(n, 3))

    try:
        from scipy.spatial.transform import Rotation
    except ImportError:
        Rotation = None  # type: ignore[assignment,misc]
    try:
        import jax

        jax.config.update("jax_enable_x64", True)
        jax.config.update("jax_platforms", "cpu")
        import jaxlie
    except ImportError:
        jax = None  # type: ignore[assignment]

    r, s = k.SO3.exp(w), k.SO3.exp(w[::-1].copy())
    pose, pose2 = k.SE3.exp(xi), k.SE3.exp(xi[::-1].copy())
    peers: dict[str, dict[str, float | None]] = {}
    if Rotation is not None:
        sr, ss = Rotation.from_rotvec(w), Rotation.from_rotvec(w[::-1].copy())
        peers["scipy"] = {
            "SO3 exp": best(lambda: Rotation.from_rotvec(w)),
            "SO3 log": best(lambda: sr.as_rotvec()),
            "SO3 compose": best(lambda: sr * ss),
            "SO3 act": best(lambda: sr.apply(pts)),
            "SE3 exp": None,
            "SE3 compose": None,
        }
    if jax is not None:
        jw, jxi, jpts = jax.numpy.asarray(w), jax.numpy.asarray(xi), jax.numpy.asarray(pts)
        exp3 = jax.jit(jax.vmap(jaxlie.SO3.exp))
        exp6 = jax.jit(jax.vmap(jaxlie.SE3.exp))
        jr, js = exp3(jw), exp3(jw[::-1])
        jp, jq = exp6(jxi), exp6(jxi[::-1])
        log3 = jax.jit(jax.vmap(lambda x: x.log()))
        mul3 = jax.jit(jax.vmap(lambda x, y: x @ y))
        act3 = jax.jit(jax.vmap(lambda x, p: x @ p))
        mul6 = jax.jit(jax.vmap(lambda x, y: x @ y))
        block = lambda x: jax.block_until_ready(x)  # noqa: E731
        peers["jaxlie"] = {
            "SO3 exp": best(lambda: block(exp3(jw))),
            "SO3 log": best(lambda: block(log3(jr))),
            "SO3 compose": best(lambda: block(mul3(jr, js).wxyz)),
            "SO3 act": best(lambda: block(act3(jr, jpts))),
            "SE3 exp": best(lambda: block(exp6(jxi).wxyz_xyz)),
            "SE3 compose": best(lambda: block(mul6(jp, jq).wxyz_xyz)),
        }
    ours = {
        "SO3 exp": best(lambda: k.SO3.exp(w)),
        "SO3 log": best(lambda: r.log()),
        "SO3 compose": best(lambda: r @ s),
        "SO3 act": best(lambda: r.act(pts)),
        "SE3 exp": best(lambda: k.SE3.exp(xi)),
        "SE3 compose": best(lambda: pose @ pose2),
    }
    threads = os.environ.get("RAYON_NUM_THREADS", "all")
    names = list(peers)
    print(f"N = {n}, threads = {threads}, ns per element, best of 5\n")
    print(f"| operation              | kirchhoff |{''.join(f' {p:>8} |' for p in names)} ratio to the best peer |")
    print(f"| --- | ---: |{' ---: |' * len(names)} ---: |")
    for op, t in ours.items():
        row(op, n, t, {p: peers[p][op] for p in names})

    # the call overhead: one element per call
    one = w[0]
    reps = 20000
    t = best(lambda: [k.SO3.exp(one) for _ in range(reps)], repeat=3)
    r0 = r[0]
    t_log = best(lambda: [r0.log() for _ in range(reps)], repeat=3)
    t_mul = best(lambda: [r0 @ r0 for _ in range(reps)], repeat=3)
    print(f"\nper call, one element: SO3.exp {t / reps * 1e9:.0f} ns, X.log() {t_log / reps * 1e9:.0f} ns, X @ X {t_mul / reps * 1e9:.0f} ns")

    # the batched controller (generated: the scalar function, the default, and lanes of 4) on N
    # states, the constants given once
    tr = k.tracker()
    d = k.helix(rng.uniform(0, 30, size=n))
    x = d.pose.rplus(rng.normal(size=(n, 6)))
    p = d.P_d + rng.normal(size=(n, 6))
    fields = dict(
        q=x.rotation().as_quat(), x=x.translation(), pi=p[:, :3], p=p[:, 3:],
        q_d=d.pose.rotation().as_quat(), x_d=d.pose.translation(), pi_d=d.P_d[:, :3], p_d=d.P_d[:, 3:],
        tau_d=d.W_d[:, :3], f_d=d.W_d[:, 3:], i_inv=tr.inertia.inverse(), k_rp=np.full(3, 400.0),
        k_rd=np.eye(3) * 20, k_xp=np.eye(3) * 20, k_xd=np.eye(3) * 40,
    )
    storage = g.pack("control_law", **fields)
    tc = best(lambda: g.control_law(**fields))
    t4 = best(lambda: g.control_law(**fields, lanes=4))
    ts = best(lambda: g.control_law(storage))
    state = k.SE3Cotangent.from_parts(x, p)
    tg = best(lambda: tr.wrench(state, d.pose, d.P_d, d.W_d))
    per = lambda t: f"{t / n * 1e9:.1f}"  # noqa: E731
    print(
        f"controller on {n} states, ns per state: generated {per(tc)} (lanes=4: {per(t4)}; from packed storage: {per(ts)}), "
        f"generic SE3Tracker.wrench {per(tg)}"
    )
    if a.rust:
        out = subprocess.run(
            ["cargo", "bench", "-p", "kirchhoff-generated", "--bench", "generated", "--", "u per state, f64 lanes/L = 4"],
            cwd=ROOT, capture_output=True, text=True, check=True,
        ).stdout
        m = re.search(r"L = 4\s+time:\s+\[[^\]]*?([\d.]+) ns ([\d.]+) ns", out)
        if m:
            # criterion reports the time per call of 4 states
            print(f"Rust lanes benchmark (f64x4): {float(m.group(1)) / 4:.1f} ns per state")
        else:
            print(out[-2000:], file=sys.stderr)

    # the batch environment, every core
    env = k.BatchEnv(1024)
    env.reset()
    zero = np.zeros((1024, 6))
    steps = 200
    te = best(lambda: [env.step(zero) for _ in range(steps)], repeat=3)
    print(f"batch env, N = 1024, ideal plant: {1024 * steps / te:.3g} vehicle steps per second")


if __name__ == "__main__":
    main()
