"""Kirchhoff's SO3 against ``scipy.spatial.transform.Rotation`` for every method of the scipy
API it has: on random batches and at the edge cases (gimbal lock, π, 0), equal to rounding,
or to scipy's documented differences (quaternions are always canonical here; a matrix that is
not a rotation is projected only when asked)."""

from __future__ import annotations

import copy
import pickle
import warnings

import numpy as np
import pytest

import kirchhoff as k

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation
Slerp = pytest.importorskip("scipy.spatial.transform").Slerp

SEQUENCES = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]


def ours(r: Rotation) -> k.SO3:
    return k.SO3.from_matrix(r.as_matrix(), normalize=True)


@pytest.mark.parametrize("seq", SEQUENCES + [s.upper() for s in SEQUENCES])
def test_euler_angles_are_scipys(seq: str) -> None:
    rng = np.random.default_rng(abs(hash(seq)) % 2**32)
    angles = rng.uniform(-np.pi, np.pi, size=(300, 3))
    angles[:, 1] = rng.uniform(0, np.pi, 300) if seq[0] == seq[2] else rng.uniform(-np.pi / 2, np.pi / 2, 300)
    r = Rotation.from_euler(seq, angles)
    x = k.SO3.from_euler(seq, angles)
    assert np.abs(x.as_matrix() - r.as_matrix()).max() <= 1e-15 * 8
    # the angles back: scipy's, to rounding (ill-conditioned next to gimbal lock, so compared
    # through the rotation they give as well)
    mine, theirs = x.as_euler(seq), r.as_euler(seq)
    assert np.abs(k.SO3.from_euler(seq, mine).as_matrix() - r.as_matrix()).max() <= 1e-14
    assert np.abs(mine - theirs).max() <= 1e-10
    assert np.allclose(x.as_euler(seq, degrees=True), r.as_euler(seq, degrees=True), atol=1e-8)
    assert np.allclose(k.SO3.from_euler(seq, np.rad2deg(angles), degrees=True).as_matrix(), r.as_matrix(), atol=1e-15 * 8)


@pytest.mark.parametrize("seq", SEQUENCES + [s.upper() for s in SEQUENCES])
def test_gimbal_lock_is_warned_and_resolved_as_scipy_does(seq: str) -> None:
    rng = np.random.default_rng(5)
    for middle in ([0.0, np.pi] if seq[0] == seq[2] else [np.pi / 2, -np.pi / 2]):
        angles = rng.uniform(-np.pi, np.pi, size=(20, 3))
        angles[:, 1] = middle
        r = Rotation.from_euler(seq, angles)
        with warnings.catch_warnings(record=True) as theirs:
            warnings.simplefilter("always")
            want = r.as_euler(seq)
        with pytest.warns(UserWarning, match="Gimbal lock"):
            got = ours(r).as_euler(seq)
        assert theirs, "scipy warns too"
        assert np.abs(got - want).max() <= 1e-9, (seq, middle)
        assert np.abs(k.SO3.from_euler(seq, got).as_matrix() - r.as_matrix()).max() <= 1e-14


