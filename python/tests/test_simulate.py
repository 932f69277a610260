"""Simulation and sweeps: the CLI's numbers to the bit, the partial result of a stopped run,
and invalid configurations."""

from __future__ import annotations

import csv
import json
import pathlib
import subprocess

import numpy as np
import pytest

import kirchhoff as k


def read_csv(path: pathlib.Path) -> dict[str, list[str]]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: [r[j] for r in rows[1:]] for j, name in enumerate(rows[0])}


def bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a + 0.0, dtype=np.float64).view(np.uint64)


@pytest.mark.parametrize(
    "config",
    [
        {"integrator": {"horizon": 3.0}},
        {"scenario": "cybership2-figure-eight", "integrator": {"horizon": 3.0}},
        {"scenario": "bluerov2-realistic", "integrator": {"horizon": 2.0}},
        {"integrator": {"horizon": 3.0, "method": "rkmk45"}},
    ],
    ids=["helix", "planar", "realistic", "rkmk45"],
)
def test_simulate_equals_the_cli_bit_for_bit(config, cli, tmp_path) -> None:  # type: ignore[no-untyped-def]
    run = k.simulate(config)
    assert run.complete and run.manifest["status"] == "complete"
    # the run's own manifest replays it through the command
    manifest = tmp_path / "manifest.json"
    manifest.write_text(json.dumps(run.manifest))
    out = tmp_path / "out"
    subprocess.run([str(cli), "simulate", "--config", str(manifest), "--out", str(out), "--no-plots"], check=True, capture_output=True)
    table = read_csv(out / "trajectory.csv")
    assert list(table) == list(run.columns)
    for name, values in table.items():
        assert np.array_equal(bits(np.array(values, dtype=np.float64)), bits(run.columns[name])), name
    assert run.summary["samples"] == len(table["t"])
    cli_manifest = json.loads((out / "manifest.json").read_text())
    assert cli_manifest["scenario"] == run.manifest["scenario"]
    # the summary is the command's report, the certificate the manifest's
    assert run.summary["certificate"] == cli_manifest["certificate"] == run.manifest["certificate"]
    assert run.summary["theorem_covers"] == (config.get("scenario") != "bluerov2-realistic")
    assert set(run.summary["wrench_names"]) == set(run.summary["peak_wrench"])


def test_a_stopped_run_raises_with_its_partial_result() -> None:
    # thrusters of 0.01 N cannot hold the vehicle on the helix: L_E grows past twice its start
    config = {
        "scenario": "bluerov2-realistic",
        "integrator": {"horizon": 30.0, "divergence_growth": 2.0},
        "thrusters": {"max_forward": 0.01, "max_reverse": 0.01},
    }
    with pytest.raises(k.SimulationStopped, match="diverged") as e:
        k.simulate(config)
    run = e.value.run
    assert not run.complete
    assert run.manifest["status"] != "complete"
    assert 1 < len(run.columns["t"]) < 301
    assert run.summary["stopped"] is not None and "incomplete" in json.dumps(run.manifest["status"])
    assert np.all(np.isfinite(run.columns["L"]))


@pytest.mark.parametrize(
    "config, message",
    [
        ({"integrator": {"horizon": -1.0}}, "horizon"),
        ({"gains": {"k_xp": [[1, 0, 0], [0, -1, 0], [0, 0, 1]]}}, "K\\^x_p"),
        ({"helix": {"radius": 1.0, "colour": "red"}}, "colour"),
        ({"scenario": 3}, "must be a name"),
    ],
)
def test_invalid_configurations(config, message) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=message):
        k.simulate(config)


def test_default_config_round_trips() -> None:
    for name, _ in k.scenarios():
        c = k.default_config(name)
        assert c["scenario"] == name
        assert k.simulate({**c, "integrator": {**c["integrator"], "horizon": 0.5}}).complete


def test_sweep_equals_the_cli_bit_for_bit(cli, tmp_path) -> None:  # type: ignore[no-untyped-def]
    table = k.sweep({"samples": 6, "seed": 5, "horizon": 4.0})
    out = tmp_path / "sweep"
    subprocess.run([str(cli), "sweep", "--samples", "6", "--seed", "5", "--horizon", "4", "--out", str(out)], check=True, capture_output=True)
    want = read_csv(out / "sweep.csv")
    assert list(want) == list(table)
    for name, cells in want.items():
        if name in ("failure", "hypotheses"):
            assert cells == table[name]
        elif name in ("converged", "certified"):
            assert [c == "yes" for c in cells] == list(table[name])
        else:
            values = np.array([float(c) if c else np.nan for c in cells])
            assert np.array_equal(bits(values), bits(table[name])), name
    with pytest.raises(ValueError, match="max_angle"):
        k.sweep({"max_angle": 4.0})
