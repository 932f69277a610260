"""Speed of the Python package against its peers, measured side by side in one run.

    RAYON_NUM_THREADS=1 python python/benchmarks/bench.py [--n 10000 1000000] [--rust]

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


def ratio_cell(ours: float, peers: dict[str, float | None]) -> str:
    best_peer = min((v for v in peers.values() if v is not None), default=None)
    return f"{ours / best_peer:.2f}" if best_peer else "-"


def operations(n: int, rng: np.random.Generator, Rotation: Any, RigidTransform: Any, jax: Any, jaxlie: Any) -> dict[str, dict[str, Callable[[], Any] | None]]:
    """Each batched group operation of N elements, as ``{name: {implementation: call}}``, on
    the same inputs for every implementation (``None`` where the peer has no such operation)."""
    w = rng.normal(size=(n, 3))
    xi = rng.normal(size=(n, 6))
    pts = rng.normal(size=(n, 3))
    angles = rng.uniform(-3.0, 3.0, size=(n, 3)) * np.array([1.0, 0.5, 1.0])
    r, s = k.SO3.exp(w), k.SO3.exp(w[::-1].copy())
    q, m = r.as_quat(), r.as_matrix()
    pose, pose2 = k.SE3.exp(xi), k.SE3.exp(xi[::-1].copy())
    ops: dict[str, dict[str, Callable[[], Any] | None]] = {
        "SO3 exp": {"kirchhoff": lambda: k.SO3.exp(w)},
        "SO3 log": {"kirchhoff": lambda: r.log()},
        "SO3 compose": {"kirchhoff": lambda: r @ s},
        "SO3 act": {"kirchhoff": lambda: r.act(pts)},
        "SO3 inverse": {"kirchhoff": lambda: r.inverse()},
        "SO3 from_quat": {"kirchhoff": lambda: k.SO3.from_quat(q)},
        "SO3 as_quat": {"kirchhoff": lambda: r.as_quat()},
        "SO3 from_matrix": {"kirchhoff": lambda: k.SO3.from_matrix(m)},
        "SO3 as_matrix": {"kirchhoff": lambda: r.as_matrix()},
        "SO3 from_rotvec": {"kirchhoff": lambda: k.SO3.from_rotvec(w)},
        "SO3 as_rotvec": {"kirchhoff": lambda: r.as_rotvec()},
        "SO3 from_euler xyz": {"kirchhoff": lambda: k.SO3.from_euler("xyz", angles)},
        "SO3 as_euler xyz": {"kirchhoff": lambda: r.as_euler("xyz")},
        "SE3 exp": {"kirchhoff": lambda: k.SE3.exp(xi)},
        "SE3 log": {"kirchhoff": lambda: pose.log()},
        "SE3 compose": {"kirchhoff": lambda: pose @ pose2},
    }
    if Rotation is not None:
        sr, ss = Rotation.from_rotvec(w), Rotation.from_rotvec(w[::-1].copy())
        calls = {
            "SO3 exp": lambda: Rotation.from_rotvec(w),
            "SO3 log": lambda: sr.as_rotvec(),
            "SO3 compose": lambda: sr * ss,
            "SO3 act": lambda: sr.apply(pts),
            "SO3 inverse": lambda: sr.inv(),
            "SO3 from_quat": lambda: Rotation.from_quat(q),
            "SO3 as_quat": lambda: sr.as_quat(),
            "SO3 from_matrix": lambda: Rotation.from_matrix(m),
            "SO3 as_matrix": lambda: sr.as_matrix(),
            "SO3 from_rotvec": lambda: Rotation.from_rotvec(w),
            "SO3 as_rotvec": lambda: sr.as_rotvec(),
            "SO3 from_euler xyz": lambda: Rotation.from_euler("xyz", angles),
            "SO3 as_euler xyz": lambda: sr.as_euler("xyz"),
        }
        if RigidTransform is not None:
            # scipy's exponential coordinates are rotation first, as Kirchhoff's
            st, st2 = RigidTransform.from_exp_coords(xi), RigidTransform.from_exp_coords(xi[::-1].copy())
            calls["SE3 exp"] = lambda: RigidTransform.from_exp_coords(xi)
            calls["SE3 log"] = lambda: st.as_exp_coords()
            calls["SE3 compose"] = lambda: st * st2
        for name in ops:
            ops[name]["scipy"] = calls.get(name)
    if jax is not None:
        jnp = jax.numpy
        jw, jpts, jq, jm, ja = (jnp.asarray(a) for a in (w, pts, q, m, angles))
        # jaxlie's tangent is (v, ω): the same inputs, reordered
        jxi = jnp.asarray(np.concatenate([xi[:, 3:], xi[:, :3]], axis=1))
        exp3 = jax.jit(jax.vmap(jaxlie.SO3.exp))
        exp6 = jax.jit(jax.vmap(jaxlie.SE3.exp))
        jr, js = exp3(jw), exp3(jw[::-1])
        jp, jp2 = exp6(jxi), exp6(jxi[::-1])
        v = lambda f: jax.jit(jax.vmap(f))  # noqa: E731
        log, mul, act, inv = v(lambda x: x.log()), v(lambda x, y: x @ y), v(lambda x, p: x @ p), v(lambda x: x.inverse())
        fq, aq = v(jaxlie.SO3.from_quaternion_xyzw), v(lambda x: x.as_quaternion_xyzw())
        fm, am = v(jaxlie.SO3.from_matrix), v(lambda x: x.as_matrix())
        # jaxlie's roll, pitch, yaw is R_z(yaw) R_y(pitch) R_x(roll): scipy's extrinsic "xyz"
        fe = v(lambda a: jaxlie.SO3.from_rpy_radians(a[0], a[1], a[2]))
        ae = v(lambda x: jnp.stack(tuple(x.as_rpy_radians())))
        b = jax.block_until_ready
        calls = {
            "SO3 exp": lambda: b(exp3(jw).wxyz),
            "SO3 log": lambda: b(log(jr)),
            "SO3 compose": lambda: b(mul(jr, js).wxyz),
            "SO3 act": lambda: b(act(jr, jpts)),
            "SO3 inverse": lambda: b(inv(jr).wxyz),
            "SO3 from_quat": lambda: b(fq(jq).wxyz),
            "SO3 as_quat": lambda: b(aq(jr)),
            "SO3 from_matrix": lambda: b(fm(jm).wxyz),
            "SO3 as_matrix": lambda: b(am(jr)),
            "SO3 from_rotvec": lambda: b(exp3(jw).wxyz),
            "SO3 as_rotvec": lambda: b(log(jr)),
            "SO3 from_euler xyz": lambda: b(fe(ja).wxyz),
            "SO3 as_euler xyz": lambda: b(ae(jr)),
            "SE3 exp": lambda: b(exp6(jxi).wxyz_xyz),
            "SE3 log": lambda: b(log(jp)),
            "SE3 compose": lambda: b(mul(jp, jp2).wxyz_xyz),
        }
        for name in ops:
            ops[name]["jaxlie"] = calls.get(name)
    return ops


def groups_table(n: int, rng: np.random.Generator, *peers: Any) -> None:
    """The batched group operations on N elements, ns per element, best of 5."""
    ops = operations(n, rng, *peers)
    names = [p for p in ("scipy", "jaxlie") if any(p in o for o in ops.values())]
    threads = os.environ.get("RAYON_NUM_THREADS", "all")
    print(f"\nN = {n}, threads = {threads}, ns per element, best of 5\n")
    print(f"| operation | kirchhoff |{''.join(f' {p} |' for p in names)} ratio to the best peer |")
    print(f"| --- | ---: |{' ---: |' * len(names)} ---: |")
    for name, calls in ops.items():
        t = {impl: (best(f) if f is not None else None) for impl, f in calls.items()}
        ours = t.pop("kirchhoff")
        assert ours is not None
        cells = "".join(f" {t[p] / n * 1e9:.1f} |" if t.get(p) is not None else " - |" for p in names)
        print(f"| {name} | {ours / n * 1e9:.1f} |{cells} {ratio_cell(ours, t)} |", flush=True)


def single_calls(rng: np.random.Generator, *peers: Any) -> None:
    """The cost of one call on one element (the call overhead), ns per call, best of 3 runs of
    2000 calls."""
    ops = operations(1, rng, *peers)
    names = [p for p in ("scipy", "jaxlie") if any(p in o for o in ops.values())]
    reps = 2000
    print("\none element per call, ns per call, best of 3\n")
    print(f"| operation | kirchhoff |{''.join(f' {p} |' for p in names)} ratio to the best peer |")
    print(f"| --- | ---: |{' ---: |' * len(names)} ---: |")
    for name, calls in ops.items():
        t = {}
        for impl, f in calls.items():
            t[impl] = best(lambda f=f: [f() for _ in range(reps)], repeat=3) / reps if f is not None else None
        ours = t.pop("kirchhoff")
        assert ours is not None
        cells = "".join(f" {t[p] * 1e9:.0f} |" if t.get(p) is not None else " - |" for p in names)
        print(f"| {name} | {ours * 1e9:.0f} |{cells} {ratio_cell(ours, t)} |", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, nargs="+", default=[10_000, 1_000_000], help="batch sizes")
    ap.add_argument("--rust", action="store_true", help="also run the Rust lanes benchmark")
    a = ap.parse_args()
    sizes = a.n
    rng = np.random.default_rng(0)

    try:
        from scipy.spatial.transform import Rotation
    except ImportError:
        Rotation = None  # type: ignore[assignment,misc]
    try:
        from scipy.spatial.transform import RigidTransform
    except ImportError:
        RigidTransform = None  # type: ignore[assignment,misc]
    jaxlie: Any = None
    try:
        import jax

        jax.config.update("jax_enable_x64", True)
        jax.config.update("jax_platforms", "cpu")
        import jaxlie
    except ImportError:
        jax = None  # type: ignore[assignment]

    for n_ops in sizes:
        groups_table(n_ops, rng, Rotation, RigidTransform, jax, jaxlie)
    single_calls(rng, Rotation, RigidTransform, jax, jaxlie)

    n = sizes[-1]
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
