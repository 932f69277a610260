//! Reusable proptest strategies: rotations, poses, momenta, gains satisfying the theorem,
//! desired samples and helix trajectories (f64).

use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_dynamics::trajectory::{Helix, HelixTrajectory};
use kirchhoff_dynamics::vehicle;
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, SO3, Twist};
use proptest::prelude::*;

/// A rotation `exp(ω)` with `|ωᵢ| < 1.8`.
pub fn rotation() -> impl Strategy<Value = SO3<f64>> {
    proptest::array::uniform3(-1.8..1.8f64).prop_map(|w| SO3::exp(&Twist(Vector3::from(w))))
}

/// A pose with translation in `[-4, 4]³`.
pub fn pose() -> impl Strategy<Value = SE3<f64>> {
    (rotation(), proptest::array::uniform3(-4.0..4.0f64))
        .prop_map(|(r, x)| SE3::new(r, Vector3::from(x)))
}

/// A momentum with entries in `[-r, r]`.
pub fn momentum(r: f64) -> impl Strategy<Value = Momentum<f64, 6>> {
    proptest::array::uniform6(-r..r).prop_map(|p| Momentum::from_fn(|i| p[i]))
}

/// A state `(Q, P)`.
pub fn state() -> impl Strategy<Value = SE3Cotangent<f64>> {
    (pose(), momentum(10.0)).prop_map(|(q, p)| SE3Cotangent::new(q, p))
}

/// A desired sample with an arbitrary feed-forward (every sample is on some trajectory).
pub fn desired() -> impl Strategy<Value = Desired<SE3<f64>, 6>> {
    (pose(), momentum(10.0), momentum(20.0)).prop_map(|(q, p, w)| Desired { q, p, w })
}

/// A symmetric positive-definite matrix.
pub fn spd(scale: f64) -> impl Strategy<Value = Matrix3<f64>> {
    (proptest::array::uniform9(-1.0..1.0f64), 0.1..1.0f64).prop_map(move |(a, c)| {
        let a = Matrix3::from_row_slice(&a);
        (a * a.transpose() + Matrix3::identity() * c) * scale
    })
}

/// Gains satisfying the theorem, `K^R_p` symmetric (not diagonal) with one eigenvalue possibly
/// negative but every pairwise sum positive.
///
/// # Panics
///
/// Never for the values it draws: they are positive definite by construction.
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
        .prop_map(|(r, l1, l2, f, krd, kxp, kxd)| {
            let l3 = f * l1.min(l2);
            let k = r.matrix()
                * Matrix3::from_diagonal(&Vector3::new(l1, l2, l3))
                * r.matrix().transpose();
            SE3Gains::new((k + k.transpose()) * 0.5, krd, kxp, kxd)
                .expect("gains satisfy the theorem")
        })
}

/// A helix for the BlueROV2 (radius, rate, vertical rate and heading random).
pub fn helix() -> impl Strategy<Value = HelixTrajectory> {
    (0.5..4.0f64, -0.5..0.5f64, -0.2..0.2f64, -3.0..3.0f64).prop_map(|(r, w, c, h)| {
        Helix {
            radius: r,
            rate: w,
            climb_rate: c,
            heading_offset: h,
        }
        .trajectory(&vehicle::bluerov2::inertia())
    })
}
