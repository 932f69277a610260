"""The scan: the reference vectors' quantities on a dense, fixed grid of rotation angles
(`docs/conformance.md`, "The scan").

The fixed vectors sample a few points on each side of each switch point; the worst errors of a
library can fall between them. The scan sweeps the angle instead:

- from 1e-300 to 1e-13 by decades (by twenty decades below 1e-20), then 16 points a decade from
  1e-12 to 1e-1;
- through every switch point known to be used by a library in the table, on both sides of it at
  relative distances from 2⁻⁴⁰ to 10 %;
- π − m·10⁻ᵏ (m = 1, 3; k = 1 … 16), f64's π and the next f64 above it;
- 2π ± 10⁻ᵏ (k = 1 … 15) and 2π, and a few large angles (up to 1e5);

each along a random or an axis-aligned direction (they alternate), with translations and momenta
whose magnitudes cycle from 1e-8 to 1e8. Each scan point is a vector in the files' own schema
(`kirchhoff-vectors/1`), made by the generator's own code (`proofs-tests/vectors/generate.py`:
34 digits, the same tolerance rule), with the point's angle added as `angle`. The grid and the
seed are fixed, so the scan is the same on every run; it is written to a folder and reused while
the generator and this file are unchanged.

    python proofs-tests/conformance/scan.py [--out DIR] [--processes N]   # build (or reuse) it
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import multiprocessing
import os
import random
import sys
import time
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "vectors"))

import generate as gen  # noqa: E402

ROOT = HERE.parent.parent
DEFAULT_OUT = ROOT / "target" / "conformance-scan"
SEED = 20261225
PI = math.pi
EPS = 2.0**-52

# switch points in θ: Kirchhoff's own (the generator's list) and those of the other libraries'
# series (powers of ε, and the round numbers their sources use)
SWITCH_POINTS = sorted(set(gen.SWITCHES.values()) | {
    EPS ** (1 / 2), EPS ** (1 / 3), EPS ** (1 / 4), EPS ** (1 / 5), EPS ** (1 / 6), EPS ** (1 / 8),
    1e-12, 1e-8, 1e-7, 1e-4, 2.5e-3, 3.2e-3, 0.1,
    2.0,  # Kirchhoff's coefficient derivatives (the cotangent Jacobians), `DERIVATIVE_SWITCH`
})
# Kirchhoff's own switch points (the only ones the minimal grid goes through)
OWN_SWITCH_POINTS = sorted(set(v for k, v in gen.SWITCHES.items() if k.startswith("Kirchhoff")) | {2.0})

# how densely each job is scanned: (points a decade from 1e-12 to 1e-1, the switch points, the
# relative distances from each, the multipliers m of π − m·10⁻ᵏ, the largest k of 2π ± 10⁻ᵏ)
GRIDS = {
    "full": (16, SWITCH_POINTS, (2.0**-40, 1e-9, 1e-6, 1e-3, 1e-2, 0.1), (1, 3), 15),
    "medium": (4, SWITCH_POINTS, (2.0**-40, 1e-6, 1e-2), (1, 3), 15),
    "coarse": (2, SWITCH_POINTS, (2.0**-40,), (1,), 8),
    "minimal": (1, OWN_SWITCH_POINTS, (2.0**-40,), (1,), 4),
}


def angles(grid: str = "full") -> list[float]:
    """The grid, sorted, every angle once."""
    per_decade, switches, sides, ms, turn = GRIDS[grid]
    out = [0.0]
    out += [10.0**-k for k in range(300, 20, -20)]
    out += [10.0**-k for k in range(20, 12, -1)]
    out += [10.0 ** (x / per_decade) for x in range(-12 * per_decade, -per_decade + 1)]
    for s in switches:
        out += [s * (1 + d * r) for r in sides for d in (-1, 1)]
    out += [PI - m * 10.0**-k for k in range(1, 17) for m in ms]
    out += [PI, math.nextafter(PI, 4.0)]
    out += [2 * PI + d * 10.0**-k for k in range(1, turn + 1) for d in (-1, 1)] + [2 * PI]
    out += [1.0, 2.0, 4.0, 10.0, 100.0, 1e3, 1e5]
    return sorted({x for x in out if 0 <= x})


def near_whole_turn(t: float) -> bool:
    """Within 1e-3 of 2πk, k ≠ 0, where the inverse Jacobians are unbounded."""
    k = round(t / (2 * PI))
    return k != 0 and abs(t - 2 * PI * k) < 1e-3


AXES = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [math.sqrt(0.5), math.sqrt(0.5), 0.0]]
MAGNITUDES = [1.0, 1e-8, 1e8, 1e3, 1e-3]


def point(i: int, rng: random.Random, n: int) -> list[float]:
    """A translation or momentum of `n` numbers, its magnitude cycling with `i`."""
    s = MAGNITUDES[i % len(MAGNITUDES)]
    return [s * rng.uniform(-1, 1) for _ in range(n)]


def direction(i: int, rng: random.Random) -> tuple[str, list[float]]:
    if i % 2:
        return "axis", AXES[(i // 2) % len(AXES)]
    while True:
        v = [rng.gauss(0, 1) for _ in range(3)]
        r = math.sqrt(sum(x * x for x in v))
        if r > 0.1:
            return "random axis", [x / r for x in v]


def twist(g, i, t, axis, rng):
    if g.name == "SO2":
        return [t if i % 4 < 2 else -t]
    if g.name == "SE2":
        return [t if i % 4 < 2 else -t] + point(i, rng, 2)
    w = [t * a for a in axis]
    return w if g.name == "SO3" else w + point(i, rng, 3)


def element(g, i, t, axis, rng):
    if g.name in ("SO2", "SE2"):
        s = 1 if i % 4 < 2 else -1
        c = [math.cos(t), s * math.sin(t)]
        return c if g.name == "SO2" else c + point(i, rng, 2)
    q = gen.quat_of(t, axis)
    return q if g.name == "SO3" else q + point(i, rng, 3)


def matrix(g, i, t, axis, rng):
    m = gen.rotation_f64(t, axis)
    return m if g.name == "SO3" else m + point(i, rng, 3)


def jobs() -> list[tuple[str, str]]:
    """`(group, family)`: the maps and Jacobians of every group and cotangent group, and the
    trackers (the other families are polynomial in their inputs: no switch points)."""
    out = []
    for g in gen.GROUPS:
        out += [(g.name, "maps"), (g.name, "jacobians")]
        out += [(g.name + "Cotangent", "maps"), (g.name + "Cotangent", "jacobians")]
    out += [(n, "tracker") for n in ("SE3", "SO3", "SE2")]
    heavy = ["SE3Cotangent", "SE2Cotangent", "SO3Cotangent", "SE3"]
    return sorted(out, key=lambda j: (j[1] != "jacobians", heavy.index(j[0]) if j[0] in heavy else 9))


def grid_of(group: str, family: str) -> str:
    """The grid of a job: the slow references (the 6×6 and 12×12 Jacobian series, the trackers at
    high precision) take coarser ones. The trackers have no switch points (their potential is
    polynomial in the rotation matrix); the cotangent Jacobians are Kirchhoff's alone, so they go
    through Kirchhoff's switch points only."""
    grids = {
        ("SE3Cotangent", "jacobians"): "minimal", ("SE3", "tracker"): "minimal",
        ("SE2Cotangent", "jacobians"): "coarse", ("SO3Cotangent", "jacobians"): "coarse",
        ("SE3", "jacobians"): "coarse", ("SO3", "tracker"): "coarse", ("SE2", "tracker"): "coarse",
        ("SE3Cotangent", "maps"): "medium", ("SE2Cotangent", "maps"): "medium",
    }
    return grids.get((group, family), "full")


