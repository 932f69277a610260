//! Jacobians checked three ways: by first-order perturbation with a tolerance of the order of
//! the perturbation squared (a wrong Jacobian fails by O(δ)), by dual numbers (exact directional
//! derivatives), and against the series definition `Σ ad_uᵏ/(k+1)!` at small angles (1e-15
//! relative).

use super::common::*;
use kirchhoff_lie::nalgebra::SMatrix;
use kirchhoff_lie::{Dual, LieGroup, LieJacobians, Real, SE3, SO3, Scalar, Twist};
use proptest::prelude::*;

/// `exp(u + δ) ⊖ exp(u) = J_r(u) δ + O(δ²)`, `exp(u + δ) exp(u)⁻¹ = exp(J_l(u) δ + O(δ²))`, and
/// `J_r⁻¹`, `J_l⁻¹` invert them.
fn perturbation<G: LieJacobians<N>, const N: usize>(
    u: &Twist<G::Scalar, N>,
    d: &Twist<G::Scalar, N>,
    tol: f64,
) where
    G::Scalar: Real,
{
    let (x, xd) = (G::exp(u), G::exp(&(*u + *d)));
    let dn = d.0.iter().map(|v| v.to_f64().abs()).fold(0.0, f64::max);
    let bound = tol * dn * dn;
    let right = xd.rminus(&x);
    let pred = G::right_jacobian(u) * d.0;
    let e = max_diff(&vecf(&right.0), &vecf(&pred));
    assert!(e <= bound, "J_r: residual {e:e} > {bound:e} (|δ| = {dn:e})");
    let left = xd.compose(&x.inverse()).log();
    let pred = G::left_jacobian(u) * d.0;
    let e = max_diff(&vecf(&left.0), &vecf(&pred));
    assert!(e <= bound, "J_l: residual {e:e} > {bound:e}");
    let scale = 1.0
        + mat(&G::left_jacobian(u))
            .iter()
            .fold(0.0f64, |a, b| a.max(b.abs()));
    let id = SMatrix::<G::Scalar, N, N>::identity();
    for (j, ji) in [
        (G::left_jacobian(u), G::left_jacobian_inverse(u)),
        (G::right_jacobian(u), G::right_jacobian_inverse(u)),
    ] {
        let e = max_diff(&mat(&(j * ji)), &mat(&id));
        assert!(
            e <= 1e3 * G::Scalar::EPSILON * scale * scale,
            "J J⁻¹ = I: {e:e}"
        );
    }
}

/// `d/dt [exp(u)⁻¹ exp(u + t δ)]^∨ at t = 0 = J_r(u) δ`, with dual numbers.
fn dual_right_jacobian<G, D, const N: usize>(u: &[f64; N], d: &[f64; N], tol: f64)
where
    G: LieJacobians<N, Scalar = f64>,
    D: LieGroup<N, Scalar = Dual<f64>>,
{
    let ud: Twist<Dual<f64>, N> = Twist::from_fn(|i| Dual::new(u[i], d[i]));
    let x0 = D::exp(&Twist::from_fn(|i| Dual::constant(u[i])));
    let r = x0.inverse().compose(&D::exp(&ud)).log();
    let got: Vec<f64> = r.0.iter().map(|v| v.du).collect();
    let want = G::right_jacobian(&twist(u)) * twist::<f64, N>(d).0;
    let e = max_diff(&got, &vecf(&want));
    assert!(e <= tol * (1.0 + max_abs(&got)), "dual J_r: {e:e}");
}

/// Closed form against the defining series, relative Frobenius error.
fn against_series<G: LieJacobians<N, Scalar = f64>, const N: usize>(u: &Twist<f64, N>, tol: f64) {
    let ad = G::ad_matrix(u);
    let want = phi1(&ad);
    let got = G::left_jacobian(u);
    let rel = (got - want).norm() / want.norm();
    assert!(rel <= tol, "J_l vs series: {rel:e}");
    let want_r = phi1(&(-ad));
    let rel = (G::right_jacobian(u) - want_r).norm() / want_r.norm();
    assert!(rel <= tol, "J_r vs series: {rel:e}");
    let inv = want.try_inverse().unwrap();
    let rel = (G::left_jacobian_inverse(u) - inv).norm() / inv.norm();
    assert!(rel <= tol, "J_l⁻¹ vs inverse of series: {rel:e}");
}

