//! Group axioms and Ad/ad identities, one generic check run for every group and scalar.

use super::common::*;
use kirchhoff_lie::nalgebra::SMatrix;
use kirchhoff_lie::{
    Cotangent, LieGroup, LieJacobians, Momentum, Real, SE3, SE3Cotangent, SO3, SO3Cotangent, Twist,
};
use proptest::prelude::*;
use std::f64::consts::PI;

/// Everything `check_axioms` needs besides the elements.
pub struct Sample<G: LieGroup<N>, const N: usize> {
    pub x: G,
    pub y: G,
    pub z: G,
    pub u: Twist<G::Scalar, N>,
    pub v: Twist<G::Scalar, N>,
    pub p: Momentum<G::Scalar, N>,
}

fn close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    let scale = 1.0 + max_abs(a).max(max_abs(b));
    let d = max_diff(a, b);
    assert!(
        d <= tol * scale,
        "{what}: difference {d:e} > {:e}",
        tol * scale
    );
}

/// The axioms and identities of a Lie group with its algebra and dual.
pub fn check_axioms<G, const N: usize>(s: &Sample<G, N>, tol: f64)
where
    G: LieGroup<N> + Coords,
    G::Scalar: Real,
{
    let (x, y, z) = (&s.x, &s.y, &s.z);
    let e = G::identity();
    // group axioms
    close(
        &x.compose(y).compose(z).coords(),
        &x.compose(&y.compose(z)).coords(),
        tol,
        "assoc",
    );
    close(&x.compose(&e).coords(), &x.coords(), tol, "right identity");
    close(&e.compose(x).coords(), &x.coords(), tol, "left identity");
    close(
        &x.compose(&x.inverse()).coords(),
        &e.coords(),
        tol,
        "right inverse",
    );
    close(
        &x.inverse().compose(x).coords(),
        &e.coords(),
        tol,
        "left inverse",
    );
    // Ad is a homomorphism; Ad* a right action
    let adxy = x.compose(y).adjoint_matrix();
    close(
        &mat(&adxy),
        &mat(&(x.adjoint_matrix() * y.adjoint_matrix())),
        tol,
        "Ad_XY = Ad_X Ad_Y",
    );
    let cxy = x.compose(y).coadjoint(&s.p);
    close(
        &vecf(&cxy.0),
        &vecf(&y.coadjoint(&x.coadjoint(&s.p)).0),
        tol,
        "Ad*_XY = Ad*_Y Ad*_X",
    );
    // fast forms agree with the matrices
    close(
        &vecf(&x.adjoint(&s.u).0),
        &vecf(&(x.adjoint_matrix() * s.u.0)),
        tol,
        "Ad u",
    );
    close(
        &vecf(&x.coadjoint(&s.p).0),
        &vecf(&(x.adjoint_matrix().transpose() * s.p.0)),
        tol,
        "Ad* P",
    );
    close(
        &vecf(&G::bracket(&s.u, &s.v).0),
        &vecf(&(G::ad_matrix(&s.u) * s.v.0)),
        tol,
        "ad u v",
    );
    close(
        &vecf(&G::coad(&s.u, &s.p).0),
        &vecf(&(G::ad_matrix(&s.u).transpose() * s.p.0)),
        tol,
        "ad* P",
    );
    // duality pairing
    let l = x.coadjoint(&s.p).pair(&s.u).to_f64();
    let r = s.p.pair(&x.adjoint(&s.u)).to_f64();
    close(&[l], &[r], tol, "<Ad*_X P, u> = <P, Ad_X u>");
    let l = G::coad(&s.u, &s.p).pair(&s.v).to_f64();
    let r = s.p.pair(&G::bracket(&s.u, &s.v)).to_f64();
    close(&[l], &[r], tol, "<ad*_u P, v> = <P, ad_u v>");
    // bracket: antisymmetry, Jacobi, Ad is a Lie-algebra automorphism
    let uv = G::bracket(&s.u, &s.v);
    close(
        &vecf(&uv.0),
        &vecf(&(-G::bracket(&s.v, &s.u)).0),
        tol,
        "antisymmetry",
    );
    let w = x.adjoint(&s.v);
    let jac = G::bracket(&s.u, &G::bracket(&s.v, &w))
        + G::bracket(&s.v, &G::bracket(&w, &s.u))
        + G::bracket(&w, &G::bracket(&s.u, &s.v));
    close(&vecf(&jac.0), &vec![0.0; N], tol, "Jacobi");
    close(
        &vecf(&x.adjoint(&uv).0),
        &vecf(&G::bracket(&x.adjoint(&s.u), &x.adjoint(&s.v)).0),
        tol,
        "Ad_X [u, v] = [Ad_X u, Ad_X v]",
    );
    let c = G::coad_by_momentum_matrix(&s.p);
    close(
        &mat(&c),
        &mat(&(-c.transpose())),
        tol,
        "u ↦ ad*_u P is antisymmetric",
    );
    // hat / vee
    close(
        &vecf(&G::vee(&G::hat(&s.u)).0),
        &vecf(&s.u.0),
        tol,
        "vee(hat u) = u",
    );
    // conjugation: X exp(u) X⁻¹ = exp(Ad_X u)
    let lhs = x.compose(&G::exp(&s.u)).compose(&x.inverse());
    close(
        &lhs.coords(),
        &G::exp(&x.adjoint(&s.u)).coords(),
        tol,
        "X exp(u) X⁻¹ = exp(Ad_X u)",
    );
    // exp(log X) = X for every X (angles up to and above 2π were used to build X)
    close(
        &G::exp(&x.log()).coords(),
        &x.coords(),
        tol,
        "exp(log X) = X",
    );
}

