"""The configuration dicts' types, rendered from the Rust schema: each scenario's defaults
(``default_config(name)``, serde on the library types) as ``TypedDict`` classes for the stub.
``python -m kirchhoff._configs`` prints them; a test keeps the stub's copy equal to it."""

from __future__ import annotations

from typing import Any

from . import _kirchhoff as _k


def _camel(words: str) -> str:
    return "".join(w[:1].upper() + w[1:] for w in words.replace("-", "_").split("_") if w)


def _leaf(value: Any) -> str:
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "float"
    if isinstance(value, str):
        return "str"
    if isinstance(value, list):
        inner = {_leaf(v) for v in value} or {"float"}
        return f"list[{' | '.join(sorted(inner))}]"
    return "Any"


def render() -> str:
    """The ``TypedDict`` classes of every scenario, then ``Config``, their union."""
    import json

    out: list[str] = []
    tops: list[str] = []

    def table(name: str, d: dict[str, Any], scenario: str | None) -> None:
        fields: list[str] = []
        for key in sorted(d):
            v = d[key]
            if key == "scenario" and scenario is not None:
                fields.append(f'    scenario: Literal["{scenario}"]')
            elif isinstance(v, dict):
                child = name + _camel(key)
                table(child, v, None)
                fields.append(f"    {key}: {child}")
            else:
                fields.append(f"    {key}: {_leaf(v)}")
        out.append(f"class {name}(TypedDict, total=False):\n" + "\n".join(fields) + "\n")

    for scenario, _ in _k.scenarios():
        name = _camel(scenario) + "Config"
        table(name, json.loads(_k.default_config_json(scenario)), scenario)
        tops.append(name)
    out.append("Config = " + " | ".join(tops) + "\n")
    return "\n".join(out)


if __name__ == "__main__":
    print(render(), end="")