def test_one_axis_and_malformed_sequences() -> None:
    a = np.array([0.3, -1.2, np.pi])
    assert np.allclose(k.SO3.from_euler("z", a).as_matrix(), Rotation.from_euler("z", a[:, None]).as_matrix(), atol=1e-16)
    assert np.array_equal(k.SO3.from_euler("z", a[:, None]).as_matrix(), k.SO3.from_euler("z", a).as_matrix())
    assert np.allclose(k.SO3.from_euler("XY", [[0.1, 0.2]]).as_matrix(), Rotation.from_euler("XY", [[0.1, 0.2]]).as_matrix())
    for bad in ["xYz", "xxy", "abc", "xyzx", ""]:
        with pytest.raises(ValueError, match="seq"):
            k.SO3.from_euler(bad, [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="angles"):
        k.SO3.from_euler("xyz", [0.0, 0.0])
    with pytest.raises(ValueError, match="angles"):
        k.SO3.from_euler("xyz", [0.0, np.nan, 0.0])


def test_rotation_vectors_quaternions_and_matrices_are_scipys() -> None:
    rng = np.random.default_rng(1)
    v = rng.normal(size=(500, 3))
    v[:5] = [[0, 0, 0], [1e-300, 0, 0], [np.pi, 0, 0], [0, -np.pi, 0], [1e-9, 2e-9, 0]]
    r = Rotation.from_rotvec(v)
    x = k.SO3.from_rotvec(v)
    assert np.abs(x.as_matrix() - r.as_matrix()).max() <= 1e-15 * 8
    # the rotation vector back: scipy's (below π, where it is unique)
    inside = np.linalg.norm(v, axis=-1) < np.pi - 1e-6
    assert np.allclose(x.as_rotvec()[inside], r.as_rotvec()[inside], atol=1e-14)
    assert np.allclose(x.magnitude(), r.magnitude(), atol=1e-14)
    # quaternions: scipy's canonical ones, scalar last or first
    assert np.allclose(x.as_quat(), r.as_quat(canonical=True), atol=1e-15 * 8)
    assert np.allclose(x.as_quat(scalar_first=True), r.as_quat(canonical=True, scalar_first=True), atol=1e-15 * 8)
    q = rng.normal(size=(50, 4))
    assert np.allclose(k.SO3.from_quat(q).as_matrix(), Rotation.from_quat(q).as_matrix(), atol=1e-15 * 8)
    assert np.allclose(k.SO3.from_quat(q, scalar_first=True).as_matrix(), Rotation.from_quat(q, scalar_first=True).as_matrix(), atol=1e-15 * 8)
    # a matrix that drifted: scipy projects it; here, when asked
    m = r.as_matrix()[:10] + 1e-6
    with pytest.raises(ValueError, match="normalize=True"):
        k.SO3.from_matrix(m)
    assert np.allclose(k.SO3.from_matrix(m, normalize=True).as_matrix(), Rotation.from_matrix(m).as_matrix(), atol=1e-12)


def test_inverse_composition_magnitude_and_application_are_scipys() -> None:
    r = Rotation.random(300, rng=np.random.default_rng(2))
    x = ours(r)
    assert np.allclose(x.inv().as_matrix(), r.inv().as_matrix(), atol=1e-15 * 8)
    s = Rotation.random(300, rng=np.random.default_rng(3))
    assert np.allclose((x @ ours(s)).as_matrix(), (r * s).as_matrix(), atol=1e-14)
    p = np.random.default_rng(4).normal(size=(300, 3))
    assert np.allclose(x @ p, r.apply(p), atol=1e-14)
    assert np.allclose(x.magnitude(), r.magnitude(), atol=1e-13)
    e = k.SO3.identity(4)
    assert e.shape == (4,) and np.all(e.magnitude() == 0)


def test_mean_and_approx_equal_are_scipys() -> None:
    rng = np.random.default_rng(6)
    r = Rotation.from_rotvec(0.3 * rng.normal(size=(40, 3))) * Rotation.from_rotvec([0.5, -1.0, 2.0])
    w = rng.uniform(0.1, 2.0, 40)
    for weights in (None, w):
        want = r.mean(weights=weights).as_matrix()
        assert np.allclose(ours(r).mean(weights).as_matrix(), want, atol=1e-12)
    with pytest.raises(ValueError, match="weights"):
        ours(r).mean(-w)
    near = Rotation.from_rotvec([1e-9, 0, 0]) * r
    assert np.array_equal(ours(r).approx_equal(ours(near)), r.approx_equal(near))
    far = Rotation.from_rotvec([1e-3, 0, 0]) * r
    assert np.array_equal(ours(r).approx_equal(ours(far)), r.approx_equal(far))
    assert np.all(ours(r).approx_equal(ours(far), atol=0.1, degrees=True))


def test_random_rotations_are_uniform_and_seeded() -> None:
    a, b = k.SO3.random(100_000, rng=7), k.SO3.random(100_000, rng=7)
    assert a.shape == (100_000,) and np.all(a == b)
    assert k.SO3.random().shape == ()
    # Haar measure: the angle has density (1 - cos θ)/π on [0, π], mean π/2 + 2/π
    theta = a.magnitude()
    assert abs(theta.mean() - (np.pi / 2 + 2 / np.pi)) < 0.01
    # and the axis is uniform: the rotated z axis has mean zero
    assert np.abs((a @ np.array([0.0, 0.0, 1.0])).mean(axis=0)).max() < 0.01
    assert np.all(k.SO3.sample_uniform(10, rng=1) == k.SO3.random(10, rng=1))


def test_concatenate_indexing_equality_pickling() -> None:
    r = Rotation.random(6, rng=np.random.default_rng(8))
    x = ours(r)
    both = k.SO3.concatenate([x, x[0], x[2:4]])
    want = Rotation.concatenate([r, r[0], r[2:4]])
    assert both.shape == (9,) and np.allclose(both.as_matrix(), want.as_matrix(), atol=1e-15 * 8)
    mask = np.array([True, False, True, True, False, False])
    assert np.allclose(x[mask].as_matrix(), r[mask].as_matrix(), atol=1e-15 * 8)
    assert np.allclose(x[[5, 1]].as_matrix(), r[[5, 1]].as_matrix(), atol=1e-15 * 8)
    assert len(x) == len(r) == 6 and [y.shape for y in x] == [()] * 6
    assert x[1] == x[1] and not np.any(x[[0, 2, 3]] == x[1])
    for y in (pickle.loads(pickle.dumps(x)), copy.deepcopy(x)):
        assert np.all(y == x)


def test_interpolation_is_scipys_slerp() -> None:
    r = Rotation.random(5, rng=np.random.default_rng(9))
    times = np.array([0.0, 0.5, 2.0, 2.5, 4.0])
    t = np.linspace(0.0, 4.0, 101)
    want = Slerp(times, r)(t).as_matrix()
    f = k.Interpolator(times, ours(r))
    assert np.allclose(f(t).as_matrix(), want, atol=1e-12)
    assert f(1.0).shape == () and f(t.reshape(1, 101)).shape == (1, 101)
    with pytest.raises(ValueError, match="range"):
        f(4.5)
    with pytest.raises(ValueError, match="increasing"):
        k.Interpolator([0.0, 0.0, 1.0, 2.0, 3.0], ours(r))
    # every group: the geodesic through both ends
    q = k.SE3.exp(np.random.default_rng(10).normal(size=(2, 6)))
    g = k.Interpolator([0.0, 1.0], q)
    assert np.allclose(g(0.0).as_array(), q[0].as_array(), atol=1e-14)
    assert np.allclose(g(1.0).as_array(), q[1].as_array(), atol=1e-12)
    assert np.allclose(q[0].interpolate(q[1], 0.5).as_array(), g(0.5).as_array(), atol=1e-14)
