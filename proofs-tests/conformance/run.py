"""Checks Lie-group libraries against Kirchhoff's reference vectors (`docs/conformance.md`).

    python proofs-tests/conformance/run.py                       # every adapter that imports
    python proofs-tests/conformance/run.py scipy jaxlie          # some
    python proofs-tests/conformance/run.py --markdown table.md   # and write the table
    python proofs-tests/conformance/run.py --scan                # the dense scan (scan.py)

Prints, per library and quantity, the vectors checked, how many fail the tolerance, the worst
error in ulps of the stated scale, the worst relative error and the first failing input. With
`--scan` the inputs are the scan's (built by scan.py, or reused), each worst error is given with
its angle, the angles at which the relative error is 1e-9 or more are listed as a range, and
Kirchhoff's Rust crates and generated Rust and C are measured too (through their cargo tests,
which record what they computed). Exits 0 whatever the other libraries score (a finding is not
a failure of the runner); 1 if an adapter named on the command line cannot be loaded, or, with
`--scan`, if any of Kirchhoff's implementations is outside its tolerance anywhere on the scan.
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


PRACTICAL = 1e-9  # the relative error at and above which an error matters in practice


def where(v) -> str:
    """A vector's input as the report names it: a scan point's angle, a fixed vector's reason."""
    return f"θ = {v.angle:.6g}" if v.angle is not None else v.why


def regions(marks):
    """The maximal runs of consecutive angles (in order, over the points scanned) that are all
    marked, as `[first, last]`: where the error is at or above `PRACTICAL`, region by region."""
    out = []
    previous = False
    for angle, marked in sorted(marks):
        if marked and previous:
            out[-1][1] = angle
        elif marked:
            out.append([angle, angle])
        previous = marked
    return out


def measure(quantities, value_of, precision="f64", crashed=()):
    """One row per quantity an implementation provides: `value_of(q)` is `None` for a quantity it
    lacks, else a function of a vector's inputs (raising `Skip` outside its domain). A row has
    the vectors checked and failing, the worst error in ulps and the first failing input (the
    fixed vectors' report), and the worst relative and absolute errors with their inputs and
    the angles at which the relative error is at least `PRACTICAL` (the scan's). `crashed`
    names the vectors `(group, quantity, why)` that crashed the process before, counted as
    failures. Before each call the vector is named on stderr, so that a crash can be placed."""
    rows = []
    for q in quantities:
        fn = value_of(q)
        if fn is None:
            continue
        row = {"group": q.group, "quantity": q.name, "checked": 0, "failed": 0, "worst": 0.0, "first": "",
               "tolerance": q.ulps[precision], "rel": 0.0, "rel_at": "", "abs": 0.0, "abs_at": "",
               "over": 0, "over_regions": [], "skipped": 0, "why_skipped": "", "precision": precision}
        marks = []  # (angle, relative error ≥ PRACTICAL) of each scan point
        for v in (v for v in q.vectors if v.applies(precision)):
            if (q.group, q.name, v.why) in crashed:
                err, rel, ab, note = math.inf, math.inf, math.inf, "crashed the process"
            else:
                print(f"at\t{q.group}\t{q.name}\t{v.why}", file=sys.stderr, flush=True)
                try:
                    got = fn(**v.inputs)
                    (err, rel, ab), note = q.errors(v, got, precision), ""
                except Skip as e:
                    row["skipped"] += 1
                    row["why_skipped"] = str(e)
                    continue
                except Exception as e:  # an adapter's library refusing an input is a finding
                    text = str(e).splitlines()[0][:80] if str(e) else ""
                    err, rel, ab, note = math.inf, math.inf, math.inf, f"raised {type(e).__name__}: {text}"
            row["checked"] += 1
            row["worst"] = max(row["worst"], err)
            if rel > row["rel"] or not row["rel_at"]:
                row["rel"], row["rel_at"] = rel, where(v)
            if ab > row["abs"] or not row["abs_at"]:
                row["abs"], row["abs_at"] = ab, where(v)
            # the practical threshold is an f64 one: an f32 result is 1e-7 relative at best
            over = precision == "f64" and rel >= PRACTICAL
            if over:
                row["over"] += 1
            if v.angle is not None:
                marks.append((v.angle, over))
            if err > q.ulps[precision]:
                row["failed"] += 1
                if not row["first"]:
                    row["first"] = f"{v.why}" + (f" ({note})" if note else f" ({fmt_ulps(err)} ulps)")
        if row["skipped"]:
            row["first"] += f"{'; ' if row['first'] else ''}{row['skipped']} skipped: {row['why_skipped']}"
        row["over_regions"] = regions(marks)
        rows.append(row)
    return rows


def run_adapter(name, quantities, precision="f64", crashed=()):
    """`(name, version, rows)` of one adapter (rows as [`measure`] makes them)."""
    mod = importlib.import_module(f"adapters.{name}_adapter")
    functions = mod.functions()
    rows = measure(quantities, lambda q: functions.get((q.group, q.name)), precision, crashed)
    return mod.NAME, mod.version(), rows