fn small<S: Scalar, const N: usize>(v: &[f64; N], k: f64) -> Twist<S, N> {
    Twist::from_fn(|i| S::from_f64(v[i] * k))
}

proptest! {
    #[test]
    fn perturbation_f64(w in rotation_vector(angle_injective::<f64>()), u in se3_twist(angle_injective::<f64>()),
                        d3 in vector::<3>(1.0), d6 in vector::<6>(1.0)) {
        // δ of size 1e-5: a correct Jacobian leaves ~1e-10, a wrong one ~1e-5.
        perturbation::<SO3<f64>, 3>(&twist(&w), &small(&d3, 1e-5), 50.0);
        perturbation::<SE3<f64>, 6>(&twist(&u), &small(&d6, 1e-5), 500.0);
    }

    #[test]
    fn perturbation_f32(w in rotation_vector(angle_injective::<f32>()), u in se3_twist(angle_injective::<f32>()),
                        d3 in vector::<3>(1.0), d6 in vector::<6>(1.0)) {
        // δ of size 3e-3 in f32 (δ² ≈ 1e-5 ≫ ε ≈ 1e-7).
        let w = w.map(|x| x.clamp(-3.0, 3.0));
        perturbation::<SO3<f32>, 3>(&twist(&w), &small(&d3, 3e-3), 50.0);
        perturbation::<SE3<f32>, 6>(&twist(&u), &small(&d6, 3e-3), 500.0);
    }

    #[test]
    fn dual_numbers_confirm_right_jacobian(w in rotation_vector(angle_injective::<f64>()), u in se3_twist(angle_injective::<f64>()),
                                           d3 in vector::<3>(1.0), d6 in vector::<6>(1.0)) {
        // stay away from π, where log is ill-conditioned for a finite-precision derivative
        let n = w.iter().map(|x| x * x).sum::<f64>().sqrt();
        let w = if n > 3.0 { w.map(|x| x * 3.0 / n) } else { w };
        dual_right_jacobian::<SO3<f64>, SO3<Dual<f64>>, 3>(&w, &d3, 1e-12);
        dual_right_jacobian::<SE3<f64>, SE3<Dual<f64>>, 6>(&u, &d6, 1e-12);
    }

    /// Angles from 1e-12 to 1e-2: closed forms accurate to 1e-15 relative.
    #[test]
    fn small_angle_jacobians(e in -12.0..-2.0f64, a in unit_vector(), v in vector::<3>(1.0)) {
        let t = 10f64.powf(e);
        let w = a * t;
        against_series::<SO3<f64>, 3>(&Twist(w), 1e-15);
        against_series::<SE3<f64>, 6>(&twist(&[w.x, w.y, w.z, v[0], v[1], v[2]]), 1e-15);
    }

    /// Larger angles (up to 3 rad) and both sides of the cancellation switch.
    #[test]
    fn jacobians_against_series(t in prop_oneof![0.01..3.0f64, Just(1.0 - 1e-3), Just(1.0 + 1e-3)], a in unit_vector(), v in vector::<3>(1.0)) {
        let w = a * t;
        against_series::<SO3<f64>, 3>(&Twist(w), 1e-14);
        against_series::<SE3<f64>, 6>(&twist(&[w.x, w.y, w.z, v[0], v[1], v[2]]), 1e-14);
    }
}

#[test]
fn a_wrong_jacobian_fails_the_perturbation_check() {
    // J_l used where J_r belongs: the check must notice (guards the test's own sharpness).
    let u = twist::<f64, 3>(&[0.4, -0.2, 0.7]);
    let d = twist::<f64, 3>(&[1e-5, 2e-5, -1e-5]);
    let (x, xd) = (SO3::exp(&u), SO3::exp(&(u + d)));
    let e = max_diff(
        &vecf(&xd.rminus(&x).0),
        &vecf(&(SO3::left_jacobian(&u) * d.0)),
    );
    assert!(
        e > 50.0 * 4e-10,
        "the swapped Jacobian was not detected: {e:e}"
    );
}

