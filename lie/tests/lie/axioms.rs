//! Identities beyond the test kit (`tests/lie/kit.rs` runs the group axioms and Ad/ad identities
//! for every group and scalar): the matrix representation of hat, the cotangent exponential as a
//! one-parameter subgroup, wrapping of long rotation vectors.

use super::common::*;
use kirchhoff_lie::nalgebra::SMatrix;
use kirchhoff_lie::{LieGroup, LieJacobians, SE3, SE3Cotangent, SO3, SO3Cotangent, Twist};
use proptest::prelude::*;
use std::f64::consts::PI;

/// `Ad_{exp u} = exp(ad_u)` against a reference matrix exponential (f64 only).
pub fn check_ad_exp<G: LieGroup<N, Scalar = f64> + Coords, const N: usize>(
    u: &Twist<f64, N>,
    tol: f64,
) {
    let lhs: SMatrix<f64, N, N> = G::exp(u).adjoint_matrix();
    let d = max_diff(&mat(&lhs), &mat(&expm(&G::ad_matrix(u))));
    assert!(
        d <= tol * (1.0 + max_abs(&mat(&lhs))),
        "Ad_exp(u) = exp(ad_u): {d:e}"
    );
}

proptest! {
    #[test]
    fn ad_of_exp_is_exp_of_ad(w in rotation_vector(angle::<f64>()), u in se3_twist(angle::<f64>()), eta in vector::<6>(2.0)) {
        check_ad_exp::<SO3<f64>, 3>(&twist(&w), 1e-12);
        check_ad_exp::<SE3<f64>, 6>(&twist(&u), 1e-12);
        check_ad_exp::<SO3Cotangent<f64>, 6>(&SO3Cotangent::join(&twist(&w), &momentum(&[eta[0], eta[1], eta[2]])), 1e-12);
        check_ad_exp::<SE3Cotangent<f64>, 12>(&SE3Cotangent::join(&twist(&u), &momentum(&eta)), 1e-12);
    }

    /// `hat` is a Lie-algebra homomorphism: `[u, v]^∧ = u^∧ v^∧ - v^∧ u^∧`, and
    /// `X u^∧ X⁻¹ = (Ad_X u)^∧` in the matrix representation.
    #[test]
    fn hat_is_matrix_commutator(u in vector::<6>(3.0), v in vector::<6>(3.0), x in any_se3::<f64>()) {
        let (u, v) = (twist::<f64, 6>(&u), twist::<f64, 6>(&v));
        let (hu, hv) = (SE3::hat(&u), SE3::hat(&v));
        let lhs = SE3::hat(&SE3::bracket(&u, &v));
        prop_assert!(max_diff(&mat(&lhs), &mat(&(hu * hv - hv * hu))) < 1e-12);
        let xm = x.to_homogeneous();
        let conj = xm * hu * x.inverse().to_homogeneous();
        prop_assert!(max_diff(&mat(&conj), &mat(&SE3::hat(&x.adjoint(&u)))) < 1e-11 * (1.0 + max_abs(&mat(&conj))));
        let (a, b) = (twist::<f64, 3>(&[u.0[0], u.0[1], u.0[2]]), twist::<f64, 3>(&[v.0[0], v.0[1], v.0[2]]));
        let (ha, hb) = (SO3::hat(&a), SO3::hat(&b));
        prop_assert!(max_diff(&mat(&SO3::hat(&SO3::bracket(&a, &b))), &mat(&(ha * hb - hb * ha))) < 1e-12);
    }

    /// The cotangent exp is the one-parameter subgroup: `exp((k+1)u/n) = exp(ku/n) exp(u/n)`
    /// and the momentum part equals `J_l(ξ)ᵀ η`, checked against the series definition.
    #[test]
    fn cotangent_exp_is_one_parameter_subgroup(u in se3_twist(angle::<f64>()), eta in vector::<6>(2.0)) {
        let c = SE3Cotangent::<f64>::join(&twist(&u), &momentum(&eta));
        let half = SE3Cotangent::<f64>::exp(&(c * 0.5));
        let full = SE3Cotangent::<f64>::exp(&c);
        prop_assert!(max_diff(&half.compose(&half).coords(), &full.coords()) < 1e-11 * (1.0 + max_abs(&full.coords())));
        let xi = twist::<f64, 6>(&u);
        let jl = phi1(&SE3::ad_matrix(&xi));
        let expected = jl.transpose() * momentum::<f64, 6>(&eta).0;
        prop_assert!(max_diff(&vecf(&full.p.0), &vecf(&expected)) < 1e-11 * (1.0 + max_abs(&vecf(&expected))));
        let _ = SE3::<f64>::left_jacobian(&xi);
    }
}

#[test]
fn exp_of_rotation_vectors_longer_than_two_pi_wraps() {
    let axis = kirchhoff_lie::nalgebra::Vector3::new(1.0, -2.0, 0.5).normalize();
    for t in [0.3, 1.0, 2.5, PI] {
        let a = SO3::exp(&Twist(axis * t));
        for k in 1..4 {
            let b = SO3::exp(&Twist(axis * (t + 2.0 * PI * k as f64)));
            assert!(max_diff(&a.coords(), &b.coords()) < 1e-14 * (1.0 + 2.0 * PI * k as f64) * 4.0);
        }
    }
}