/// `Ad_{exp u} = exp(ad_u)` against a reference matrix exponential (f64 only).
pub fn check_ad_exp<G: LieGroup<N, Scalar = f64> + Coords, const N: usize>(
    u: &Twist<f64, N>,
    tol: f64,
) {
    let lhs: SMatrix<f64, N, N> = G::exp(u).adjoint_matrix();
    close(
        &mat(&lhs),
        &mat(&expm(&G::ad_matrix(u))),
        tol,
        "Ad_exp(u) = exp(ad_u)",
    );
}

/// `log(exp u) = u` for `u` inside the injectivity radius.
pub fn check_log_exp<G: LieGroup<N> + Coords, const N: usize>(u: &Twist<G::Scalar, N>, tol: f64)
where
    G::Scalar: Real,
{
    close(
        &vecf(&G::exp(u).log().0),
        &vecf(&u.0),
        tol,
        "log(exp u) = u",
    );
}

fn cot<G, const N: usize, const M: usize>(q: G, p: [f64; N]) -> Cotangent<G, N, M>
where
    G: LieGroup<N>,
{
    Cotangent::new(q, momentum(&p))
}

/// Tolerance for a scalar type: 2000 ulps of 1.
fn tol<S: Real>() -> f64 {
    2000.0 * S::EPSILON
}

macro_rules! axiom_suite {
    ($name:ident, $s:ty) => {
        mod $name {
            use super::*;
            type S = $s;
            proptest! {
                #[test]
                fn so3(x in any_so3::<S>(), y in any_so3::<S>(), z in any_so3::<S>(),
                       u in rotation_vector(angle::<S>()), v in vector::<3>(2.0), p in vector::<3>(5.0)) {
                    check_axioms(&Sample { x, y, z, u: twist::<S, 3>(&u), v: twist(&v), p: momentum(&p) }, tol::<S>());
                }
                #[test]
                fn se3(x in any_se3::<S>(), y in any_se3::<S>(), z in any_se3::<S>(),
                       u in se3_twist(angle::<S>()), v in vector::<6>(2.0), p in vector::<6>(5.0)) {
                    check_axioms(&Sample { x, y, z, u: twist::<S, 6>(&u), v: twist(&v), p: momentum(&p) }, 4.0 * tol::<S>());
                }
                #[test]
                fn so3_cotangent(qs in proptest::array::uniform3(any_so3::<S>()), ps in proptest::array::uniform3(vector::<3>(4.0)),
                                 u in rotation_vector(angle::<S>()), eta in vector::<3>(2.0),
                                 v in vector::<6>(2.0), p in vector::<6>(3.0)) {
                    let [x, y, z] = [0, 1, 2].map(|i| cot::<SO3<S>, 3, 6>(qs[i], ps[i]));
                    let u = SO3Cotangent::<S>::join(&twist(&u), &momentum(&eta));
                    check_axioms(&Sample { x, y, z, u, v: twist(&v), p: momentum(&p) }, 4.0 * tol::<S>());
                }
                #[test]
                fn se3_cotangent(qs in proptest::array::uniform3(any_se3::<S>()), ps in proptest::array::uniform3(vector::<6>(4.0)),
                                 u in se3_twist(angle::<S>()), eta in vector::<6>(2.0),
                                 v in vector::<12>(2.0), p in vector::<12>(3.0)) {
                    let [x, y, z] = [0, 1, 2].map(|i| cot::<SE3<S>, 6, 12>(qs[i], ps[i]));
                    let u = SE3Cotangent::<S>::join(&twist(&u), &momentum(&eta));
                    check_axioms(&Sample { x, y, z, u, v: twist(&v), p: momentum(&p) }, 16.0 * tol::<S>());
                }
                #[test]
                fn log_exp(w in rotation_vector(angle_injective::<S>()), u in se3_twist(angle_injective::<S>()), eta in vector::<6>(2.0)) {
                    check_log_exp::<SO3<S>, 3>(&twist(&w), tol::<S>());
                    check_log_exp::<SE3<S>, 6>(&twist(&u), 4.0 * tol::<S>());
                    let c = SO3Cotangent::<S>::join(&twist(&w), &momentum(&[eta[0], eta[1], eta[2]]));
                    check_log_exp::<SO3Cotangent<S>, 6>(&c, 4.0 * tol::<S>());
                    let c = SE3Cotangent::<S>::join(&twist(&u), &momentum(&eta));
                    check_log_exp::<SE3Cotangent<S>, 12>(&c, 16.0 * tol::<S>());
                }
            }
        }
    };
}

axiom_suite!(f64_suite, f64);
axiom_suite!(f32_suite, f32);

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
