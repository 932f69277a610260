"""Checks Lie-group libraries against Kirchhoff's reference vectors (`docs/conformance.md`).

    python proofs-tests/conformance/run.py                       # every adapter that imports
    python proofs-tests/conformance/run.py scipy jaxlie          # some
    python proofs-tests/conformance/run.py --markdown table.md   # and write the table

Prints, per library and quantity, the vectors checked, how many fail the tolerance, the worst
error in ulps of the stated scale, and the first failing input. Exits 0 whatever the libraries
score (a finding is not a failure of the runner), and 1 if an adapter named on the command line
cannot be loaded.
"""

from __future__ import annotations

import argparse
import importlib
import json
import math
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from vectors import Skip, load  # noqa: E402

ADAPTERS = ["kirchhoff", "scipy", "jaxlie", "pinocchio", "spatialmath", "pytransform3d", "sophuspy"]


def fmt_ulps(x: float) -> str:
    if math.isinf(x):
        return "∞"
    if x >= 1e6:
        return f"{x:.1e}"
    return f"{x:.1f}" if x < 100 else f"{x:.0f}"


def run_adapter(name, quantities, precision="f64", crashed=()):
    """Rows `(group, quantity, checked, failed, worst, first failure, tolerance)` of one adapter;
    `crashed` names the vectors `(group, quantity, why)` that crashed the process before, counted
    as failures. Before each call the vector is named on stderr, so a crash can be placed."""
    mod = importlib.import_module(f"adapters.{name}_adapter")
    functions = mod.functions()
    rows = []
    for q in quantities:
        fn = functions.get((q.group, q.name))
        if fn is None:
            continue
        failed, worst, first, skipped, why_skipped = 0, 0.0, "", 0, ""
        vectors = [v for v in q.vectors if v.applies(precision)]
        for v in vectors:
            if (q.group, q.name, v.why) in crashed:
                err, note = math.inf, "crashed the process"
            else:
                print(f"at\t{q.group}\t{q.name}\t{v.why}", file=sys.stderr, flush=True)
                try:
                    got = fn(**v.inputs)
                    err = q.error_ulps(v, got, precision)
                    note = ""
                except Skip as e:
                    skipped += 1
                    why_skipped = str(e)
                    continue
                except Exception as e:  # an adapter's library refusing an input is a finding
                    err, note = math.inf, f"raised {type(e).__name__}: {str(e).splitlines()[0][:80] if str(e) else ''}"
            worst = max(worst, err)
            if err > q.ulps[precision]:
                failed += 1
                if not first:
                    first = f"{v.why}" + (f" ({note})" if note else f" ({fmt_ulps(err)} ulps)")
        if skipped:
            first += f"{'; ' if first else ''}{skipped} skipped: {why_skipped}"
        rows.append((q.group, q.name, len(vectors) - skipped, failed, worst, first, q.ulps[precision]))
    return mod.NAME, mod.version(), rows


def run_isolated(name, python=sys.executable):
    """[`run_adapter`] in a child process, again after each crash with the crashing vector
    counted as failed; raises ImportError if the adapter cannot be loaded."""
    crashed: list[tuple[str, str, str]] = []
    while True:
        child = subprocess.run(
            [python, __file__, "--child", name, json.dumps(crashed)],
            capture_output=True, text=True,
        )
        if child.returncode == 3:
            raise ImportError(child.stdout.strip().splitlines()[-1] if child.stdout.strip() else name)
        if child.returncode == 0:
            out = json.loads(child.stdout)
            return out["name"], out["version"], [tuple(r) for r in out["rows"]]
        at = [line.split("\t")[1:] for line in child.stderr.splitlines() if line.startswith("at\t")]
        if not at or tuple(at[-1]) in crashed:
            raise RuntimeError(f"{name} exited with {child.returncode}:\n{child.stderr[-2000:]}")
        crashed.append(tuple(at[-1]))


def child(name, crashed):
    try:
        importlib.import_module(f"adapters.{name}_adapter")
    except ImportError as e:
        print(f"{e}")
        sys.exit(3)
    n, version, rows = run_adapter(name, load(), crashed={tuple(c) for c in crashed})
    rows = [(g, q, c, f, (None if math.isinf(w) else w), first, tol) for g, q, c, f, w, first, tol in rows]
    print(json.dumps({"name": n, "version": version, "rows": rows}))


def markdown(results) -> str:
    lines = []
    for name, version, rows in results:
        lines.append(f"### {name} {version}\n")
        lines.append("| group | quantity | vectors | failing | worst (ulps) | tolerance | first failing input |")
        lines.append("| --- | --- | ---: | ---: | ---: | ---: | --- |")
        for g, q, n, f, w, first, tol in rows:
            lines.append(f"| {g} | {q} | {n} | {f} | {fmt_ulps(w)} | {tol:g} | {first} |")
        lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("libraries", nargs="*", help=f"adapters to run (default: {', '.join(ADAPTERS)})")
    ap.add_argument("--markdown", type=Path, help="write the table here")
    ap.add_argument("--python-for", action="append", default=[], metavar="LIBRARY=PYTHON",
                    help="run an adapter under another interpreter (sophuspy 1.2 needs numpy < 2)")
    ap.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        return child(a.child[0], json.loads(a.child[1]))
    pythons = dict(p.split("=", 1) for p in a.python_for)
    named = bool(a.libraries)
    results, missing = [], []
    for name in a.libraries or ADAPTERS:
        try:
            n, version, rows = run_isolated(name, pythons.get(name, sys.executable))
        except ImportError as e:
            missing.append((name, str(e)))
            continue
        rows = [(g, q, c, f, math.inf if w is None else w, first, tol) for g, q, c, f, w, first, tol in rows]
        results.append((n, version, rows))
    for name, version, rows in results:
        print(f"{name} {version}")
        for g, q, n, f, w, first, tol in rows:
            print(f"  {g:14} {q:24} {n:4} vectors  {f:4} failing  worst {fmt_ulps(w):>8} ulps  {first}")
    for name, why in missing:
        print(f"{name}: not installed ({why})")
    if a.markdown:
        text = markdown(results)
        if missing:
            text += "\nNot installed: " + ", ".join(f"{n} ({w})" for n, w in missing) + "\n"
        a.markdown.write_text(text, encoding="utf-8")
    sys.exit(1 if named and missing else 0)


if __name__ == "__main__":
    main()