def build_job(job) -> tuple[str, str]:
    group, family = job
    rng = random.Random(SEED ^ zlib.crc32(f"{group}/{family}".encode()))
    gen.RNG = rng
    grid = angles(grid_of(group, family))
    if family == "tracker":
        g = {"SE3": gen.SE3(), "SO3": gen.SO3(), "SE2": gen.SE2()}[group]
        qs = gen.tracker_quantities(g)
        names = gen.TRACKER_INPUTS[g.name]
        template = dict(gen.tracker_cases(g)[1][1])
        identity = element(g, 0, 0.0, AXES[0], rng)
        if g.name != "SO3":
            identity = identity[: len(identity) - (g.dim - g.blocks[0])] + [0.0] * (g.dim - g.blocks[0])
        for i, t in enumerate(grid):
            why, axis = direction(i, rng)
            d = dict(template)
            d["x"] = element(g, i, t, axis, rng)
            d["x_d"] = identity
            d["p"], d["p_d"] = point(i, rng, g.dim), point(i, rng, g.dim)
            for q in qs:
                q.add(f"attitude error θ = {t!r}, {why}", *[d[k] for k in names])
                q.vectors[-1]["angle"] = t
        meta = gen.meta(g.name, "tracker", g)
        return f"tracker/{gen.slug(g.name)}.json", gen.dump(meta, qs)
    cot = group.endswith("Cotangent")
    base = next(g for g in gen.GROUPS if g.name == group.removesuffix("Cotangent"))
    g = gen.Cotangent(base) if cot else base
    files = gen.cotangent_files(g) if cot else gen.group_files(base)
    qs = files[family]
    for i, t in enumerate(grid):
        why, axis = direction(i, rng)
        label = f"θ = {t!r}, {why}"
        for q in qs:
            if "jacobian_inverse" in q.name and near_whole_turn(t):
                continue
            if q.name == "exp" or "jacobian" in q.name:
                u = twist(base, i, t, axis, rng)
                args = [u + point(i + 1, rng, base.dim)] if cot else [u]
            elif q.name == "log":
                x = element(base, i, t, axis, rng)
                args = [x + point(i + 1, rng, base.dim)] if cot else [x]
            elif q.name == "log_from_matrix":
                args = [matrix(base, i, t, axis, rng)]
            else:
                continue
            q.add(label, *args)
            q.vectors[-1]["angle"] = t
    qs = [q for q in qs if q.vectors]
    return f"{gen.slug(g.name)}/{family}.json", gen.dump(gen.meta(g.name, family, g), qs)


