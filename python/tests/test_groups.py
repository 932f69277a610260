"""The group types: against kirchhoff-lie's own values (bit for bit), batched against one at a
time, the group axioms and the Jacobians by finite differences (hypothesis), and the error
paths."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import kirchhoff as k

GROUPS = [k.SO2, k.SE2, k.SO3, k.SE3]
COTANGENT = [k.SO2Cotangent, k.SE2Cotangent, k.SO3Cotangent, k.SE3Cotangent]


def tangent(dof: int, scale: float = 3.0) -> st.SearchStrategy[np.ndarray]:
    return arrays(np.float64, (dof,), elements=st.floats(-scale, scale, allow_nan=False, width=64))


def bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


# inputs where implementations break: zero, tiny, both sides of the series switch points,
# near π, beyond π
SPECIAL_ANGLES = [0.0, 1e-300, 1e-9, 1e-4, 2.5e-2, 0.3, np.pi - 1e-12, np.pi, np.pi + 0.1, 7.0, 1e5]


ROTATION_DOF = {"SO2": 1, "SE2": 1, "SO3": 3, "SE3": 3}


def special_tangents(group: type) -> list[np.ndarray]:
    """Rotation parts of the special angles on random axes, random translation parts."""
    rng = np.random.default_rng(7)
    rot, dof = ROTATION_DOF[group.__name__], group.DOF
    out = []
    for a in SPECIAL_ANGLES:
        axis = rng.normal(size=rot)
        axis /= np.linalg.norm(axis)
        out.append(np.concatenate([a * axis, rng.normal(size=dof - rot)]))
    return out


@pytest.mark.parametrize("group", GROUPS, ids=lambda g: g.__name__)
def test_values_are_the_rust_crates_bit_for_bit(group: type, rust_values) -> None:  # type: ignore[no-untyped-def]
    us = special_tangents(group)
    vs = [np.roll(u, 1) * 0.7 + 0.1 for u in us]
    expected = rust_values([{"group": group.__name__, "u": list(u), "v": list(v)} for u, v in zip(us, vs)])
    u, v = np.array(us), np.array(vs)
    x, y = group.exp(u), group.exp(v)
    n = group.DOF
    got = {
        "exp": x.as_array(),
        "log": x.log(),
        "compose": (x @ y).as_array(),
        "inverse": x.inverse().as_array(),
        "adjoint": x.adjoint_matrix().reshape(len(us), n * n),
        "adjoint_apply": x.adjoint(v),
        "ad": group.ad_matrix(u).reshape(len(us), n * n),
        "bracket": group.bracket(u, v),
        "left_jacobian": group.left_jacobian(u).reshape(len(us), n * n),
        "right_jacobian": group.right_jacobian(u).reshape(len(us), n * n),
        "left_jacobian_inverse": group.left_jacobian_inverse(u).reshape(len(us), n * n),
        "right_jacobian_inverse": group.right_jacobian_inverse(u).reshape(len(us), n * n),
    }
    for name, value in got.items():
        want = np.array([e[name] for e in expected])
        assert np.array_equal(bits(value), bits(want)), f"{group.__name__}.{name}"


@pytest.mark.parametrize("group", GROUPS + COTANGENT, ids=lambda g: g.__name__)
def test_batched_equals_one_at_a_time(group: type) -> None:
    rng = np.random.default_rng(1)
    n = group.DOF
    # 3000 elements: above the size at which the loops move to the thread pool
    u = rng.normal(size=(3000, n))
    v = rng.normal(size=(3000, n))
    x, y = group.exp(u), group.exp(v)
    xy, logs, ad = (x @ y).as_array(), x.log(), x.adjoint_matrix()
    for i in [0, 1, 1234, 2999]:
        xi, yi = group.exp(u[i]), group.exp(v[i])
        assert np.array_equal(bits((xi @ yi).as_array()), bits(xy[i]))
        assert np.array_equal(bits(xi.log()), bits(logs[i]))
        assert np.array_equal(bits(xi.adjoint_matrix()), bits(ad[i]))
        assert np.array_equal(bits(x[i].as_array()), bits(xi.as_array()))
    # one against many, and (2, 1) against (3,)
    many = (x[0] @ y).as_array()
    assert np.array_equal(bits(many[17]), bits((x[0] @ y[17]).as_array()))
    grid = group.exp(u[:2].reshape(2, 1, n)) @ group.exp(v[:3])
    assert grid.shape == (2, 3)
    assert np.array_equal(bits(grid[1][2].as_array()), bits((x[1] @ y[2]).as_array()))
    assert len(x) == 3000 and x[-1].shape == () and x[10:20].shape == (10,)


@pytest.mark.parametrize("group", GROUPS + COTANGENT, ids=lambda g: g.__name__)
@settings(max_examples=40, deadline=None)
@given(data=st.data())
def test_group_axioms(group: type, data: st.DataObject) -> None:
    n = group.DOF
    a, b, c = (group.exp(data.draw(tangent(n))) for _ in range(3))
    e = group.identity()
    close = lambda p, q: np.allclose(p.as_array(), q.as_array(), atol=1e-9, rtol=1e-9)  # noqa: E731
    assert close((a @ b) @ c, a @ (b @ c))
    assert close(a @ e, a) and close(e @ a, a)
    assert close(a @ a.inverse(), e)
    assert close(group.exp(a.log()), a)
    # Ad is a homomorphism, and Ad* its dual
    assert np.allclose((a @ b).adjoint_matrix(), a.adjoint_matrix() @ b.adjoint_matrix(), atol=1e-8)
    u, p = data.draw(tangent(n)), data.draw(tangent(n))
    assert np.isclose(a.coadjoint(p) @ u, p @ a.adjoint(u), atol=1e-8)
    assert np.allclose(a.coadjoint_matrix(), a.adjoint_matrix().T)
    # ad*_u P is the dual of the bracket
    assert np.isclose(group.coad(u, p) @ p, p @ group.bracket(u, p), atol=1e-8)


@pytest.mark.parametrize("group", GROUPS, ids=lambda g: g.__name__)
@settings(max_examples=30, deadline=None)
@given(data=st.data())
def test_jacobians_by_finite_differences(group: type, data: st.DataObject) -> None:
    n = group.DOF
    u = data.draw(tangent(n, 2.5))
    h = 1e-6
    x = group.exp(u)
    jr, jl = group.right_jacobian(u), group.left_jacobian(u)
    for i in range(n):
        d = np.zeros(n)
        d[i] = h
        # exp(u + δ) ≈ exp(u) exp(J_r δ) ≈ exp(J_l δ) exp(u), central differences
        right = (group.exp(u + d).rminus(x) - group.exp(u - d).rminus(x)) / (2 * h)
        left = ((group.exp(u + d) @ x.inverse()).log() - (group.exp(u - d) @ x.inverse()).log()) / (2 * h)
        assert np.allclose(right, jr[:, i], atol=1e-6)
        assert np.allclose(left, jl[:, i], atol=1e-6)
    assert np.allclose(group.right_jacobian_inverse(u) @ jr, np.eye(n), atol=1e-8)
    assert np.allclose(group.left_jacobian_inverse(u) @ jl, np.eye(n), atol=1e-8)


def test_constructors_and_conversions() -> None:
    scipy = pytest.importorskip("scipy.spatial.transform")
    rng = np.random.default_rng(3)
    q = rng.normal(size=(50, 4))
    r = k.SO3.from_quat(q)
    s = scipy.Rotation.from_quat(q)
    assert np.allclose(r.as_matrix(), s.as_matrix(), atol=1e-14)
    assert np.allclose(np.abs(r.as_quat()), np.abs(s.as_quat()), atol=1e-14)
    assert np.all(r.as_quat()[:, 3] >= 0)
    assert np.allclose(k.SO3.from_rotvec(s.as_rotvec()).as_matrix(), s.as_matrix(), atol=1e-13)
    assert np.allclose(r.act(np.ones(3)), s.apply(np.ones(3)), atol=1e-14)
    m = k.SO3.from_matrix(s.as_matrix())
    assert np.array_equal(m.as_matrix(), s.as_matrix())
    # a matrix that drifted is refused, or projected when asked
    drifted = s.as_matrix()[0] + 1e-6
    with pytest.raises(ValueError, match="not orthonormal.*normalize=True"):
        k.SO3.from_matrix(drifted)
    assert np.allclose(k.SO3.from_matrix(drifted, normalize=True).as_matrix(), s.as_matrix()[0], atol=1e-5)
    # SO(2), SE(2), SE(3) from parts and matrices
    a = k.SO2.from_angle(np.array([0.5, -3.0, np.pi]))
    assert np.allclose(a.angle(), [0.5, -3.0, np.pi])
    p = k.SE2.from_rotation_translation(a, np.array([1.0, 2.0]))
    assert np.array_equal(k.SE2.from_matrix(p.as_matrix()).as_array(), p.as_array())
    t = k.SE3.from_rotation_translation(r, rng.normal(size=(50, 3)))
    assert np.array_equal(k.SE3.from_matrix(t.as_matrix()).as_array(), t.as_array())
    assert np.array_equal(t.rotation().as_array(), r.as_array())
    x = k.SE3Cotangent.from_parts(t, rng.normal(size=6))
    assert np.array_equal(x.q().as_array(), t.as_array()) and x.p().shape == (50, 6)
    assert np.array_equal(k.SE3.from_array(t.as_array()).as_array(), t.as_array())
    # numpy's style: the stored numbers, which evaluate back to the same elements exactly when
    # small, numpy's summary when large
    for g in (r[0], r[:3], t[:2], x[:2]):
        back = eval(repr(g), {"SO3": k.SO3, "SE3": k.SE3, "SE3Cotangent": k.SE3Cotangent})
        assert np.all(back == g)
    assert repr(r).startswith("SO3.from_array([[") and "..." not in repr(r[:3]) and "..." in repr(k.SO3.identity(5000))


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: k.SO3.exp([[0.0, 0.0, 0.0], [0.0, np.nan, 0.0]]), r"tangent\[1\]: is not finite"),
        (lambda: k.SE3.exp(np.zeros((2, 2, 5))), r"tangent: expected shape \(\.\.\., 6\)"),
        (lambda: k.SO3.from_quat([[0, 0, 0, 1], [0, 0, 0, 0]]), r"quat\[1\]: .*zero"),
        (lambda: k.SO3.from_matrix(np.stack([np.eye(3), -np.eye(3)])), r"matrix\[1\]: .*det"),
        (lambda: k.SO3.from_matrix(np.ones((3, 3)) * np.inf), r"matrix: .*finite"),
        (lambda: k.SO2.from_matrix(np.eye(2) * 2), r"matrix: .*orthonormal"),
        (lambda: k.SE3.from_array(np.zeros(12)), r"array: R is not a rotation"),
        (lambda: k.SE2.from_array([1.0, 0.0, np.inf, 0.0]), r"array: the translation is not finite"),
        (lambda: k.SE3Cotangent.from_array(np.r_[np.eye(3).ravel(), np.zeros(3), np.nan, np.zeros(5)]), r"momentum P is not finite"),
        (lambda: k.SO3.exp(np.zeros((2, 3))) @ k.SO3.exp(np.zeros((3, 3))), r"do not broadcast"),
        (lambda: k.SE3.exp([0, 0, 0, 1e308, 1e308, 0]) @ k.SE3.exp([0, 0, 0, 1e308, 1e308, 0]), r"overflows f64"),
        (lambda: k.SO3.exp(np.zeros(3)).act([1.0, np.nan, 0.0]), r"points: is not finite"),
        (lambda: k.SO2.from_angle([0.0, np.inf]), r"angle\[1\]: is not finite"),
        (lambda: k.SO3.exp("x"), r"tangent"),
    ],
)
def test_errors_name_the_argument_index_and_rule(call, message) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises((ValueError, TypeError), match=message):
        call()


def test_indexing_errors() -> None:
    x = k.SO3.exp(np.zeros((4, 3)))
    with pytest.raises(IndexError, match="out of range"):
        x[4]
    with pytest.raises(TypeError, match="single element"):
        len(x[0])
    with pytest.raises(IndexError, match="valid indices"):
        x["a"]
    assert x[-1].shape == () and x[::2].shape == (2,)


def test_exp_is_a_rotation_where_the_norm_of_its_vector_overflows() -> None:
    big = np.finfo(np.float64).max
    r = k.SO3.exp(np.array([big, big, 0.0])).as_matrix()
    assert np.all(np.isfinite(r))
    assert np.allclose(r @ r.T, np.eye(3), atol=1e-14)


@pytest.mark.parametrize("group", [k.SO2, k.SE2, k.SO3, k.SE3])
def test_equality_indexing_pickling_and_action_by_matmul(group) -> None:  # type: ignore[no-untyped-def]
    """`==` is exact equality of the stored numbers (a bool for one element, an array for a
    batch); a batch takes numpy's indices on its leading axes; pickling and copying keep the
    value; `X @ points` acts on points."""
    import copy
    import pickle

    rng = np.random.default_rng(7)
    x = group.exp(rng.normal(size=(6, group.DOF)))
    assert x[0] == x[0] and not (x[0] != x[0])
    assert (x[0] == x[1]) is False
    assert (x == x[2]).tolist() == [False, False, True, False, False, False]
    assert (x != x[2]).tolist() == [True, True, False, True, True, True]
    assert x.__eq__(3) is NotImplemented
    mask = np.array([True, False, True, False, False, True])
    assert np.array_equal(x[mask].as_array(), x.as_array()[mask])
    assert np.array_equal(x[[4, 0, 4]].as_array(), x.as_array()[[4, 0, 4]])
    grid = group.exp(rng.normal(size=(2, 3, group.DOF)))
    assert grid[1, 2] == group.from_array(grid.as_array()[1, 2])
    assert grid[:, 1].shape == (2,)
    assert grid[grid.as_array()[..., 0] > 0].shape == ((grid.as_array()[..., 0] > 0).sum(),)
    with pytest.raises(IndexError):
        x[np.array([9])]
    for y in (x, x[3], pickle.loads(pickle.dumps(x)), copy.deepcopy(x), copy.copy(x)):
        assert np.all(pickle.loads(pickle.dumps(y)) == y)
    n = x.act(np.ones(3 if group in (k.SO3, k.SE3) else 2)).shape[-1]
    points = rng.normal(size=(6, n))
    assert np.array_equal(x @ points, x.act(points))
    assert group.identity(3).shape == (3,)
    with pytest.raises(TypeError):
        k.SE3Cotangent.identity() @ np.zeros(6)  # type: ignore[operator]


def test_keyword_coordinates_name_the_tangent_order() -> None:
    """`exp_coords(omega=, v=)` and `log_coords()` name the parts of `(ω, v)`, so that a user
    of the `(v, ω)` order (jaxlie, manif, Sophus, Pinocchio) cannot swap them silently."""
    rng = np.random.default_rng(3)
    w, v = 0.5 * rng.normal(size=(5, 3)), rng.normal(size=(5, 3))
    q = k.SE3.exp_coords(omega=w, v=v)
    assert np.array_equal(q.as_array(), k.SE3.exp(np.concatenate([w, v], axis=-1)).as_array())
    w2, v2 = q.log_coords()
    assert np.allclose(w2, w, atol=1e-12) and np.allclose(v2, v, atol=1e-12)
    # broadcast: one rotation rate against five velocities
    assert k.SE3.exp_coords(omega=w[0], v=v).shape == (5,)
    planar = k.SE2.exp_coords(omega=np.array([0.3, -1.0]), v=np.array([[1.0, 2.0], [0.0, 1.0]]))
    assert np.array_equal(planar.as_array(), k.SE2.exp(np.array([[0.3, 1.0, 2.0], [-1.0, 0.0, 1.0]])).as_array())
    t, u = planar.log_coords()
    assert t.shape == (2,) and u.shape == (2, 2)
    with pytest.raises(ValueError, match=r"omega: expected shape \(\.\.\., 3\)"):
        k.SE3.exp_coords(omega=np.zeros(2), v=np.zeros(3))
    with pytest.raises(TypeError):
        k.SE3.exp_coords(np.zeros(3), np.zeros(3))  # type: ignore[misc]


def test_jaxlie_names_are_aliases() -> None:
    assert k.SE3.from_rotation_and_translation(k.SO3.identity(), np.zeros(3)) == k.SE3.identity()
    assert k.SE2.from_rotation_and_translation(k.SO2.identity(), np.zeros(2)) == k.SE2.identity()
    assert k.SO3.sample_uniform(3, rng=0).shape == (3,)


def test_a_real_base_class() -> None:
    for g in (k.SO2, k.SE2, k.SO3, k.SE3):
        assert isinstance(g.identity(), k.LieGroup) and isinstance(g.identity(), k.MatrixLieGroup)
    for c in (k.SO2Cotangent, k.SE2Cotangent, k.SO3Cotangent, k.SE3Cotangent):
        assert isinstance(c.identity(), k.LieGroup) and not isinstance(c.identity(), k.MatrixLieGroup)
    assert not isinstance(np.eye(3), k.LieGroup)
