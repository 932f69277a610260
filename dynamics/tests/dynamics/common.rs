//! Helpers: the reference suite's strategies and lifts (`kirchhoff-proofs`), and time
//! derivatives by dual numbers.

pub use kirchhoff_proofs::exact::lift_pose;
pub use kirchhoff_proofs::strategies::{desired, gains, rotation, spd, state};

use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_dynamics::vehicle;
use kirchhoff_lie::{Dual, LieGroup, Momentum, SE3, SE3Cotangent, Wrench};
use proptest::prelude::*;

/// A random 6-vector with entries in `[-r, r]`.
pub fn six(r: f64) -> impl Strategy<Value = [f64; 6]> {
    proptest::array::uniform6(-r..r)
}

/// The BlueROV2 inertia.
pub fn bluerov() -> Inertia<f64, 6> {
    vehicle::bluerov2::inertia()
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
    SE3Cotangent::new(lift_pose(&x.q, &u), lift_momentum(&x.p, &pdot))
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
