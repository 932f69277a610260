//! Section `sec:tracking_control`: the law (`eq:tau_input`, `eq:f_input`), `eq:dot_H_id`,
//! `eq:dot_potential` (corrected), the theorem (`L̇_E = -dissipation`), and its footnote.

use super::common::{prove, refute};
use kirchhoff_dynamics::controller::Tracker;
use kirchhoff_dynamics::equal_forms::{coordinate_free_law, se3_body_frame_law, se3_component_law};
use kirchhoff_dynamics::tracking_error::{equivariant_error, error_hamiltonian};
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{Dual, LieGroup, SO3, Scalar, Twist, skew_part_vee};
use kirchhoff_proofs::exact::{Identity, Point, diff};
use kirchhoff_proofs::strategies::{desired, gains, rotation, state};
use proptest::prelude::*;

fn tracker<S: Scalar>(p: &Point<S>) -> kirchhoff_dynamics::controller::SE3Tracker<S> {
    Tracker {
        inertia: p.inertia,
        gains: p.gains,
    }
}

/// The coordinate-free law (`docs/math.md` §6, both as derived and as evaluated) equals the paper's
/// component form `eq:tau_input`, `eq:f_input` and the form with body-frame gains (from which the
/// generator traces the Jacobian).
struct TauInput;
impl Identity for TauInput {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let t = tracker(p);
        let w = t.control(&p.x, &p.d).wrench;
        let mut r = diff(
            w.0.as_slice(),
            se3_component_law(&p.x, &p.d, &p.inertia, &p.gains)
                .0
                .as_slice(),
        );
        r.extend(diff(
            w.0.as_slice(),
            coordinate_free_law(&t, &p.x, &p.d).0.as_slice(),
        ));
        r.extend(diff(
            w.0.as_slice(),
            se3_body_frame_law(&p.x, &p.d, &p.inertia, &p.gains)
                .0
                .as_slice(),
        ));
        r
    }
}

#[test]
fn eq_tau_input_exact() {
    prove::<TauInput>("eq:tau_input, eq:f_input = coordinate-free law", 21);
}

/// `L̇` of a Lyapunov candidate along the closed loop, by dual numbers, with the dissipation.
fn along_closed_loop<S: Scalar>(
    p: &Point<S>,
    f: impl Fn(
        &kirchhoff_dynamics::tracking_error::ErrorState<kirchhoff_lie::SE3<Dual<S>>, 6>,
        &kirchhoff_dynamics::controller::SE3Tracker<Dual<S>>,
    ) -> Dual<S>,
) -> (S, S) {
    let t = tracker(p);
    let out = t.control(&p.x, &p.d);
    let (xl, dl) = p.lifted(&out.wrench);
    let (inertia, gains) = p.dual_parts();
    let td = Tracker { inertia, gains };
    let el = equivariant_error(&xl, &dl, &inertia);
    (f(&el, &td).du, t.dissipation(&out.error))
}

/// The theorem: `L̇_E + ω_Eᵀ K^R_d ω_E + v_Eᵀ K^x_d v_E = 0` for the corrected
/// `L_E = H_E + ½ tr(K^R_p(I - R_E)) + ½ x_Eᵀ K^x_p x_E`.
struct Theorem;
impl Identity for Theorem {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let (ldot, diss) = along_closed_loop(p, |e, t| t.lyapunov(e));
        vec![ldot + diss]
    }
}

/// The printed `L_E = H_E + tr(K^R_p(I - R_E)) + x_Eᵀ K^x_p x_E` (no halves).
struct TheoremAsPrinted;
impl Identity for TheoremAsPrinted {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let (ldot, diss) = along_closed_loop(p, |e, t| {
            let phi = t.lyapunov(e) - error_hamiltonian(e);
            error_hamiltonian(e) + phi * Dual::<S>::two()
        });
        vec![ldot + diss]
    }
}

#[test]
fn theorem_exact() {
    prove::<Theorem>("theorem: dL/dt = -dissipation", 22);
    refute::<TheoremAsPrinted>("L_E", 23);
}

/// `L_E` from the state: `H_E = ½⟨P_E, U_E⟩ = ½⟨ΔP, 𝕀⁻¹ΔP⟩` (the pairing is `Ad`-invariant),
/// the form the generated Lyapunov function evaluates.
struct LyapunovFromState;
impl Identity for LyapunovFromState {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let t = tracker(p);
        let e = equivariant_error(&p.x, &p.d, &p.inertia);
        vec![t.lyapunov(&e) - t.lyapunov_with_error(&p.x, &p.d, &e.xi.q)]
    }
}

#[test]
fn lyapunov_from_the_state_exact() {
    prove::<LyapunovFromState>("L_E = ½⟨ΔP, 𝕀⁻¹ΔP⟩ + Φ(Q_E)", 26);
}

/// `eq:dot_H_id`: `Ḣ_E = -ω_Eᵀ K^R_d ω_E - v_Eᵀ K^x_d v_E - ω_Eᵀ ℙ(K^R_p R_E)^∨ - v_Eᵀ R_Eᵀ K^x_p x_E`.
struct DotHId;
impl Identity for DotHId {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let (hdot, diss) = along_closed_loop(p, |e, _| error_hamiltonian(e));
        let e = equivariant_error(&p.x, &p.d, &p.inertia);
        let (we, ve) = e.u.split();
        let (re, xe) = (e.xi.q.rotation.matrix(), e.xi.q.translation);
        let coupling =
            we.dot(&skew_part_vee(&(p.gains.k_rp * re))) + ve.dot(&re.tr_mul(&(p.gains.k_xp * xe)));
        vec![hdot + diss + coupling]
    }
}

