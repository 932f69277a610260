"""The package as a user meets it: the example script runs and plots, the types check
(`mypy --strict`), and the stub describes what the compiled module has."""

from __future__ import annotations

import ast
import pathlib
import subprocess
import sys

import pytest

import kirchhoff
from kirchhoff import _kirchhoff

PACKAGE = pathlib.Path(__file__).resolve().parents[1]


def test_example_runs_the_paper_scenario_and_plots(tmp_path, example_env) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("matplotlib")
    out = tmp_path / "paper.png"
    r = subprocess.run([sys.executable, str(PACKAGE / "examples" / "paper.py"), str(out)], capture_output=True, text=True, env=example_env, check=True)
    assert "3001 samples to t = 30.0 s" in r.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_types_check_strictly() -> None:
    pytest.importorskip("mypy")
    r = subprocess.run([sys.executable, "-m", "mypy", "--strict", "examples/paper.py", "kirchhoff"], cwd=PACKAGE, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def stub_names() -> dict[str, list[str]]:
    tree = ast.parse((PACKAGE / "kirchhoff" / "_kirchhoff.pyi").read_text())
    out: dict[str, list[str]] = {}
    bases: dict[str, list[str]] = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            methods = [n.name for n in node.body if isinstance(n, ast.FunctionDef)]
            methods += [t.id for n in node.body if isinstance(n, ast.AnnAssign) for t in [n.target] if isinstance(t, ast.Name)]
            bases[node.name] = [b.id for b in node.bases if isinstance(b, ast.Name)]
            out[node.name] = methods
        elif isinstance(node, ast.FunctionDef):
            out[node.name] = []
    # the private bases are a typing device: their methods belong to each class deriving them
    for name, bs in bases.items():
        todo = list(bs)
        while todo:
            b = todo.pop()
            out[name] = out[name] + out.get(b, [])
            todo += bases.get(b, [])
    return {n: m for n, m in out.items() if not n.startswith("_")}


def test_stub_matches_the_compiled_module() -> None:
    names = stub_names()
    for name, methods in names.items():
        obj = getattr(_kirchhoff, name)
        for m in methods:
            if m != "__init__":
                assert hasattr(obj, m), f"{name}.{m} is in the stub, not in the module"
    public = {n for n in dir(_kirchhoff) if not n.startswith("_") and n != "GENERATED_FUNCTIONS"}
    assert public <= set(names), f"not in the stub: {sorted(public - set(names))}"
    assert set(kirchhoff.__all__) <= set(dir(kirchhoff))
    assert (PACKAGE / "kirchhoff" / "py.typed").exists()


def python_blocks(path: pathlib.Path) -> list[str]:
    text = path.read_text()
    return [b.split("```", 1)[0] for b in text.split("```python\n")[1:]]


@pytest.mark.parametrize("doc", ["docs/python.md", "README.md"])
def test_the_guides_python_examples_run(doc: str) -> None:
    blocks = python_blocks(PACKAGE.parent / doc)
    assert blocks, f"{doc} has no Python example"
    for code in blocks:
        exec(compile(code, doc, "exec"), {})
