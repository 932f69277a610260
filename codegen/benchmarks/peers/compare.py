"""Kirchhoff against wrenfold and SymForce on the three functions of wrenfold's benchmarks.

Generates the peers' code from the declarations in gen_wrenfold.py and gen_symforce.py with
their own pip packages, builds Kirchhoff's generated C and Rust (`kirchhoff-codegen-benchmarks`)
and the handwritten C++ (handwritten.h) into one harness, and reports, on the same inputs:
operation counts, time per call (the minimum over rounds of interleaved calls) and the error
of every output against an mpmath evaluation (1000 random inputs and the edge cases).

Run it with `bash codegen/benchmarks/peers/run.sh` (which makes the virtual environment).
"""
import argparse
import json
import math
import pathlib
import random
import re
import subprocess
import sys
import time

import mpmath as mp

from projection import opencv_project

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[2]
EPS = 2.0**-52
# the largest normwise error of a Kirchhoff output, in units of EPS, the run accepts
BOUND = 16.0
CARGO = ["--manifest-path", "codegen/benchmarks/Cargo.toml", "--target-dir", "target/peers/cargo"]
FUNCTIONS = ("quat_interpolation", "imu_integration", "rolling_shutter_camera")

# ----------------------------------------------------------------------------------------------
# the reference: the same math in mpmath, Jacobians by central differences in the tangent


def qmul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def qconj(a):
    return (-a[0], -a[1], -a[2], a[3])


def qexp(w):
    t = mp.sqrt(w[0]**2 + w[1]**2 + w[2]**2)
    if t == 0:
        return (mp.mpf(0), mp.mpf(0), mp.mpf(0), mp.mpf(1))
    k = mp.sin(t / 2) / t
    return (w[0] * k, w[1] * k, w[2] * k, mp.cos(t / 2))


def qlog(q):
    if q[3] < 0:
        q = tuple(-x for x in q)
    n = mp.sqrt(q[0]**2 + q[1]**2 + q[2]**2)
    if n == 0:
        return (mp.mpf(0),) * 3
    k = 2 * mp.atan2(n, q[3]) / n
    return (q[0] * k, q[1] * k, q[2] * k)