#[test]
fn eq_dot_h_id() {
    prove::<DotHId>("eq:dot_H_id", 24);
}

/// `eq:dot_potential`: `d/dt ½ tr(K(I - R_E)) = ω_Eᵀ ℙ(K R_E)^∨` (corrected, with the half) and
/// `d/dt ½ x_Eᵀ K x_E = x_Eᵀ K R_E v_E`; as printed (no half on the trace) it is off by a factor 2.
struct DotPotential<const PRINTED: bool>;
impl<const PRINTED: bool> Identity for DotPotential<PRINTED> {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let t = tracker(p);
        let out = t.control(&p.x, &p.d);
        let (xl, dl) = p.lifted(&out.wrench);
        let (inertia, gains) = p.dual_parts();
        let el = equivariant_error(&xl, &dl, &inertia);
        let k = if PRINTED {
            Dual::<S>::two()
        } else {
            Dual::<S>::from_i32(1)
        };
        let a = Matrix3::identity() - el.xi.q.rotation.matrix();
        let tr = (gains.k_rp * a).trace() * Dual::<S>::half() * k;
        let xq = el.xi.q.translation.dot(&(gains.k_xp * el.xi.q.translation)) * Dual::<S>::half();
        let e = &out.error;
        let (we, ve) = e.u.split();
        let (re, xe) = (e.xi.q.rotation.matrix(), e.xi.q.translation);
        let claimed =
            we.dot(&skew_part_vee(&(p.gains.k_rp * re))) + xe.dot(&(p.gains.k_xp * (re * ve)));
        vec![(tr + xq).du - claimed]
    }
}

#[test]
fn eq_dot_potential() {
    prove::<DotPotential<false>>("eq:dot_potential (corrected)", 25);
    refute::<DotPotential<true>>("eq:dot_potential", 26);
}

proptest! {
    /// Float: the coordinate-free law equals the component law at random states and gains.
    #[test]
    fn eq_tau_input(x in state(), d in desired(), g in gains()) {
        let inertia = kirchhoff_dynamics::vehicle::bluerov2::inertia();
        let t = Tracker { inertia, gains: g };
        let w = t.control(&x, &d).wrench;
        let c = se3_component_law(&x, &d, &inertia, &g);
        prop_assert!((w - c).0.abs().max() <= 1e-12 * (1.0 + c.0.abs().max()));
    }

    /// Float, the theorem: at random states, times along random helices and gains,
    /// `L̇ = -dissipation ≤ 0`, with `L̇` from dual numbers along the closed-loop vector field.
    #[test]
    fn theorem_dissipation(x in state(), h in kirchhoff_proofs::strategies::helix(), t in 0.0..100.0f64, g in gains()) {
        use kirchhoff_dynamics::trajectory::Trajectory;
        let inertia = kirchhoff_dynamics::vehicle::bluerov2::inertia();
        let d = h.desired(t);
        let p = Point { x, y: x, d, inertia, gains: g, w: kirchhoff_lie::Momentum::zero() };
        let (ldot, diss) = along_closed_loop(&p, |e, t| t.lyapunov(e));
        prop_assert!(diss >= 0.0);
        let l = Tracker { inertia, gains: g }.lyapunov(&equivariant_error(&x, &d, &inertia));
        prop_assert!((ldot + diss).abs() <= 1e-11 * (1.0 + l + diss), "L̇ = {ldot}, D = {diss}");
    }

    /// Footnote of the theorem: the Hessian of `tr(K (I - R_E))` at `R_E = I`, by second-order
    /// dual numbers, is positive definite (faer's symmetric eigensolver) exactly when
    /// `λᵢ + λⱼ > 0` for `i ≠ j`; random diagonal and rotated (non-diagonal) gains on both sides
    /// of the boundary `λ₃ = -min(λ₁, λ₂)`.
    #[test]
    fn footnote_hessian(r in rotation(), l1 in 0.2..5.0f64, l2 in 0.2..5.0f64, f in prop_oneof![0.5..0.999f64, 1.001..1.5f64], diagonal in any::<bool>()) {
        let l3 = -f * l1.min(l2);
        let d = Matrix3::from_diagonal(&Vector3::new(l1, l2, l3));
        let k = if diagonal { d } else { r.matrix() * d * r.matrix().transpose() };
        let h = faer::Mat::<f64>::from_fn(3, 3, |i, j| {
            // ∂²/∂δᵢ∂δⱼ tr(K (I - exp(δ^×))) at δ = 0, with nested dual numbers
            let mut delta = Vector3::<Dual<Dual<f64>>>::zeros();
            delta[i].re.du = 1.0;
            delta[j].du.re = 1.0;
            let kd = k.map(|v| Dual::constant(Dual::constant(v)));
            let rot = SO3::exp(&Twist(delta));
            (kd * (Matrix3::identity() - rot.matrix())).trace().du.du
        });
        let eig = h.self_adjoint_eigenvalues(faer::Side::Lower).expect("eigenvalues");
        let positive = eig.iter().all(|e| *e > 0.0);
        prop_assert_eq!(positive, f < 1.0, "eigenvalues {:?} for λ = ({}, {}, {})", eig, l1, l2, l3);
        // the Hessian is tr(K) I - K
        let closed = Matrix3::identity() * k.trace() - k;
        for i in 0..3 {
            for j in 0..3 {
                prop_assert!((h[(i, j)] - closed[(i, j)]).abs() < 1e-12 * (1.0 + closed.abs().max()));
            }
        }
    }
}
