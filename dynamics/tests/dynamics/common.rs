//! Strategies and helpers: random states, and time derivatives by dual numbers.

use kirchhoff_dynamics::error::Desired;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::vehicle;
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{Dual, LieGroup, Momentum, SE3, SE3Cotangent, SO3, Twist, Wrench};
use proptest::prelude::*;

/// A random rotation (exp of a vector of norm < 3).
pub fn rotation() -> impl Strategy<Value = SO3<f64>> {
    proptest::array::uniform3(-1.7..1.7f64).prop_map(|w| SO3::exp(&Twist(Vector3::from(w))))
}

/// A random pose with translation in `[-4, 4]³`.
pub fn pose() -> impl Strategy<Value = SE3<f64>> {
    (rotation(), proptest::array::uniform3(-4.0..4.0f64))
        .prop_map(|(r, x)| SE3::new(r, Vector3::from(x)))
}

/// A random 6-vector with entries in `[-r, r]`.
pub fn six(r: f64) -> impl Strategy<Value = [f64; 6]> {
    proptest::array::uniform6(-r..r)
}

/// A random state `(Q, P)`.
pub fn state() -> impl Strategy<Value = SE3Cotangent<f64>> {
    (pose(), six(10.0)).prop_map(|(q, p)| SE3Cotangent::new(q, Momentum::from_fn(|i| p[i])))
}

/// A random desired sample `(Q_d, P_d, W_d)` (not necessarily from a trajectory).
pub fn desired() -> impl Strategy<Value = Desired<SE3<f64>, 6>> {
    (pose(), six(10.0), six(20.0)).prop_map(|(q, p, w)| Desired {
        q,
        p: Momentum::from_fn(|i| p[i]),
        w: Momentum::from_fn(|i| w[i]),
    })
}

/// A random symmetric positive-definite 3x3 matrix `AAᵀ + c I`.
pub fn spd(scale: f64) -> impl Strategy<Value = Matrix3<f64>> {
    (proptest::array::uniform9(-1.0..1.0f64), 0.1..1.0f64).prop_map(move |(a, c)| {
        let a = Matrix3::from_row_slice(&a);
        (a * a.transpose() + Matrix3::identity() * c) * scale
    })
}

/// Random gains satisfying the theorem, including a non-diagonal `K^R_p` with one negative
/// eigenvalue allowed (`λᵢ + λⱼ > 0`).
pub fn gains() -> impl Strategy<Value = SE3Gains<f64>> {
    (
        rotation(),
        0.5..10.0f64,
        0.5..10.0f64,
        -0.45..1.0f64,
        spd(5.0),
        spd(5.0),
        spd(5.0),
    )
        .prop_map(|(r, l1, l2, f3, krd, kxp, kxd)| {
            // eigenvalues l1, l2 > 0 and l3 = f3 min(l1, l2) > -min: every pairwise sum positive
            let l3 = f3 * l1.min(l2);
            let k = r.matrix()
                * Matrix3::from_diagonal(&Vector3::new(l1, l2, l3))
                * r.matrix().transpose();
            let k = (k + k.transpose()) * 0.5;
            SE3Gains::new(k, krd, kxp, kxd).expect("gains satisfy the theorem")
        })
}

/// The BlueROV2 inertia.
pub fn bluerov() -> Inertia<f64, 6> {
    vehicle::inertia()
}

/// `Q (I + ε U^∧)`, exactly on the group to first order: `R (I + ε ω^×)` is orthogonal when
/// `ε² = 0`.
pub fn lift(q: &SE3<f64>, u: &Twist<f64, 6>) -> SE3<Dual<f64>> {
    let (w, v) = u.split();
    let r = q.rotation.matrix();
    let rd = r * kirchhoff_lie::skew(&w);
    let xd = r * v;
    SE3::new(
        SO3::from_matrix_unchecked(Matrix3::from_fn(|i, j| Dual::new(r[(i, j)], rd[(i, j)]))),
        Vector3::from_fn(|i, _| Dual::new(q.translation[i], xd[i])),
    )
}

/// A momentum with a derivative part.
pub fn lift_momentum(p: &Momentum<f64, 6>, pdot: &Momentum<f64, 6>) -> Momentum<Dual<f64>, 6> {
    Momentum::from_fn(|i| Dual::new(p.get(i), pdot.get(i)))
}

/// A wrench as dual constants.
pub fn constant_wrench(w: &Wrench<f64, 6>) -> Wrench<Dual<f64>, 6> {
    Momentum::from_fn(|i| Dual::constant(w.get(i)))
}

/// Max-abs entry of a slice.
pub fn max_abs(a: impl IntoIterator<Item = f64>) -> f64 {
    a.into_iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Check `|a - b| ≤ tol (1 + |b|)` entrywise.
pub fn assert_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len());
    let scale = 1.0 + max_abs(b.iter().copied());
    let d = max_abs(a.iter().zip(b).map(|(x, y)| x - y));
    assert!(d <= tol * scale, "{what}: {d:e} > {:e}", tol * scale);
}

/// Coordinates of an SE(3) element.
pub fn se3_coords(q: &SE3<f64>) -> Vec<f64> {
    q.rotation
        .matrix()
        .iter()
        .chain(q.translation.iter())
        .copied()
        .collect()
}

/// The state lifted along the open-loop vector field under wrench `w`:
/// `(Q(I + ε U^∧), P + ε (ad*_U P + W))`.
pub fn lift_state(
    x: &SE3Cotangent<f64>,
    inertia: &Inertia<f64, 6>,
    w: &Wrench<f64, 6>,
) -> SE3Cotangent<Dual<f64>> {
    let u = inertia.velocity(&x.p);
    let pdot = SE3::coad(&u, &x.p) + *w;
    SE3Cotangent::new(lift(&x.q, &u), lift_momentum(&x.p, &pdot))
}

/// A desired sample lifted along its own dynamics: `Q̇_d = Q_d U_d^∧`, `Ṗ_d = ad*_{U_d} P_d + W_d`.
pub fn lift_desired(
    d: &Desired<SE3<f64>, 6>,
    inertia: &Inertia<f64, 6>,
) -> Desired<SE3<Dual<f64>>, 6> {
    let x = lift_state(&SE3Cotangent::new(d.q, d.p), inertia, &d.w);
    Desired {
        q: x.q,
        p: x.p,
        w: constant_wrench(&d.w),
    }
}
