"""The generated functions on batches: lanes bit for bit the scalar function, f32 and f64, and
the generated law equal to the generic tracker it was generated from."""

from __future__ import annotations

import numpy as np
import pytest

import kirchhoff as k
from kirchhoff import generated as g


def tracking_fields(n: int, rng: np.random.Generator) -> dict[str, np.ndarray]:
    """Random states about the paper's helix, with the paper's tracker's parameters."""
    tr = k.tracker()
    d = k.helix(rng.uniform(0, 30, size=n))
    x = d.pose.rplus(rng.normal(size=(n, 6)))
    p = d.P_d + rng.normal(size=(n, 6))
    return {
        "q": x.rotation().as_quat(),
        "x": x.translation(),
        "pi": p[:, :3],
        "p": p[:, 3:],
        "q_d": d.pose.rotation().as_quat(),
        "x_d": d.pose.translation(),
        "pi_d": d.P_d[:, :3],
        "p_d": d.P_d[:, 3:],
        "tau_d": d.W_d[:, :3],
        "f_d": d.W_d[:, 3:],
        "i_inv": tr.inertia.inverse(),
        "k_rp": np.full(3, 400.0),
        "k_rd": np.eye(3) * 20,
        "k_xp": np.eye(3) * 20,
        "k_xd": np.eye(3) * 40,
    }


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_lanes_equal_the_scalar_function_bit_for_bit(dtype) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(4)
    f = tracking_fields(3003, rng)
    storage = g.pack("control_law", **f)
    scalar = g.control_law(storage, dtype=dtype, lanes=1)
    assert scalar.dtype == dtype and scalar.shape == (3003, 6)
    for lanes in (0, 2, 4, 8):
        assert np.array_equal(g.control_law(storage, dtype=dtype, lanes=lanes), scalar)
        # the fields, the constants given once and broadcast in Rust
        assert np.array_equal(g.control_law(**f, dtype=dtype, lanes=lanes), scalar)
    # one at a time
    for i in (0, 1500, 3002):
        assert np.array_equal(g.control_law(storage[i], dtype=dtype), scalar[i])


def test_generated_law_equals_the_generic_tracker() -> None:
    rng = np.random.default_rng(6)
    f = tracking_fields(200, rng)
    u = g.control_law(**f)
    tr = k.tracker()
    q = k.SE3.from_rotation_translation(k.SO3.from_quat(f["q"]), f["x"])
    qd = k.SE3.from_rotation_translation(k.SO3.from_quat(f["q_d"]), f["x_d"])
    p = np.concatenate([f["pi"], f["p"]], axis=1)
    pd = np.concatenate([f["pi_d"], f["p_d"]], axis=1)
    wd = np.concatenate([f["tau_d"], f["f_d"]], axis=1)
    x = k.SE3Cotangent.from_parts(q, p)
    want = tr.wrench(x, qd, pd, wd)
    assert np.allclose(u, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())
    lf = {name: f[name] for name, *_ in g.fields("lyapunov")}
    assert np.allclose(g.lyapunov(**lf), tr.lyapunov(x, qd, pd), rtol=1e-9)
    l, grad = g.lyapunov_gradient(**lf)
    assert grad.shape == (200, 12) and np.allclose(l, g.lyapunov(**lf), rtol=1e-12)
    u2, jac = g.control_law_jacobian(**f)
    assert jac.shape == (200, 6, 12) and np.allclose(u2, u, rtol=1e-9, atol=1e-9)
    v, jv = g.closed_loop_jacobian(**f)
    # the Jacobian is traced from the body-frame form: the same value to round-off
    assert np.allclose(v, g.closed_loop(**f), rtol=1e-9, atol=1e-9) and jv.shape == (200, 12, 12)


def test_planar_law_equals_the_se2_tracker() -> None:
    rng = np.random.default_rng(8)
    tr = k.SE2Tracker.from_scenario()
    d = k.figure_eight(rng.uniform(0, 60, size=50))
    x = k.SE2Cotangent.from_parts(d.pose.rplus(rng.normal(size=(50, 3)) * 0.3), d.P_d + rng.normal(size=(50, 3)))
    c = k.default_config("cybership2-figure-eight")
    gains = c["gains"]
    u = g.planar_law(
        x=x.as_array(), q_d=d.pose.as_array(), p_d=d.P_d, w_d=d.W_d, i_inv=tr.inertia.inverse(),
        k_rp=gains["k_rp"], k_rd=gains["k_rd"], k_xp=np.array(gains["k_xp"]), k_xd=np.array(gains["k_xd"]),
    )
    assert np.allclose(u, tr.wrench(x, d.pose, d.P_d, d.W_d), rtol=1e-9, atol=1e-9)


def test_generated_errors() -> None:
    with pytest.raises(ValueError, match="unknown generated function"):
        g.call("nothing", np.zeros(3))
    with pytest.raises(ValueError, match="missing fields"):
        g.control_law(q=np.zeros(4))
    with pytest.raises(ValueError, match=r"storage: expected shape \(\.\.\., 98\)"):
        g.control_law(np.zeros((2, 97)))
    with pytest.raises(ValueError, match=r"storage\[1\]: is not finite"):
        g.control_law(np.stack([np.zeros(98), np.full(98, np.nan)]))
    f = tracking_fields(4, np.random.default_rng(0))
    with pytest.raises(ValueError, match="do not broadcast"):
        g.control_law(**{**f, "x": np.zeros((5, 3))})
    with pytest.raises(ValueError, match=r"k_rd: is not finite"):
        g.control_law(**{**f, "k_rd": np.full((3, 3), np.inf)})
    with pytest.raises(ValueError, match="dtype"):
        g.control_law(g.pack("control_law", **tracking_fields(1, np.random.default_rng(1))), dtype=np.int32)
