"""Inertia, gains, trackers, trajectories and the allocation: the theorem's identities on the
batched calls, batched against one at a time, and the error paths."""

from __future__ import annotations

import numpy as np
import pytest

import kirchhoff as k


def test_paper_tracker_on_the_helix() -> None:
    t = np.linspace(0.0, 10.0, 101)
    d = k.helix(t)
    tr = k.tracker()
    on_track = k.SE3Cotangent.from_parts(d.pose, d.P_d)
    # on the desired trajectory L_E and its dissipation vanish (to the round-off of R R_dᵀ)
    # and the wrench is the feed-forward
    assert np.all(np.abs(tr.lyapunov(on_track, d.pose, d.P_d)) < 1e-25)
    assert np.all(np.abs(tr.dissipation(on_track, d.pose, d.P_d)) < 1e-25)
    assert np.allclose(tr.wrench(on_track, d.pose, d.P_d, d.W_d), d.W_d, atol=1e-12)
    # P_d = 𝕀 U_d, and the helix's body twist is the constant (0, 0, Ω, rΩ sin ψ₀, rΩ cos ψ₀, c)
    assert np.allclose(tr.inertia.momentum(d.U_d), d.P_d, atol=1e-12)
    assert np.all(d.U_d == d.U_d[0])
    assert np.array_equal(d.U_d[0][[0, 1, 2, 5]], [0.0, 0.0, 0.2, 0.05])
    assert np.isclose(d.U_d[0][3], 0.4, rtol=1e-15)


def test_lyapunov_decreases_at_the_rate_of_the_dissipation() -> None:
    """dL_E/dt = −U_Eᵀ K_d U_E on the ideal plant: the derivative of L_E along the closed
    loop's vector field (Q̇ = Q U^∧, Ṗ = ad*_U P + W, the desired state moving with t), by a
    central difference built from the batched calls, against the dissipation."""
    tr = k.tracker()
    rng = np.random.default_rng(5)
    n = 64
    d = k.helix(np.zeros(n))
    x = k.SE3Cotangent.from_parts(d.pose.rplus(rng.normal(size=(n, 6)) * 0.5), d.P_d + rng.normal(size=(n, 6)))
    u = tr.inertia.velocity(x.p())
    pdot = k.SE3.coad(u, x.p()) + tr.wrench(x, d.pose, d.P_d, d.W_d)

    def lyapunov_at(h: float) -> np.ndarray:
        moved = k.SE3Cotangent.from_parts(x.q().rplus(u * h), x.p() + pdot * h)
        dh = k.helix(np.full(n, h))
        return tr.lyapunov(moved, dh.pose, dh.P_d)

    h = 1e-5
    rate = (lyapunov_at(h) - lyapunov_at(-h)) / (2 * h)
    diss = tr.dissipation(x, d.pose, d.P_d)
    assert np.all(diss > 0)
    assert np.allclose(rate, -diss, rtol=1e-7)


def test_trackers_batched_equal_one_at_a_time() -> None:
    rng = np.random.default_rng(2)
    so3 = k.SO3Tracker(k.Inertia(np.diag([1.0, 2.0, 3.0])), k.SO3Gains(np.eye(3) * 4, np.eye(3)))
    se2 = k.SE2Tracker.from_scenario()
    for tr, group, state, n in [(so3, k.SO3, k.SO3Cotangent, 3), (se2, k.SE2, k.SE2Cotangent, 3)]:
        x = state.exp(rng.normal(size=(2500, 2 * n)))
        qd = group.exp(rng.normal(size=(2500, n)))
        pd, wd = rng.normal(size=(2500, n)), rng.normal(size=(2500, n))
        w = tr.wrench(x, qd, pd, wd)
        l = tr.lyapunov(x, qd, pd)
        for i in [0, 999, 2499]:
            assert np.array_equal(w[i], tr.wrench(x[i], qd[i], pd[i], wd[i]))
            assert l[i] == tr.lyapunov(x[i], qd[i], pd[i])
        assert np.all(l >= 0)
        # one desired sample broadcast against every state
        assert tr.wrench(x, qd[0], pd[0], wd[0]).shape == (2500, n)


