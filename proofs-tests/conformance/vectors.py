"""Kirchhoff's reference vectors and their tolerance rule, in plain Python (no dependencies).

The rule is decided exactly: the expected value's decimal digits and the implementation's float
are compared as fractions.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

FOLDER = Path(__file__).resolve().parent.parent / "vectors"
SCHEMA = "kirchhoff-vectors/1"
MANTISSA = {"f64": 52, "f32": 23}
F32_MIN, F32_MAX = 2.0**-126, (2 - 2.0**-23) * 2.0**127


class Skip(Exception):
    """Raised by an adapter for an input outside what its library defines (a domain or
    convention difference, not an error): counted apart, with the reason."""


@dataclass
class Vector:
    why: str
    inputs: dict[str, list[float]]
    expected: list[list[Fraction]]  # the expected value, then any alternatives
    scale: list[float]
    scale_f32: list[float]
    angle: float | None = None  # a scan point's rotation angle (`scan.py`)
    expected_f32: list[list[Fraction]] = field(default_factory=list)  # also correct in f32

    def applies(self, precision: str) -> bool:
        """In f32 every nonzero input must be a normal f32 number."""
        if precision == "f64":
            return True
        return all(x == 0 or F32_MIN <= abs(x) <= F32_MAX for v in self.inputs.values() for x in v)


@dataclass
class Quantity:
    group: str
    family: str
    name: str
    inputs: list[str]
    block_of: list[int]
    ulps: dict[str, float]
    vectors: list[Vector] = field(default_factory=list)

    def error_ulps(self, v: Vector, got, precision: str = "f64") -> float:
        """The largest error of `got` in ulps of its block's scale, against the nearest correct
        value; infinite for a wrong length or a non-finite entry."""
        return self.errors(v, got, precision)[0]

    def errors(self, v: Vector, got, precision: str = "f64") -> tuple[float, float, float]:
        """`(ulps, relative, absolute)` against the correct value nearest in ulps: the rule's
        error in ulps of each block's scale; the largest error in a block over the block's
        largest exact magnitude (the whole output's where the block is exactly zero, and the
        block's scale where the whole output is: `L_E` at zero error), the largest over the
        blocks; the largest absolute error of an entry. Infinite for a wrong
        length or a non-finite entry."""
        got = [float(x) for x in got]
        if len(got) != len(self.block_of) or not all(math.isfinite(x) for x in got):
            return math.inf, math.inf, math.inf
        # a zero scale (an output that is exactly zero) asks for exactly zero
        scale = v.scale if precision == "f64" else v.scale_f32
        ulp = [Fraction(2) ** (math.frexp(s)[1] - 1 - MANTISSA[precision]) if s > 0 else None for s in scale]

        def err(g, x, b):
            d = abs(Fraction(g) - x)
            if ulp[b] is None:
                return 0.0 if d == 0 else math.inf
            return float(d / ulp[b])

        def ratio(d, m):
            return float(d / m) if m else (0.0 if d == 0 else math.inf)

        best = None
        for e in v.expected + (v.expected_f32 if precision == "f32" else []):
            ulps = max(err(g, x, b) for g, x, b in zip(got, e, self.block_of))
            if best is None or ulps < best[0]:
                best = (ulps, e)
        ulps, e = best
        diff = [abs(Fraction(g) - x) for g, x in zip(got, e)]
        whole = max(abs(x) for x in e)
        size, worst = {}, {}
        for d, x, b in zip(diff, e, self.block_of):
            size[b] = max(size.get(b, Fraction(0)), abs(x))
            worst[b] = max(worst.get(b, Fraction(0)), d)
        rel = max(ratio(worst[b], size[b] or whole or Fraction(scale[b])) for b in size)
        return ulps, rel, float(max(diff))

    def passes(self, v: Vector, got, precision: str = "f64") -> bool:
        return self.error_ulps(v, got, precision) <= self.ulps[precision]


def load(folder: Path = FOLDER) -> list[Quantity]:
    """Every quantity of every file, in path order."""
    out = []
    for path in sorted(folder.glob("*/*.json")):
        data = json.loads(path.read_text(encoding="utf-8"))
        if data.get("schema") != SCHEMA:
            raise ValueError(f"{path}: not a {SCHEMA} file")
        for name, q in data["quantities"].items():
            quantity = Quantity(
                group=data["group"],
                family=data["family"],
                name=name,
                inputs=list(q["inputs"]),
                block_of=q["block_of"],
                ulps={"f64": q["tolerance"]["f64_ulps"], "f32": q["tolerance"]["f32_ulps"]},
            )
            for v in q["vectors"]:
                quantity.vectors.append(
                    Vector(
                        why=v["why"],
                        inputs={k: v[k] for k in quantity.inputs},
                        expected=[[Fraction(x) for x in e] for e in [v["expected"], *v.get("alternatives", [])]],
                        scale=v["scale"],
                        scale_f32=v["scale_f32"],
                        angle=v.get("angle"),
                        expected_f32=[[Fraction(x) for x in e] for e in v.get("alternatives_f32", [])],
                    )
                )
            out.append(quantity)
    return out
