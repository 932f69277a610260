"""The package as a user meets it: the example script runs and plots, the types check
(`mypy --strict`), and the stub describes what the compiled module has."""

from __future__ import annotations

import ast
import pathlib
import re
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
        if isinstance(node, ast.ClassDef) and any(isinstance(b, ast.Name) and b.id == "TypedDict" for b in node.bases):
            continue  # a configuration dict's type: typing only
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


def shell_lines(path: pathlib.Path, heading: str) -> list[str]:
    """The commands of the first ```text block under a heading, comments cut."""
    text = path.read_text().split(heading, 1)[1]
    block = text.split("```text\n", 1)[1].split("```", 1)[0]
    return [line.split("#", 1)[0].strip() for line in block.splitlines() if line.strip()]


@pytest.mark.parametrize("doc, heading", [("README.md", "## Python"), ("docs/python.md", "## Install")])
def test_the_guides_install_commands_run_as_written(doc: str, heading: str, tmp_path: pathlib.Path) -> None:
    """Each `pip install` of the guide names extras that exist and cover what its later
    commands import; each `python` command runs, in a scratch folder, from the repository."""
    import shlex

    tomllib = pytest.importorskip("tomllib")  # Python 3.11+

    root = PACKAGE.parent
    project = tomllib.loads((PACKAGE / "pyproject.toml").read_text())["project"]
    extras: dict[str, list[str]] = project["optional-dependencies"]
    installed: set[str] = {d.split(">")[0].split("=")[0].split("<")[0] for d in project["dependencies"]}
    lines = shell_lines(root / doc, heading)
    assert lines, f"{doc} has no commands under {heading}"
    ran = 0
    for line in lines:
        words = shlex.split(line)
        if words[:2] == ["pip", "install"]:
            spec = next(w for w in words[2:] if not w.startswith("-"))
            assert spec.startswith("./python"), line
            for extra in spec.partition("[")[2].rstrip("]").split(","):
                if extra:
                    assert extra in extras, f"{doc}: no extra {extra!r} in pyproject.toml"
                    installed |= {d.split(">")[0].split("=")[0].split("<")[0] for d in extras[extra]}
            continue
        assert words[0] == "python", f"{doc}: a command the test does not know: {line}"
        script = root / words[1]
        # what the script imports beyond the standard library and the package is installed
        imports = {m.split(".")[0] for m in re.findall(r"^(?:import|from) (\w+)", script.read_text(), re.M)}
        for module in imports - {"kirchhoff"} - set(sys.stdlib_module_names):
            assert module in installed, f"{doc}: {words[1]} imports {module}, which `pip install` does not install"
        args = [str(tmp_path / w) if w.endswith((".png", ".svg", ".pdf")) else w for w in words[2:]]
        result = subprocess.run([sys.executable, str(script), *args], cwd=root, capture_output=True, text=True, timeout=600)
        assert result.returncode == 0, f"{line}\n{result.stderr}"
        ran += 1
    assert ran, f"{doc}: no command ran"


def test_the_stubs_config_types_are_the_rust_schemas() -> None:
    """The stub's TypedDicts are what `python -m kirchhoff._configs` renders from each
    scenario's defaults (serde on the library types): a key added or renamed in Rust fails
    here until the stub is regenerated."""
    from kirchhoff import _configs

    stub = (PACKAGE / "kirchhoff" / "_kirchhoff.pyi").read_text()
    begin = "# --- the configuration dicts, rendered from the Rust schema by `python -m kirchhoff._configs` ---\n"
    end = "# --- end of the configuration dicts ---"
    kept = stub.split(begin, 1)[1].split(end, 1)[0]
    assert kept == _configs.render(), "the stub's configuration types are stale: paste `python -m kirchhoff._configs` between the markers"


def test_the_namespace_is_the_api() -> None:
    # what `import kirchhoff` binds publicly is `__all__` and the package's own submodules
    # (numpy, json and the typing helpers are bound under private names)
    import types

    k = kirchhoff
    public = {n for n in vars(k) if not n.startswith("_")}
    modules = {n for n in public if isinstance(getattr(k, n), types.ModuleType) and getattr(k, n).__name__.startswith("kirchhoff.")}
    assert public - modules == set(k.__all__) - modules - {"__version__"}, public ^ set(k.__all__)
    assert dir(k) == sorted(k.__all__)
    for name in ("np", "json", "abc", "Any", "annotations", "dataclass"):
        assert not hasattr(k, name), name
