"""The conformance scan (`proofs-tests/conformance/scan.py`, `run.py --scan`): its grid, that
it is reproducible, that its report finds an error where there is one, and the package on a
small part of it."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CONFORMANCE = ROOT / "proofs-tests" / "conformance"
sys.path.insert(0, str(CONFORMANCE))

pytest.importorskip("mpmath")

import run  # noqa: E402
import scan  # noqa: E402
from adapters.kirchhoff_adapter import functions  # noqa: E402
from vectors import load  # noqa: E402

FEW = [0.0, 1e-300, 1e-12, 3e-9, 2.0**-30, 1e-4, 0.5, math.pi - 1e-9, math.pi]


def test_the_grid_goes_through_every_region() -> None:
    for grid in scan.GRIDS:
        a = scan.angles(grid)
        assert a == sorted(set(a)) and a[0] == 0.0
        assert 1e-300 in a and math.pi in a and math.nextafter(math.pi, 4.0) in a and 2 * math.pi in a
        turn = scan.GRIDS[grid][4]
        assert math.pi - 1e-16 in a and 2 * math.pi - 10.0**-turn in a and 1e5 in a
        for s in scan.GRIDS[grid][1]:
            assert s * (1 - 2.0**-40) in a and s * (1 + 2.0**-40) in a, s
    assert set(scan.OWN_SWITCH_POINTS) <= set(scan.SWITCH_POINTS)
    full = scan.angles("full")
    decade = [x for x in full if 1e-6 <= x < 1e-5]
    assert len(decade) >= 16
    assert len(full) > 500


def small(monkeypatch, tmp_path: Path, jobs) -> Path:
    """A scan of `jobs` on the angles `FEW`, written as the scan writes its files."""
    monkeypatch.setattr(scan, "angles", lambda grid="full": FEW)
    folder = tmp_path / "vectors"
    for job in jobs:
        rel, text = scan.build_job(job)
        (folder / rel).parent.mkdir(parents=True, exist_ok=True)
        (folder / rel).write_text(text, encoding="utf-8")
    return folder


def test_a_scan_is_reproducible(monkeypatch) -> None:
    monkeypatch.setattr(scan, "angles", lambda grid="full": FEW[:4])
    first = scan.build_job(("SE3", "maps"))
    assert first == scan.build_job(("SE3", "maps"))
    data = json.loads(first[1])
    assert data["schema"] == "kirchhoff-vectors/1"
    assert [v["angle"] for v in data["quantities"]["exp"]["vectors"]] == FEW[:4]


def test_the_package_passes_a_small_scan_and_the_report_finds_a_wrong_log(monkeypatch, tmp_path: Path) -> None:
    folder = small(monkeypatch, tmp_path, [("SO3", "maps"), ("SO3Cotangent", "maps")])
    quantities = load(folder)
    fns = functions()
    rows = run.measure(quantities, lambda q: fns.get((q.group, q.name)))
    assert {(r["group"], r["quantity"]) for r in rows} >= {("SO3", "log"), ("SO3Cotangent", "exp")}
    for r in rows:
        assert r["failed"] == 0 and r["checked"] == len(FEW) and r["over"] == 0, r
        assert r["rel"] < 1e-14, r

    # a log that returns zero below 1e-8 rad, as one library in the table does
    def lossy(x):
        w = fns[("SO3", "log")](x)
        return [0.0, 0.0, 0.0] if math.sqrt(sum(a * a for a in w)) < 1e-8 else w

    (row,) = run.measure([q for q in quantities if (q.group, q.name) == ("SO3", "log")], lambda q: lossy)
    tiny = sorted(t for t in FEW if 0 < t < 1e-8)
    assert row["failed"] == len(tiny) and row["over"] == len(tiny)
    assert row["over_regions"] == [[tiny[0], tiny[-1]]] and row["rel"] == 1.0
    assert math.isclose(row["abs"], 3e-9, rel_tol=1e-6) and row["abs_at"] == "θ = 3e-09"
    assert run.over_range(row) == f"θ in 1e-300 to 3e-09, {len(tiny)} of {len(FEW)} points"


def test_regions_are_the_runs_of_marked_angles() -> None:
    marks = [(0.1, True), (0.0, False), (0.2, True), (0.3, False), (0.5, True), (0.4, False)]
    assert run.regions(marks) == [[0.1, 0.2], [0.5, 0.5]]
    assert run.regions([]) == [] and run.regions([(1.0, False)]) == []
