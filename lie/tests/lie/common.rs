//! Strategies, reference computations and comparisons shared by the tests.

use kirchhoff_lie::nalgebra::{DMatrix, SMatrix, SVector, Vector3};
use kirchhoff_lie::{Cotangent, LieGroup, Momentum, Real, SE3, SO3, Scalar, Twist};
use proptest::prelude::*;
use std::f64::consts::PI;

/// Flat coordinates of a group element, for comparisons.
pub trait Coords {
    /// The stored numbers.
    fn coords(&self) -> Vec<f64>;
}
impl<S: Real> Coords for SO3<S> {
    fn coords(&self) -> Vec<f64> {
        self.matrix().iter().map(|x| x.to_f64()).collect()
    }
}
impl<S: Real> Coords for SE3<S> {
    fn coords(&self) -> Vec<f64> {
        let mut c = self.rotation.coords();
        c.extend(self.translation.iter().map(|x| x.to_f64()));
        c
    }
}
impl<G: LieGroup<N> + Coords, const N: usize> Coords for Cotangent<G, N>
where
    G::Scalar: Real,
{
    fn coords(&self) -> Vec<f64> {
        let mut c = self.q.coords();
        c.extend(self.p.0.iter().map(|x| x.to_f64()));
        c
    }
}

/// Largest absolute difference between two coordinate lists.
pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Largest absolute entry.
pub fn max_abs(a: &[f64]) -> f64 {
    a.iter().map(|x| x.abs()).fold(0.0, f64::max)
}

/// Entries of a matrix as f64.
pub fn mat<S: Real, const R: usize, const C: usize>(m: &SMatrix<S, R, C>) -> Vec<f64> {
    m.iter().map(|x| x.to_f64()).collect()
}

/// Entries of a vector as f64.
pub fn vecf<S: Real, const R: usize>(v: &SVector<S, R>) -> Vec<f64> {
    v.iter().map(|x| x.to_f64()).collect()
}

/// Converts f64 coordinates to a twist over `S`.
pub fn twist<S: Scalar, const N: usize>(v: &[f64; N]) -> Twist<S, N> {
    Twist::from_fn(|i| S::from_f64(v[i]))
}

/// Converts f64 coordinates to a momentum over `S`.
pub fn momentum<S: Scalar, const N: usize>(v: &[f64; N]) -> Momentum<S, N> {
    Momentum::from_fn(|i| S::from_f64(v[i]))
}

/// A reference matrix exponential (nalgebra's Padé scaling-and-squaring) of a square matrix.
pub fn expm<const N: usize>(a: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
    let d = DMatrix::from_iterator(N, N, a.iter().copied()).exp();
    SMatrix::from_iterator(d.iter().copied())
}

/// `Σₖ Aᵏ/(k+1)!` summed to convergence: the definition of the left Jacobian (`A = ad_u`).
pub fn phi1<const N: usize>(a: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
    let mut term = SMatrix::<f64, N, N>::identity();
    let mut sum = term;
    for k in 1..60 {
        term = term * a / (k as f64 + 1.0);
        sum += term;
        if term.abs().max() < 1e-40 {
            break;
        }
    }
    sum
}

/// A unit vector in a random direction (oblique in general).
pub fn unit_vector() -> impl Strategy<Value = Vector3<f64>> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not degenerate", |(a, b, c)| a * a + b * b + c * c > 1e-2)
        .prop_map(|(a, b, c)| Vector3::new(a, b, c).normalize())
}

/// Rotation angles covering every regime: near zero (1e-12..1e-3), straddling every switch
/// point by a relative 1e-3, generic, near π, exactly π, above 2π.
pub fn angle<S: Real>() -> BoxedStrategy<f64> {
    let switches = [
        S::EPS_ROOT[5],
        kirchhoff_lie::series::CANCELLATION_SWITCH,
        // the quaternion-log switch: tan(θ/2) = EPS_ROOT[3]
        2.0 * S::EPS_ROOT[3].atan(),
    ];
    let straddle = proptest::sample::select(
        switches
            .iter()
            .flat_map(|t| [t * (1.0 - 1e-3), t * (1.0 + 1e-3)])
            .collect::<Vec<_>>(),
    );
    prop_oneof![
        (-12.0..-3.0f64).prop_map(|e| 10f64.powf(e)),
        straddle,
        0.0..PI,
        (1.0..9.0f64).prop_map(|e| PI - 10f64.powf(-e)),
        Just(PI),
        (2.0 * PI..4.0 * PI),
    ]
    .boxed()
}

/// Angles strictly inside the injectivity radius (`log(exp u) = u` holds): up to `π - 1e-9` in
/// f64, `π - 2.3e-5` in f32 (the same margin in units of `√ε`).
pub fn angle_injective<S: Real>() -> BoxedStrategy<f64> {
    let limit = PI - 1e-9 * (S::EPSILON / f64::EPSILON).sqrt();
    angle::<S>()
        .prop_filter("inside π", move |t| *t <= limit)
        .boxed()
}

/// A rotation vector from an angle strategy and a random axis.
pub fn rotation_vector(angles: BoxedStrategy<f64>) -> impl Strategy<Value = [f64; 3]> {
    (angles, unit_vector()).prop_map(|(t, a)| [a.x * t, a.y * t, a.z * t])
}

/// A vector with entries in `[-r, r]`.
pub fn vector<const N: usize>(r: f64) -> impl Strategy<Value = [f64; N]> {
    proptest::array::uniform::<_, N>(-r..r)
}

/// An SE(3) twist: rotation part over every regime, translation part in `[-3, 3]³`.
pub fn se3_twist(angles: BoxedStrategy<f64>) -> impl Strategy<Value = [f64; 6]> {
    (rotation_vector(angles), vector::<3>(3.0))
        .prop_map(|(w, v)| [w[0], w[1], w[2], v[0], v[1], v[2]])
}

/// A random SO(3) element (exp of a rotation vector from every regime).
pub fn any_so3<S: Real>() -> impl Strategy<Value = SO3<S>> {
    rotation_vector(angle::<S>()).prop_map(|w| SO3::exp(&twist(&w)))
}

/// A random SE(3) element.
pub fn any_se3<S: Real>() -> impl Strategy<Value = SE3<S>> {
    se3_twist(angle::<S>()).prop_map(|u| SE3::exp(&twist(&u)))
}