def run_isolated(name, python=sys.executable, folder=None):
    """[`run_adapter`] in a child process, again after each crash with the crashing vector
    counted as failed; raises ImportError if the adapter cannot be loaded."""
    crashed: list[tuple[str, str, str]] = []
    while True:
        child = subprocess.run(
            [python, __file__, "--child", name, json.dumps(crashed)] + (["--folder", str(folder)] if folder else []),
            capture_output=True, text=True,
        )
        if child.returncode == 3:
            raise ImportError(child.stdout.strip().splitlines()[-1] if child.stdout.strip() else name)
        if child.returncode == 0:
            out = json.loads(child.stdout.strip().splitlines()[-1])
            return out["name"], out["version"], out["rows"]
        at = [line.split("\t")[1:] for line in child.stderr.splitlines() if line.startswith("at\t")]
        if not at or tuple(at[-1]) in crashed:
            raise RuntimeError(f"{name} exited with {child.returncode}:\n{child.stderr[-2000:]}")
        crashed.append(tuple(at[-1]))


def child(name, crashed, folder=None):
    try:
        importlib.import_module(f"adapters.{name}_adapter")
    except ImportError as e:
        print(f"{e}")
        sys.exit(3)
    quantities = load(folder) if folder else load()
    n, version, rows = run_adapter(name, quantities, crashed={tuple(c) for c in crashed})
    print(json.dumps({"name": n, "version": version, "rows": rows}))


def fmt_err(x: float) -> str:
    return "∞" if math.isinf(x) else ("0" if x == 0 else f"{x:.1e}")


def over_range(row) -> str:
    """Where the relative error is at least `PRACTICAL`: its regions of angles (each listed when
    there are at most three, else their span and number) and the count of points."""
    if row.get("precision") == "f32":
        return "not judged (an f64 threshold)"
    if not row["over"]:
        return "nowhere"
    spans = row["over_regions"]

    def span(a, b):
        return f"{a:.3g}" if a == b else f"{a:.3g} to {b:.3g}"

    if not spans:
        where = ""
    elif len(spans) <= 3:
        where = "θ in " + "; ".join(span(a, b) for a, b in spans) + ", "
    else:
        where = f"θ from {spans[0][0]:.3g} to {spans[-1][1]:.3g} in {len(spans)} regions, "
    return f"{where}{row['over']} of {row['checked']} points"


def markdown(results, scan=False) -> str:
    lines = []
    for name, version, rows in results:
        lines.append(f"### {name} {version}\n")
        if scan:
            lines.append("| group | quantity | points | failing | worst (ulps) | tolerance | worst relative | at | "
                         "worst absolute | at | relative ≥ 1e-9 |")
            lines.append("| --- | --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | --- | --- |")
            for r in rows:
                lines.append(f"| {r['group']} | {r['quantity']} | {r['checked']} | {r['failed']} | {fmt_ulps(r['worst'])} | "
                             f"{r['tolerance']:g} | {fmt_err(r['rel'])} | {r['rel_at']} | {fmt_err(r['abs'])} | "
                             f"{r['abs_at']} | {over_range(r)} |")
        else:
            lines.append("| group | quantity | vectors | failing | worst (ulps) | worst relative | tolerance | first failing input |")
            lines.append("| --- | --- | ---: | ---: | ---: | ---: | ---: | --- |")
            for r in rows:
                lines.append(f"| {r['group']} | {r['quantity']} | {r['checked']} | {r['failed']} | {fmt_ulps(r['worst'])} | "
                             f"{fmt_err(r['rel'])} | {r['tolerance']:g} | {r['first']} |")
        lines.append("")
    return "\n".join(lines)


def print_rows(name, version, rows, scan=False):
    print(f"{name} {version}")
    for r in rows:
        line = (f"  {r['group']:14} {r['quantity']:24} {r['checked']:5} {'points' if scan else 'vectors'}  "
                f"{r['failed']:4} failing  worst {fmt_ulps(r['worst']):>8} ulps, {fmt_err(r['rel']):>7} relative")
        if scan:
            line += f" ({r['rel_at']}), {fmt_err(r['abs'])} absolute ({r['abs_at']}); ≥ 1e-9 relative: {over_range(r)}"
        else:
            line += f"  {r['first']}"
        print(line, flush=True)


RUST_TESTS = [
    # (what it checks, the cargo test command's arguments)
    ("Kirchhoff's crates (kirchhoff-lie, kirchhoff-dynamics)",
     ["-p", "kirchhoff-proofs", "--test", "proofs", "vectors::reference_vectors"]),
    ("Kirchhoff's generated Rust and C (the trackers)",
     ["-p", "kirchhoff-generated", "--test", "generated", "pass_the_tracker_vectors"]),
]
RECORDS = {
    "crates-f64": ("kirchhoff-lie and kirchhoff-dynamics (Rust, f64)", "f64"),
    "crates-f32": ("kirchhoff-lie and kirchhoff-dynamics (Rust, f32)", "f32"),
    "generated-rust-f64": ("kirchhoff-generated (Rust, f64)", "f64"),
    "generated-rust-f32": ("kirchhoff-generated (Rust, f32)", "f32"),
    "generated-c-f64": ("kirchhoff-generated (C, f64)", "f64"),
    "generated-c-f32": ("kirchhoff-generated (C, f32)", "f32"),
}