def test_figure_eight_and_allocation() -> None:
    d = k.figure_eight(np.linspace(0, 5, 11))
    assert d.pose.shape == (11,) and d.W_d.shape == (11, 3)
    a = k.Allocator()
    lo, hi = a.bounds()
    w = np.array([[0, 0, 0, 10.0, 0, 0], [0, 0, 0, 1e4, 0, 0]])
    thrusts, given, saturated = a.allocate(w)
    assert np.all(thrusts >= lo - 1e-12) and np.all(thrusts <= hi + 1e-12)
    assert np.allclose(given[0], w[0], atol=1e-6) and not saturated[0]
    assert saturated[1]
    assert np.allclose(a.wrench(thrusts), given, atol=1e-9)
    assert np.allclose(a.matrix() @ thrusts[0], given[0], atol=1e-9)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: k.Inertia(np.diag([1.0, -1.0, 1.0])), "positive definite"),
        (lambda: k.Inertia(np.eye(4)), r"3x3 or 6x6"),
        (lambda: k.SE3Gains(np.eye(3), np.eye(3), -np.eye(3), np.eye(3)), "K\\^x_p"),
        (lambda: k.SE2Gains(float("nan"), 1.0, np.eye(2), np.eye(2)), "k_rp"),
        (lambda: k.SE3Tracker(k.Inertia(np.eye(3)), k.SE3Gains(np.eye(3), np.eye(3), np.eye(3), np.eye(3))), "6x6"),
        (lambda: k.helix([0.0, np.nan]), r"t\[1\]: is not finite"),
        (lambda: k.helix([0.0], {"helix": {"radius": "big"}}), "config"),
        (lambda: k.helix([0.0], {"scenario": "nowhere"}), "unknown scenario"),
        (lambda: k.Allocator().allocate([[0, 0, 0, 0, 0, np.inf]]), r"wrench\[0\]: is not finite"),
        (lambda: k.tracker().wrench(k.SE3Cotangent.identity([2]), k.SE3.identity([3]), np.zeros(6), np.zeros(6)), "do not broadcast"),
    ],
)
def test_control_errors(call, message) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=message):
        call()


def test_every_configuration_takes_a_dict() -> None:
    """The classes and functions that take a scenario take it as a dict of the CLI's keys (or
    only those to change); the errors name the key, not the file format."""
    planar = {"scenario": "cybership2-figure-eight"}
    realistic = k.default_config("bluerov2-realistic")
    helix = {"helix": {"radius": 3.5}}
    t = k.SE3Tracker.from_scenario(helix)
    assert np.allclose(t.inertia.matrix(), k.SE3Tracker.from_scenario().inertia.matrix())
    assert isinstance(k.SE2Tracker.from_scenario(planar), k.SE2Tracker)
    assert k.Allocator(realistic).matrix().shape == (6, 8)
    assert k.BatchEnv(2, realistic).reset().shape == (2, 12)
    wide = k.helix(np.array([1.0]), helix)
    narrow = k.helix(np.array([1.0]))
    assert not np.allclose(wide.pose.translation(), narrow.pose.translation())
    with pytest.raises(ValueError) as e:
        k.SE3Tracker.from_scenario({"gains": {"k_rp": "x"}})
    assert "gains.k_rp" in str(e.value) and "TOML" not in str(e.value)
    with pytest.raises(ValueError, match="foo"):
        k.Allocator({"scenario": "bluerov2-realistic", "foo": 1})
    with pytest.raises(ValueError, match=r"config\['helix'\]\['radius'\]"):
        k.BatchEnv(2, {"helix": {"radius": float("nan")}})
    with pytest.raises(TypeError, match="expected a dict"):
        k.SE2Tracker.from_scenario([1, 2])  # type: ignore[arg-type]


def test_the_trackers_take_a_desired() -> None:
    d = k.helix(np.linspace(0.0, 3.0, 4))
    x = k.SE3Cotangent.from_parts(d.pose, d.P_d + 0.1)
    tr = k.tracker()
    assert np.array_equal(tr.wrench(x, d), tr.wrench(x, d.pose, d.P_d, d.W_d))
    assert np.array_equal(tr.lyapunov(x, d), tr.lyapunov(x, d.pose, d.P_d))
    assert np.array_equal(tr.dissipation(x, d), tr.dissipation(x, d.pose, d.P_d))
    with pytest.raises(TypeError, match="Desired"):
        tr.wrench(x, d, d.P_d)
