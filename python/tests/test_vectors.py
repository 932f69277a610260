"""The package against Kirchhoff's reference vectors (`proofs-tests/vectors`), the vectors'
freshness, and the conformance runner (`proofs-tests/conformance`, `docs/conformance.md`)."""

from __future__ import annotations

import math
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CONFORMANCE = ROOT / "proofs-tests" / "conformance"
sys.path.insert(0, str(CONFORMANCE))

from adapters.kirchhoff_adapter import functions  # noqa: E402
from vectors import Quantity, Skip, Vector, load  # noqa: E402

QUANTITIES = load()
FUNCTIONS = functions()
# what the package does not have: the closed-loop vector field (the crates' only)
NOT_PROVIDED = {(q.group, q.name) for q in QUANTITIES if q.name == "closed_loop"}


def test_the_package_provides_every_quantity_but_the_listed_ones() -> None:
    missing = {(q.group, q.name) for q in QUANTITIES if (q.group, q.name) not in FUNCTIONS}
    assert missing == NOT_PROVIDED
    assert len(QUANTITIES) - len(NOT_PROVIDED) >= 80


@pytest.mark.parametrize(
    "quantity",
    [q for q in QUANTITIES if (q.group, q.name) in FUNCTIONS],
    ids=lambda q: f"{q.family}-{q.group}-{q.name}",
)
def test_reference_vectors(quantity: Quantity) -> None:
    fn = FUNCTIONS[(quantity.group, quantity.name)]
    failures = []
    for v in quantity.vectors:
        try:
            got = fn(**v.inputs)
        except Skip as e:
            # only an inverse Jacobian at an angle within rounding of 2πk is refused
            assert "jacobian_inverse" in quantity.name and "2πk" in str(e), (v.why, e)
            continue
        err = quantity.error_ulps(v, got)
        if err > quantity.ulps["f64"]:
            failures.append(f"{v.why}: {err:.1f} ulps")
    assert not failures, "\n".join(failures)


def test_the_rule_is_exact() -> None:
    q = Quantity("SO2", "maps", "exp", ["u"], [0, 0], {"f64": 1.0, "f32": 1.0})
    third = Fraction(1, 3)
    v = Vector("a third", {"u": [0.0]}, [[third, Fraction(0)]], [1 / 3], [1 / 3])  # ulp 2^-54
    assert q.error_ulps(v, [1 / 3, 0.0]) <= 0.5
    assert q.passes(v, [math.nextafter(1 / 3, 1), 0.0])
    assert not q.passes(v, [math.nextafter(math.nextafter(1 / 3, 1), 1), 0.0])
    assert q.error_ulps(v, [float("nan"), 0.0]) == math.inf
    zero = Vector("exactly zero", {"u": [0.0]}, [[Fraction(0), Fraction(0)]], [0.0], [0.0])
    assert q.passes(zero, [0.0, -0.0]) and not q.passes(zero, [5e-324, 0.0])


def test_the_vectors_are_fresh() -> None:
    """Regenerating the vectors gives the files in the repository, byte for byte."""
    out = subprocess.run(
        [sys.executable, str(ROOT / "proofs-tests" / "vectors" / "generate.py"), "--check"],
        capture_output=True, text=True,
    )
    assert out.returncode == 0, out.stderr + out.stdout


def test_the_runner_writes_the_table(tmp_path: Path) -> None:
    table = tmp_path / "table.md"
    out = subprocess.run(
        [sys.executable, str(CONFORMANCE / "run.py"), "kirchhoff", "scipy", "--markdown", str(table)],
        capture_output=True, text=True,
    )
    assert out.returncode == 0, out.stderr
    text = table.read_text()
    assert "### kirchhoff (Python)" in text and "### scipy.spatial.transform" in text
    kirchhoff = text.split("### scipy")[0]
    rows = [line for line in kirchhoff.splitlines() if line.startswith("| SO3 |") or line.startswith("| SE3 |")]
    assert rows and all(line.split("|")[4].strip() == "0" for line in rows), kirchhoff