def run_rust(folder: Path, quantities) -> list:
    """Kirchhoff's Rust tests on the vectors of `folder`, each writing what the crates and the
    generated code gave; `(name, version, rows)` per implementation, measured here the same way
    as the Python libraries."""
    import os
    import tempfile

    root = Path(__file__).resolve().parents[2]
    record = Path(tempfile.mkdtemp(prefix="kirchhoff-scan-record-"))
    env = dict(os.environ, KIRCHHOFF_VECTORS=str(folder), KIRCHHOFF_VECTORS_RECORD=str(record))
    for what, args in RUST_TESTS:
        print(f"running {what}: cargo test {' '.join(args)}", file=sys.stderr, flush=True)
        # a failing check fails the test; its values are recorded all the same and measured below
        subprocess.run(["cargo", "test", "--locked", *args, "--", "--nocapture"], cwd=root, env=env,
                       stdout=subprocess.DEVNULL)
    version = subprocess.run(["cargo", "pkgid", "-p", "kirchhoff-lie"], cwd=root, capture_output=True,
                             text=True).stdout.strip().rsplit("@", 1)[-1] or "?"
    results = []
    for key, (name, precision) in RECORDS.items():
        path = record / f"{key}.jsonl"
        if not path.exists():
            results.append((name, version, None))
            continue
        got = {}
        for line in path.read_text(encoding="utf-8").splitlines():
            r = json.loads(line)
            got[(r["group"], r["quantity"], r["why"])] = [math.nan if x is None else x for x in r["got"]]

        def value_of(q, got=got):
            if not any(k[0] == q.group and k[1] == q.name for k in got):
                return None
            # the recorded value of the vector with these inputs
            by_inputs = {json.dumps(v.inputs, sort_keys=True): v.why for v in q.vectors}

            def recorded(**inputs):
                key = (q.group, q.name, by_inputs[json.dumps(inputs, sort_keys=True)])
                if key not in got:
                    # the cargo test never reached this vector (a test that stopped early, or
                    # one that samples): counted as failing, and said so
                    raise LookupError("not recorded by the cargo test")
                return got[key]

            return recorded

        results.append((name, version, measure(quantities, value_of, precision)))
    return results


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("libraries", nargs="*", help=f"adapters to run (default: {', '.join(ADAPTERS)})")
    ap.add_argument("--markdown", type=Path, help="write the table here")
    ap.add_argument("--python-for", action="append", default=[], metavar="LIBRARY=PYTHON",
                    help="run an adapter under another interpreter (sophuspy 1.2 needs numpy < 2)")
    ap.add_argument("--scan", action="store_true",
                    help="the dense scan (scan.py) instead of the fixed vectors, Kirchhoff's Rust included")
    ap.add_argument("--no-rust", action="store_true", help="with --scan: leave out Kirchhoff's Rust")
    ap.add_argument("--processes", type=int, help="with --scan: processes that build it")
    ap.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    ap.add_argument("--folder", type=Path, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        return child(a.child[0], json.loads(a.child[1]), a.folder)
    folder = None
    if a.scan:
        import scan

        folder = scan.build(processes=a.processes)
    pythons = dict(p.split("=", 1) for p in a.python_for)
    named = bool(a.libraries)
    results, missing = [], []
    for name in a.libraries or ADAPTERS:
        try:
            n, version, rows = run_isolated(name, pythons.get(name, sys.executable), folder)
        except ImportError as e:
            missing.append((name, str(e)))
            continue
        results.append((n, version, rows))
        print_rows(n, version, rows, a.scan)
    kirchhoff_failed = [r for n, _, rows in results if n.startswith("kirchhoff") for r in rows if r["failed"]]
    if a.scan and not a.no_rust:
        for n, version, rows in run_rust(folder, load(folder)):
            if rows is None:
                print(f"{n}: no values were recorded (the test did not build or run)")
                kirchhoff_failed.append({"group": n, "quantity": "all"})
                continue
            results.append((n, version, rows))
            print_rows(n, version, rows, True)
            kirchhoff_failed += [r for r in rows if r["failed"]]
    for name, why in missing:
        print(f"{name}: not installed ({why})")
    if a.markdown:
        text = markdown(results, a.scan)
        if missing:
            text += "\nNot installed: " + ", ".join(f"{n} ({w})" for n, w in missing) + "\n"
        a.markdown.write_text(text, encoding="utf-8")
    if a.scan and kirchhoff_failed:
        print("Kirchhoff is outside its tolerance at: "
              + ", ".join(f"{r['group']} {r['quantity']}" for r in kirchhoff_failed), file=sys.stderr)
        sys.exit(1)
    sys.exit(1 if named and missing else 0)


if __name__ == "__main__":
    main()