def qmatrix(q):
    x, y, z, w = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def mv(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def mtv(m, v):
    return [sum(m[k][i] * v[k] for k in range(3)) for i in range(3)]


def ref_quat(x):
    q0, q1, alpha = x[0:4], x[4:8], x[8]
    w = qlog(qmul(qconj(q0), q1))
    return [("q", qmul(q0, qexp([alpha * c for c in w])))]


def ref_imu(x):
    r, p, v, bg, ba, om, ac, dt = x[0:4], x[4:7], x[7:10], x[10:13], x[13:16], x[16:19], \
        x[19:22], x[22]
    dr = qexp([(om[i] - bg[i]) * dt for i in range(3)])
    a = mv(qmatrix(r), [ac[i] - ba[i] for i in range(3)])
    h = abs(dt) * dt / 2
    pk = [p[i] + v[i] * dt + a[i] * h for i in range(3)]
    vk = [v[i] + a[i] * dt for i in range(3)]
    return [("q", qmul(r, dr)), ("v", pk), ("v", vk)]


def ref_camera(x):
    rwi, twi, ric, tic, om, vel, pw, t, cam = x[0:4], x[4:7], x[7:11], x[11:14], x[14:17], \
        x[17:20], x[20:23], x[23], x[24:33]
    rrow = qmul(rwi, qexp([om[i] * t for i in range(3)]))
    trow = [twi[i] + vel[i] * t for i in range(3)]
    rcam = qmul(rrow, ric)
    tcam = [trow[i] + c for i, c in enumerate(mv(qmatrix(rrow), tic))]
    p = mtv(qmatrix(rcam), [pw[i] - tcam[i] for i in range(3)])
    return [("v", opencv_project(p, cam, lambda u, v: [u, v]))]


# each function: its reference, its arguments (name, entries, kind) and those the Jacobian
# is taken in
SPECS = {
    "quat_interpolation": (ref_quat, [("q0", 4, "q"), ("q1", 4, "q"), ("alpha", 1, "s")],
                           ["q0", "q1"]),
    "imu_integration": (ref_imu, [("r", 4, "q"), ("p", 3, "v"), ("v", 3, "v"), ("bg", 3, "v"),
                                  ("ba", 3, "v"), ("w", 3, "v"), ("a", 3, "v"), ("dt", 1, "s")],
                        ["r", "p", "v", "bg", "ba", "w", "a"]),
    "rolling_shutter_camera": (ref_camera, [("rwi", 4, "q"), ("twi", 3, "v"), ("ric", 4, "q"),
                                            ("tic", 3, "v"), ("w", 3, "v"), ("vel", 3, "v"),
                                            ("pw", 3, "v"), ("t", 1, "s"), ("cam", 9, "v")],
                               ["rwi", "twi", "ric", "tic", "w", "vel", "pw"]),
}


def flat_value(parts):
    out = []
    for _, v in parts:
        out.extend(v)
    return out


def reference(name, x):
    """The value and the row-major Jacobian at x, to about 30 digits."""
    f, args, wrt = SPECS[name]
    with mp.workdps(50):
        xs = [mp.mpf(v) for v in x]
        base = f(xs)
        h = mp.mpf(10)**-20
        columns = []
        at = {}
        k = 0
        for a, n, kind in args:
            at[a] = (k, n, kind)
            k += n
        for a in wrt:
            k, n, kind = at[a]
            for j in range(3 if kind == "q" else n):
                def moved(s):
                    y = list(xs)
                    if kind == "q":
                        e = [0, 0, 0]
                        e[j] = s
                        y[k:k + 4] = qmul(tuple(xs[k:k + 4]), qexp(e))
                    else:
                        y[k + j] += s
                    return f(y)
                plus, minus = moved(h), moved(-h)
                col = []
                for (kind_o, b), (_, p), (_, m) in zip(base, plus, minus):
                    if kind_o == "q":
                        lp = qlog(qmul(qconj(b), p))
                        lm = qlog(qmul(qconj(b), m))
                        col.extend((lp[i] - lm[i]) / (2 * h) for i in range(3))
                    else:
                        col.extend((p[i] - m[i]) / (2 * h) for i in range(len(b)))
                columns.append(col)
        rows = len(columns[0])
        jac = [columns[c][r] for r in range(rows) for c in range(len(columns))]
        return [float(v) for v in flat_value(base)], [float(v) for v in jac]


# ----------------------------------------------------------------------------------------------
# inputs


def unit_quaternion(rng):
    q = [rng.gauss(0, 1) for _ in range(4)]
    n = math.sqrt(sum(v * v for v in q))
    return [v / n for v in q]


def rotate_by(q, w):
    """q ⊗ exp(w) in floats (for building inputs only)."""
    with mp.workdps(30):
        r = qmul([mp.mpf(v) for v in q], qexp([mp.mpf(v) for v in w]))
        return [float(v) for v in r]


def axis(rng):
    a = [rng.gauss(0, 1) for _ in range(3)]
    n = math.sqrt(sum(v * v for v in a))
    return [v / n for v in a]


def quat_case(rng, kind=None):
    q0 = unit_quaternion(rng)
    alpha = rng.random()
    if kind is None:
        return q0 + unit_quaternion(rng) + [alpha]
    ax = axis(rng)
    angle, alpha = {"same": (0.0, 0.4), "near 0": (1e-9, 0.4), "near pi": (math.pi - 1e-6, 0.4),
                    "alpha 0": (1.0, 0.0), "alpha 1": (1.0, 1.0)}[kind]
    return q0 + rotate_by(q0, [angle * a for a in ax]) + [alpha]


def imu_case(rng, kind=None):
    r = unit_quaternion(rng)
    g = lambda s: [rng.gauss(0, s) for _ in range(3)]  # noqa: E731
    bg, w = g(0.01), g(1.0)
    if kind == "no rotation":
        w = list(bg)
    elif kind == "near 0":
        w = [bg[i] + 1e-7 * a for i, a in enumerate(axis(rng))]
    elif kind == "near pi":
        w = [bg[i] + (math.pi - 1e-6) / 0.005 * a for i, a in enumerate(axis(rng))]
    return r + g(1.0) + g(1.0) + bg + g(0.05) + w + g(3.0) + [0.005]


def camera_case(rng, kind=None):
    rwi, ric = unit_quaternion(rng), unit_quaternion(rng)
    g = lambda s: [rng.gauss(0, s) for _ in range(3)]  # noqa: E731
    twi, tic, w, vel = g(1.0), g(0.1), g(0.5), g(1.0)
    t = rng.uniform(-0.02, 0.02)
    if kind == "no rotation":
        w = [0.0, 0.0, 0.0]
    elif kind == "row 0":
        t = 0.0
    cam = [400 + 50 * rng.random(), 400 + 50 * rng.random(), 320, 240, 0.05 * rng.gauss(0, 1),
           0.01 * rng.gauss(0, 1), 0.001 * rng.gauss(0, 1), 0.001 * rng.gauss(0, 1),
           0.001 * rng.gauss(0, 1)]
    # a point in front of the camera at the row's time
    pc = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(2, 10)]
    with mp.workdps(30):
        xs = [mp.mpf(v) for v in rwi + twi + ric + tic + w + vel]
        rrow = qmul(xs[0:4], qexp([xs[14 + i] * t for i in range(3)]))
        trow = [xs[4 + i] + xs[17 + i] * t for i in range(3)]
        rcam = qmul(rrow, xs[7:11])
        tcam = [trow[i] + c for i, c in enumerate(mv(qmatrix(rrow), xs[11:14]))]
        pw = [float(tcam[i] + c) for i, c in enumerate(mv(qmatrix(rcam), pc))]
    return rwi + twi + ric + tic + w + vel + pw + [t] + cam