/// `DJ_l(u)[δ]` against the dual numbers' derivative of `J_l` at `u + ε δ`, relative to the
/// largest entry. The dual numbers differentiate the closed forms too, which cancel where the
/// derivative's series is used ([`kirchhoff_lie::series::DERIVATIVE_SWITCH`]): the angles are
/// where the coefficients' own series or well-conditioned closed forms apply.
fn derivative_against_dual<G, D, const N: usize>(u: &[f64; N], d: &[f64; N], tol: f64)
where
    G: kirchhoff_lie::JacobianDerivative<N, Scalar = f64>,
    D: LieJacobians<N, Scalar = Dual<f64>>,
{
    let got = G::left_jacobian_derivative(&twist(u), &twist(d));
    let dual = D::left_jacobian(&Twist::from_fn(|i| Dual::new(u[i], d[i])));
    let want: Vec<f64> = dual.iter().map(|x| x.du).collect();
    let e = max_diff(&mat(&got), &want);
    assert!(e <= tol * (1.0 + max_abs(&want)), "DJ_l at {u:?}: {e:e}");
}

#[test]
fn the_jacobian_derivative_is_the_dual_numbers_derivative() {
    use kirchhoff_lie::{SE2, SO2};
    let s = kirchhoff_lie::series::DERIVATIVE_SWITCH;
    let angles = [
        0.0,
        1e-9,
        1e-3,
        0.7,
        1.5,
        s * (1.0 - 1e-12),
        s * (1.0 + 1e-12),
        3.0,
        5.5,
    ];
    let (a, d3, d6) = (
        [0.48, -0.6, 0.64],
        [0.3, -1.1, 0.7],
        [0.2, 0.9, -0.4, 1.3, -0.8, 0.5],
    );
    for t in angles {
        let w = [a[0] * t, a[1] * t, a[2] * t];
        derivative_against_dual::<SO3<f64>, SO3<Dual<f64>>, 3>(&w, &d3, 1e-13);
        let u = [w[0], w[1], w[2], 1.5, -0.7, 2.0];
        derivative_against_dual::<SE3<f64>, SE3<Dual<f64>>, 6>(&u, &d6, 1e-13);
        derivative_against_dual::<SE2<f64>, SE2<Dual<f64>>, 3>(&[t, 0.8, -1.4], &d3, 1e-13);
        derivative_against_dual::<SO2<f64>, SO2<Dual<f64>>, 1>(&[t], &[1.0], 0.0);
    }
}

/// `D(J_l⁻¹)(u)[δ]` against the dual numbers' derivative of `J_l⁻¹` at `u + ε δ` (SO(3) and
/// SE(3) in closed form, SE(2) and SO(2) by the trait's product), on both sides of the closed
/// forms' switch at π ([`kirchhoff_lie::series::INV_DERIVATIVE_SWITCH`]) and at large angles.
#[test]
fn the_inverse_jacobian_derivative_is_the_dual_numbers_derivative() {
    use kirchhoff_lie::{JacobianDerivative, SE2, SO2};
    fn check<G, D, const N: usize>(u: &[f64; N], d: &[f64; N], tol: f64)
    where
        G: JacobianDerivative<N, Scalar = f64>,
        D: LieJacobians<N, Scalar = Dual<f64>>,
    {
        let got = G::left_jacobian_inverse_derivative(&twist(u), &twist(d));
        let dual = D::left_jacobian_inverse(&Twist::from_fn(|i| Dual::new(u[i], d[i])));
        let want: Vec<f64> = dual.iter().map(|x| x.du).collect();
        let e = max_diff(&mat(&got), &want);
        assert!(
            e <= tol * (1.0 + max_abs(&want)),
            "D(J_l⁻¹) at {u:?}: {e:e}"
        );
    }
    let s = kirchhoff_lie::series::INV_DERIVATIVE_SWITCH;
    let (a, d3, d6) = (
        [0.48, -0.6, 0.64],
        [0.3, -1.1, 0.7],
        [0.2, 0.9, -0.4, 1.3, -0.8, 0.5],
    );
    // the dual numbers differentiate J_l⁻¹'s closed form (1 - (θ/2)cot(θ/2))/θ², which
    // cancels below one radian: there they are checked to what that form keeps
    for (t, tol) in [
        (0.0, 1e-15),
        (1e-9, 1e-15),
        (1e-3, 1e-15),
        (0.7, 1e-13),
        (2.0, 1e-13),
        (s * (1.0 - 1e-12), 1e-13),
        (s * (1.0 + 1e-12), 1e-13),
        (4.0, 1e-13),
        (10.0, 1e-13),
        (1e3, 1e-12),
    ] {
        let w = [a[0] * t, a[1] * t, a[2] * t];
        check::<SO3<f64>, SO3<Dual<f64>>, 3>(&w, &d3, tol);
        let u = [w[0], w[1], w[2], 1.5, -0.7, 2.0];
        check::<SE3<f64>, SE3<Dual<f64>>, 6>(&u, &d6, tol);
        check::<SE2<f64>, SE2<Dual<f64>>, 3>(&[t, 0.8, -1.4], &d3, tol);
        check::<SO2<f64>, SO2<Dual<f64>>, 1>(&[t], &[1.0], 0.0);
    }
}