def fingerprint() -> str:
    """What the scan depends on: this file and the generator."""
    h = hashlib.sha256()
    for p in (Path(__file__).resolve(), HERE.parent / "vectors" / "generate.py"):
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


def build(out: Path = DEFAULT_OUT, processes: int | None = None, quiet: bool = False) -> Path:
    """The scan's folder of vector files (built, or reused if its fingerprint matches)."""
    folder = out / "vectors"
    stamp = out / "fingerprint"
    key = fingerprint()
    if stamp.exists() and stamp.read_text() == key:
        return folder
    todo = jobs()
    tmp = out / "vectors.partial"
    tmp.mkdir(parents=True, exist_ok=True)
    start = time.monotonic()
    with multiprocessing.Pool(processes or os.cpu_count()) as pool:
        for done, (rel, text) in enumerate(pool.imap_unordered(build_job, todo), 1):
            path = tmp / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
            if not quiet:
                print(f"  scan {done}/{len(todo)}, {time.monotonic() - start:.0f} s: {rel}", file=sys.stderr, flush=True)
    if folder.exists():
        for p in sorted(folder.rglob("*"), reverse=True):
            p.unlink() if p.is_file() else p.rmdir()
        folder.rmdir()
    tmp.rename(folder)
    stamp.write_text(key)
    return folder


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    ap.add_argument("--processes", type=int)
    a = ap.parse_args()
    folder = build(a.out, a.processes)
    n = sum(p.read_text(encoding="utf-8").count('"expected"') for p in folder.rglob("*.json"))
    print(f"{folder}: {len(list(folder.rglob('*.json')))} files, {n} scan points, grids of {', '.join(f'{len(angles(k))} ({k})' for k in GRIDS)} angles")


if __name__ == "__main__":
    main()
