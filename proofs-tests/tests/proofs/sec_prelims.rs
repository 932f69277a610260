//! Section `sec:prelims` and the cotangent group of `sec:lie_group_error`: group axioms
//! (`eq:group_mul`), Ad/Ad* identities, `eq:ad_ids`, `eq:trace_id`, `eq:so3_proj`.

use super::common::{prove, refute};
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6};
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, Scalar, Twist, skew, skew_part_vee};
use kirchhoff_proofs::exact::{Identity, Point, cot_coords, diff, du, lift_pose, se3_coords};

fn mat6<S: Scalar>(m: &Matrix6<S>) -> Vec<S> {
    m.iter().copied().collect()
}

/// `eq:group_mul` (corrected): associativity, identity, inverse in `SE(3) ⋉ ℝ⁶`, and the
/// component form printed under it.
struct GroupMul;
impl Identity for GroupMul {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let (a, b) = (p.x, p.y);
        let c = p.d.state();
        let e = SE3Cotangent::<S>::identity();
        let mut r = diff(
            &cot_coords(&a.compose(&b).compose(&c)),
            &cot_coords(&a.compose(&b.compose(&c))),
        );
        r.extend(diff(&cot_coords(&a.compose(&e)), &cot_coords(&a)));
        r.extend(diff(&cot_coords(&e.compose(&a)), &cot_coords(&a)));
        r.extend(diff(&cot_coords(&a.compose(&a.inverse())), &cot_coords(&e)));
        r.extend(diff(&cot_coords(&a.inverse().compose(&a)), &cot_coords(&e)));
        // components: (R₁R₂, R₁x₂ + x₁), (R₂ᵀ(π₁ - x₂ × p₁) + π₂, R₂ᵀp₁ + p₂)
        let ab = a.compose(&b);
        let (r2, x2) = (b.q.rotation.matrix(), b.q.translation);
        let (pi1, p1) = a.p.split();
        let (pi2, p2) = b.p.split();
        let pi = r2.tr_mul(&(pi1 - x2.cross(&p1))) + pi2;
        let pp = r2.tr_mul(&p1) + p2;
        let (gpi, gp) = ab.p.split();
        r.extend(diff(gpi.as_slice(), pi.as_slice()));
        r.extend(diff(gp.as_slice(), pp.as_slice()));
        // inverse components: ((Rᵀ, -Rᵀx), (-Rπ - x × Rp, -Rp))
        let (ra, xa) = (a.q.rotation.matrix(), a.q.translation);
        let inv = a.inverse();
        let (ipi, ip) = inv.p.split();
        r.extend(diff(
            ipi.as_slice(),
            (-(ra * pi1) - xa.cross(&(ra * p1))).as_slice(),
        ));
        r.extend(diff(ip.as_slice(), (-(ra * p1)).as_slice()));
        r
    }
}

/// `eq:group_mul` as printed, `(Q₁, P₂)(Q₂, P₂) = (Q₁Q₂, Ad*_{Q₂} P₂ + P₂)`: taken literally the
/// product ignores `P₁`, and the identity axiom fails.
struct GroupMulAsPrinted;
impl Identity for GroupMulAsPrinted {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let printed = |a: &SE3Cotangent<S>, b: &SE3Cotangent<S>| {
            SE3Cotangent::new(a.q.compose(&b.q), b.q.coadjoint(&b.p) + b.p)
        };
        let e = SE3Cotangent::<S>::identity();
        diff(&cot_coords(&printed(&p.x, &e)), &cot_coords(&p.x))
    }
}

#[test]
fn eq_group_mul_exact() {
    prove::<GroupMul>("eq:group_mul", 1);
}

#[test]
fn eq_group_mul_as_printed_fails() {
    refute::<GroupMulAsPrinted>("eq:group_mul", 2);
}

