"""Shared helpers: the repository's Rust programs that the tests compare the package with."""

from __future__ import annotations

import functools
import json
import os
import pathlib
import subprocess
from typing import Any

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cargo(*args: str) -> None:
    subprocess.run(["cargo", *args], cwd=ROOT, check=True)


@functools.cache
def build(*args: str) -> None:
    """Builds once per test run."""
    cargo("build", "--quiet", "--locked", *args)


@pytest.fixture
def rust_values() -> Any:
    """Runs kirchhoff-lie's `values` example (the crate's own values) on a list of requests."""
    build("-p", "kirchhoff-lie", "--example", "values")
    exe = ROOT / "target" / "debug" / "examples" / "values"

    def run(requests: list[dict[str, Any]]) -> list[dict[str, list[float]]]:
        out = subprocess.run([str(exe)], input=json.dumps(requests), capture_output=True, text=True, check=True)
        result: list[dict[str, list[float]]] = json.loads(out.stdout)
        return result

    return run


@pytest.fixture
def cli() -> pathlib.Path:
    """The `kirchhoff` command, built in release as the README builds it."""
    build("--release", "-p", "kirchhoff-sim", "--bin", "kirchhoff")
    return ROOT / "target" / "release" / "kirchhoff"


@pytest.fixture
def example_env() -> dict[str, str]:
    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    return env