/// The closed forms of the cotangent groups' coupling blocks (by the invariant form on SO(3)
/// and SE(3), by SE(3)'s restricted on SE(2), on both sides of its switch at one radian) equal
/// the products they replace ([`kirchhoff_lie::cotangent::cotangent_blocks_by_products`]) where
/// the products do not cancel.
#[test]
fn the_cotangent_blocks_equal_their_products() {
    use kirchhoff_lie::cotangent::cotangent_blocks_by_products;
    use kirchhoff_lie::{JacobianDerivative, Momentum, SE2, SO2};
    fn check<G: JacobianDerivative<N, Scalar = f64>, const N: usize>(u: &[f64; N], p: &[f64; N]) {
        let (xi, eta) = (twist(u), Momentum::from_fn(|i| p[i]));
        let (x, y) = G::cotangent_blocks(&xi, &eta);
        let (xp, yp) = cotangent_blocks_by_products::<G, N>(&xi, &eta);
        for (got, want, what) in [(x, xp, "X"), (y, yp, "Y")] {
            let e = max_diff(&mat(&got), &mat(&want));
            let scale = 1.0 + max_abs(&mat(&want));
            assert!(e <= 1e-13 * scale, "{what} at {u:?}, {p:?}: {e:e}");
        }
    }
    let a = [0.48, -0.6, 0.64];
    for t in [0.0, 1e-6, 0.3, 1.0 - 1e-12, 1.0 + 1e-12, 1.7, 2.9, 4.0] {
        let w = [a[0] * t, a[1] * t, a[2] * t];
        check::<SO3<f64>, 3>(&w, &[0.4, -1.3, 0.8]);
        check::<SE3<f64>, 6>(
            &[w[0], w[1], w[2], 1.5, -0.7, 2.0],
            &[0.4, -1.3, 0.8, -0.2, 0.9, 0.6],
        );
        check::<SE2<f64>, 3>(&[t, 0.8, -1.4], &[0.4, -1.3, 0.8]);
        check::<SO2<f64>, 1>(&[t], &[0.7]);
    }
}

/// The cotangent groups' Jacobians: against the series of their `ad` (small and moderate angles)
/// and by perturbation.
#[test]
fn cotangent_jacobians_against_the_series_and_by_perturbation() {
    use kirchhoff_lie::{SE2Cotangent, SE3Cotangent, SO3Cotangent};
    let d12 = [
        0.3, -0.2, 0.5, 0.1, 0.4, -0.6, 1.0, -0.5, 0.2, 0.7, -0.3, 0.9,
    ];
    for t in [1e-9, 1e-4, 0.3, 1.2, 2.5] {
        let w = [0.48 * t, -0.6 * t, 0.64 * t];
        let u12 = [
            w[0], w[1], w[2], 1.5, -0.7, 2.0, 0.4, -2.0, 1.1, 3.0, 0.6, -1.5,
        ];
        let u6 = [w[0], w[1], w[2], 0.4, -2.0, 1.1];
        let u6p = [t, 0.8, -1.4, 0.3, 2.0, -0.5];
        against_series::<SE3Cotangent<f64>, 12>(&twist(&u12), 1e-13);
        against_series::<SO3Cotangent<f64>, 6>(&twist(&u6), 1e-13);
        against_series::<SE2Cotangent<f64>, 6>(&twist(&u6p), 1e-13);
        perturbation::<SE3Cotangent<f64>, 12>(&twist(&u12), &small(&d12, 1e-5), 5000.0);
        let d6: [f64; 6] = core::array::from_fn(|i| d12[i]);
        perturbation::<SO3Cotangent<f64>, 6>(&twist(&u6), &small(&d6, 1e-5), 500.0);
        perturbation::<SE2Cotangent<f64>, 6>(&twist(&u6p), &small(&d6, 1e-5), 500.0);
    }
}