/// SE(3) axioms and the Ad/Ad* identities: `Ad_{XY} = Ad_X Ad_Y`, `Ad*_{XY} = Ad*_Y Ad*_X`,
/// `⟨Ad*_X P, u⟩ = ⟨P, Ad_X u⟩`, `⟨ad*_u P, v⟩ = ⟨P, ad_u v⟩`, `X u^∧ X⁻¹ = (Ad_X u)^∧`, and the
/// cotangent group's `Ad`.
struct AdjointIdentities;
impl Identity for AdjointIdentities {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let (x, y, z) = (p.x.q, p.y.q, p.d.q);
        let mut r = diff(
            &se3_coords(&x.compose(&y).compose(&z)),
            &se3_coords(&x.compose(&y.compose(&z))),
        );
        r.extend(diff(
            &se3_coords(&x.compose(&x.inverse())),
            &se3_coords(&SE3::identity()),
        ));
        r.extend(diff(
            &mat6(&x.compose(&y).adjoint_matrix()),
            &mat6(&(x.adjoint_matrix() * y.adjoint_matrix())),
        ));
        let u = p.inertia.velocity(&p.x.p);
        let v = p.inertia.velocity(&p.y.p);
        let m = p.d.p;
        r.extend(diff(
            x.compose(&y).coadjoint(&m).0.as_slice(),
            y.coadjoint(&x.coadjoint(&m)).0.as_slice(),
        ));
        r.push(x.coadjoint(&m).pair(&u) - m.pair(&x.adjoint(&u)));
        r.push(SE3::coad(&u, &m).pair(&v) - m.pair(&SE3::bracket(&u, &v)));
        let conj = x.to_homogeneous() * SE3::hat(&u) * x.inverse().to_homogeneous();
        r.extend(diff(conj.as_slice(), SE3::hat(&x.adjoint(&u)).as_slice()));
        // the cotangent group: Ad is a homomorphism, and its fast form equals the matrix
        let (a, b) = (p.x, p.y);
        let ab = a.compose(&b).adjoint_matrix();
        let prod = a.adjoint_matrix() * b.adjoint_matrix();
        r.extend(diff(ab.as_slice(), prod.as_slice()));
        let w = Twist::<S, 12>::from_fn(|i| if i < 6 { u.get(i) } else { m.get(i - 6) });
        r.extend(diff(
            a.adjoint(&w).0.as_slice(),
            (a.adjoint_matrix() * w.0).as_slice(),
        ));
        r
    }
}

#[test]
fn adjoint_identities() {
    prove::<AdjointIdentities>("Ad/Ad* identities", 3);
}

/// `eq:ad_ids`: for `Ẋ = X U`, `d/dt Ad_X = Ad_X ad_U = ad_{Ad_X U} Ad_X` and
/// `d/dt Ad*_{X⁻¹} = -Ad*_{X⁻¹} ad*_U = -ad*_{Ad_X U} Ad*_{X⁻¹}`.
struct AdIds;
impl Identity for AdIds {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let x = p.x.q;
        let u = p.inertia.velocity(&p.x.p);
        let xt = lift_pose(&x, &u);
        let dad = du(xt.adjoint_matrix().as_slice());
        let ad = x.adjoint_matrix();
        let au = x.adjoint(&u);
        let mut r = diff(&dad, (ad * SE3::ad_matrix(&u)).as_slice());
        r.extend(diff(&dad, (SE3::ad_matrix(&au) * ad).as_slice()));
        let dco = du(xt.inverse().coadjoint_matrix().as_slice());
        let co = x.inverse().coadjoint_matrix();
        r.extend(diff(&dco, (-(co * SE3::coad_matrix(&u))).as_slice()));
        r.extend(diff(&dco, (-(SE3::coad_matrix(&au) * co)).as_slice()));
        r
    }
}

#[test]
fn eq_ad_ids() {
    prove::<AdIds>("eq:ad_ids", 4);
}

fn trace_data<S: Scalar>(p: &Point<S>) -> (Matrix3<S>, kirchhoff_lie::nalgebra::Vector3<S>) {
    // a general (non-symmetric) A and a vector v
    (
        p.gains.k_xp * p.x.q.rotation.matrix() + p.gains.k_rd,
        p.y.q.translation,
    )
}

/// `eq:trace_id` corrected: `tr(A v^×) = -(A - Aᵀ)^∨ · v = -2 ℙ_so(3)(A)^∨ · v`, and
/// `tr(A v^×) = tr(ℙ_so(3)(A) v^×)` (`eq:so3_proj`), `tr(B v^×) = 0` for symmetric `B`,
/// `tr(u^× v^×) = -2 uᵀv`.
struct TraceId;
impl Identity for TraceId {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let (a, v) = trace_data(p);
        let vx = skew(&v);
        let t = (a * vx).trace();
        let pa = skew_part_vee(&a);
        let two = S::two();
        let u = p.x.q.translation;
        vec![
            t + pa.dot(&v) * two,
            t - (skew(&pa) * vx).trace(),
            (p.gains.k_rp * vx).trace(),
            (skew(&u) * vx).trace() + u.dot(&v) * two,
        ]
    }
}