MAKE = {"quat_interpolation": (quat_case, ["same", "near 0", "near pi", "alpha 0", "alpha 1"]),
        "imu_integration": (imu_case, ["no rotation", "near 0", "near pi"]),
        "rolling_shutter_camera": (camera_case, ["no rotation", "row 0"])}

# ----------------------------------------------------------------------------------------------
# building


def run(cmd, **kw):
    print("+", " ".join(str(c) for c in cmd), flush=True)
    return subprocess.run(cmd, check=True, **kw)


def build(work):
    run([sys.executable, HERE / "gen_wrenfold.py", work])
    run([sys.executable, HERE / "gen_symforce.py", work], stdout=subprocess.DEVNULL)
    msgs = subprocess.run(
        ["cargo", "build", "--release", *CARGO, "--message-format=json-render-diagnostics"],
        cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True).stdout
    out_dir = None
    for line in msgs.splitlines():
        m = json.loads(line)
        if m.get("reason") == "build-script-executed" and "codegen/benchmarks" in m["package_id"]:
            out_dir = pathlib.Path(m["out_dir"])
    lib = ROOT / "target" / "peers" / "cargo" / "release" / "libkirchhoff_codegen_benchmarks.a"
    flags = ["-O2", "-ffp-contract=off"]
    run(["gcc", *flags, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-c", out_dir / "benchmarks_f64.c", "-o", work / "k.o"])
    run(["g++", *flags, "-std=c++17", "-I/usr/include/eigen3", f"-I{work}", f"-I{out_dir}",
         f"-I{HERE}", HERE / "harness.cc", work / "k.o", lib, "-lm", "-lpthread", "-ldl",
         "-o", work / "harness"])
    return out_dir


def kirchhoff_ops(out_dir):
    """Each function's count from the generated C's docs: the worst path's, and the path of
    ordinary inputs (the `ops` binary of the crate)."""
    text = (out_dir / "benchmarks_f64.h").read_text()
    worst = {}
    for name in FUNCTIONS:
        m = re.search(rf"benchmarks_f64_{name}\(", text)
        doc = text[:m.start()].rsplit("/*", 1)[1]
        worst[name] = int(re.search(r"Operations: (\d+)", doc).group(1))
    typical = json.loads(subprocess.run(
        ["cargo", "run", "-q", "--release", *CARGO, "--bin", "kirchhoff-benchmark-ops"], cwd=ROOT, check=True, stdout=subprocess.PIPE,
        text=True).stdout)
    return worst, typical


def peer_ops(work):
    ops = {}
    for name in FUNCTIONS:
        wf = (work / f"wf_{name}.h").read_text()
        ops[("wrenfold", name)] = int(re.search(r"// total: (\d+)", wf).group(1))
        for m, label in (("chain", "symforce chain"), ("first_order", "symforce first-order")):
            sf = (work / f"sf_{name}_{m}.h").read_text()
            ops[(label, name)] = int(re.search(r"// Total ops: (\d+)", sf).group(1))
    return ops


# ----------------------------------------------------------------------------------------------


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--work", type=pathlib.Path, default=ROOT / "target" / "peers")
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--rounds", type=int, default=30)
    a = ap.parse_args()
    a.work.mkdir(parents=True, exist_ok=True)
    out_dir = build(a.work)
    rng = random.Random(20261224)
    cases = []
    for name in FUNCTIONS:
        make, edges = MAKE[name]
        cases += [(name, "random", make(rng)) for _ in range(a.samples)]
        for e in edges:
            cases += [(name, e, make(rng, e)) for _ in range(5)]
    with open(a.work / "inputs.txt", "w") as f:
        for name, _, x in cases:
            f.write(name + " " + " ".join(float.hex(float(v)) for v in x) + "\n")
    res = run([a.work / "harness", a.work / "inputs.txt", a.work / "outputs.txt",
               str(a.rounds)], stdout=subprocess.PIPE, text=True).stdout
    times = {}
    for line in res.splitlines():
        _, name, impl, ns = line.split("\t")
        times[(impl, name)] = float(ns)
    # accuracy: per implementation and function, the largest normwise relative error of the
    # value and of the Jacobian, over the random inputs and over the edge cases
    rows = [line.split("\t") for line in (a.work / "outputs.txt").read_text().splitlines()]
    n_value = {"quat_interpolation": 4, "imu_integration": 10, "rolling_shutter_camera": 2}
    err = {}
    refs = {}
    t1 = time.time()
    for i, (name, kind, x) in enumerate(cases):
        refs[i] = reference(name, x)
    print(f"mpmath reference: {time.time() - t1:.0f} s", flush=True)
    impls_per = {}
    for fname, label, _ in rows:
        if label not in impls_per.setdefault(fname, []):
            impls_per[fname].append(label)
    k = 0
    for i, (name, kind, x) in enumerate(cases):
        value, jac = refs[i]
        for label in impls_per[name]:
            fname, got_label, data = rows[k]
            k += 1
            assert (fname, got_label) == (name, label), (fname, got_label, name, label)
            got = [float.fromhex(v) for v in data.split()]
            nv = n_value[name]
            for part, ref, g in (("value", value, got[:nv]), ("jacobian", jac, got[nv:])):
                scale = max(abs(v) for v in ref)
                e = max(abs(p - q) for p, q in zip(g, ref)) / scale / EPS
                if not math.isfinite(e):
                    e = math.inf
                key = (label, name, part, "random" if kind == "random" else "edge")
                err[key] = max(err.get(key, 0.0), e)
    worst, typical = kirchhoff_ops(out_dir)
    ops = peer_ops(a.work)
    lines = ["| function | implementation | operations | time per call (ns) | value error, "
             "random / edge (ε) | Jacobian error, random / edge (ε) |",
             "| --- | --- | ---: | ---: | ---: | ---: |"]
    for name in FUNCTIONS:
        for impl in impls_per[name]:
            if impl.startswith("kirchhoff"):
                o = f"{typical[name]} ({worst[name]} worst path)"
            elif impl == "handwritten":
                o = "—"
            else:
                o = str(ops[(impl, name)])
            ev = [err.get((impl, name, "value", s), math.nan) for s in ("random", "edge")]
            ej = [err.get((impl, name, "jacobian", s), math.nan) for s in ("random", "edge")]
            lines.append(f"| `{name}` | {impl} | {o} | {times[(impl, name)]:.1f} | "
                         f"{ev[0]:.1f} / {ev[1]:.1f} | {ej[0]:.1f} / {ej[1]:.1f} |")
    report = "\n".join(lines)
    (a.work / "report.md").write_text(report + "\n")
    print(report)
    # the stated accuracy of Kirchhoff's generated code: a few ulps, edge cases included
    bad = [(k, e) for k, e in err.items() if k[0].startswith("kirchhoff") and not e <= BOUND]
    for (impl, name, part, where), e in bad:
        print(f"{impl} {name} {part} ({where}): {e:.1f} ε, above {BOUND} ε", file=sys.stderr)
    if bad:
        sys.exit(1)


if __name__ == "__main__":
    main()