/// `eq:trace_id` as printed: `tr(A v^×) = ((A - Aᵀ)^∨)ᵀ v` (sign error).
struct TraceIdAsPrinted;
impl Identity for TraceIdAsPrinted {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let (a, v) = trace_data(p);
        vec![(a * skew(&v)).trace() - skew_part_vee(&a).dot(&v) * S::two()]
    }
}

#[test]
fn eq_trace_id() {
    prove::<TraceId>("eq:trace_id (corrected), eq:so3_proj", 5);
    refute::<TraceIdAsPrinted>("eq:trace_id", 6);
}

#[test]
fn cotangent_group_inverse_is_the_right_coadjoint_one() {
    // (Q, P)⁻¹ = (Q⁻¹, -Ad*_{Q⁻¹} P) and the error (Q, P)(Q_d, P_d)⁻¹ = (Q Q_d⁻¹, Ad*_{Q_d⁻¹}(P - P_d)).
    struct ErrorForm;
    impl Identity for ErrorForm {
        fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
            let d = p.d.state();
            diff(
                &cot_coords(&p.x.compose(&d.inverse())),
                &cot_coords(&p.x.right_error(&d)),
            )
        }
    }
    prove::<ErrorForm>("(Q,P)(Q_d,P_d)⁻¹ = right_error", 7);
    let _ = Momentum::<f64, 6>::zero();
}

mod float {
    //! The same identities in f64 at random elements (proptest).
    use kirchhoff_lie::nalgebra::Matrix6;
    use kirchhoff_lie::{LieGroup, SE3, SE3Cotangent};
    use kirchhoff_proofs::strategies::{momentum, pose, state};
    use proptest::prelude::*;

    fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
        let s = 1.0 + b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol * s)
    }
    fn coords(x: &SE3Cotangent<f64>) -> Vec<f64> {
        x.q.rotation
            .matrix()
            .iter()
            .chain(x.q.translation.iter())
            .chain(x.p.0.iter())
            .copied()
            .collect()
    }

    proptest! {
        /// `eq:group_mul`: the cotangent group's axioms, and SE(3)'s.
        #[test]
        fn eq_group_mul(a in state(), b in state(), c in state()) {
            prop_assert!(close(&coords(&a.compose(&b).compose(&c)), &coords(&a.compose(&b.compose(&c))), 1e-12));
            prop_assert!(close(&coords(&a.compose(&a.inverse())), &coords(&SE3Cotangent::identity()), 1e-12));
            prop_assert!(close(&coords(&a.inverse().compose(&a)), &coords(&SE3Cotangent::identity()), 1e-12));
            let (x, y, z) = (a.q, b.q, c.q);
            let m = |q: &SE3<f64>| q.to_homogeneous().iter().copied().collect::<Vec<_>>();
            prop_assert!(close(&m(&x.compose(&y).compose(&z)), &m(&x.compose(&y.compose(&z))), 1e-12));
        }

        /// Ad/Ad* identities and `eq:ad_ids` by a central difference of `Ad_{X exp(hU)}`.
        #[test]
        fn adjoint_identities_float(x in pose(), y in pose(), p in momentum(5.0), q in momentum(5.0)) {
            let ad: Matrix6<f64> = x.compose(&y).adjoint_matrix();
            prop_assert!(close(ad.as_slice(), (x.adjoint_matrix() * y.adjoint_matrix()).as_slice(), 1e-12));
            let u = kirchhoff_lie::Twist(q.0);
            prop_assert!((x.coadjoint(&p).pair(&u) - p.pair(&x.adjoint(&u))).abs() < 1e-11 * (1.0 + p.0.norm() * u.0.norm()));
            let h = 1e-5;
            let d = (x.rplus(&(u * h)).adjoint_matrix() - x.rplus(&(u * -h)).adjoint_matrix()) / (2.0 * h);
            prop_assert!(close(d.as_slice(), (x.adjoint_matrix() * SE3::ad_matrix(&u)).as_slice(), 1e-6));
            prop_assert!(close(d.as_slice(), (SE3::ad_matrix(&x.adjoint(&u)) * x.adjoint_matrix()).as_slice(), 1e-6));
        }
    }
}
