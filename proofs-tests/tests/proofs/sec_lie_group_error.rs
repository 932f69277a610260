//! Section `sec:lie_group_error`: `eq:err_def`, `eq:err_states`, `eq:error_hamiltonian`,
//! `eq:binert_definition`, `eq:err_inputs` (corrected), `eq:P_E_dot`, `eq:err_dynamics`.

use super::common::{prove, refute};
use kirchhoff_dynamics::tracking_error::{
    equivariant_error, error_dynamics, error_inertia, error_input,
};
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, Scalar, Wrench};
use kirchhoff_proofs::exact::{Identity, Point, diff, du, se3_coords};
use kirchhoff_proofs::strategies::{desired, momentum, state};
use proptest::prelude::*;

fn states<S: Scalar>(p: &Point<S>) -> Vec<S> {
    let (re, xe, pie, pe) = kirchhoff_dynamics::equal_forms::se3_error_states(&p.x, &p.d);
    re.transpose()
        .iter()
        .chain(xe.iter())
        .chain(pie.iter())
        .chain(pe.iter())
        .copied()
        .collect()
}

/// `eq:err_def` (corrected, `(Q, P)(Q_d, P_d)⁻¹`) equals the components `eq:err_states`.
struct ErrDef;
impl Identity for ErrDef {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let e = p.x.compose(&p.d.state().inverse());
        let mut c = se3_coords(&e.q);
        c.extend(e.p.0.iter().copied());
        diff(&c, &states(p))
    }
}

/// `eq:err_def` as printed, `(Q, P)(Q_d, P_d⁻¹)` with `P_d⁻¹ = -P_d` in `ℝ⁶`: not `eq:err_states`.
struct ErrDefAsPrinted;
impl Identity for ErrDefAsPrinted {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let e = p.x.compose(&SE3Cotangent::new(p.d.q, -p.d.p));
        let mut c = se3_coords(&e.q);
        c.extend(e.p.0.iter().copied());
        diff(&c, &states(p))
    }
}

#[test]
fn eq_err_def_equals_eq_err_states() {
    prove::<ErrDef>("eq:err_def = eq:err_states", 11);
    refute::<ErrDefAsPrinted>("eq:err_def", 12);
}

/// `P_E = 𝕀̄ U_E`, `𝕀̄ = Ad*_{Q_d⁻¹} 𝕀 Ad_{Q_d⁻¹}` (`eq:binert_definition`), and
/// `H_E = ½ P_Eᵀ 𝕀̄⁻¹ P_E = ½ P_Eᵀ U_E` (`eq:error_hamiltonian`): `U_E = ∂H_E/∂P_E` because
/// `𝕀̄` is symmetric and `𝕀̄ U_E = P_E`.
struct Binert;
impl Identity for Binert {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let e = equivariant_error(&p.x, &p.d, &p.inertia);
        let ibar = error_inertia(&p.d.q, &p.inertia);
        let mut r = diff((ibar * e.u.0).as_slice(), e.xi.p.0.as_slice());
        r.extend(diff(ibar.as_slice(), ibar.transpose().as_slice()));
        r
    }
}

#[test]
fn eq_binert_definition() {
    prove::<Binert>("eq:binert_definition, eq:error_hamiltonian", 13);
}

/// `eq:P_E_dot`, `eq:err_dynamics` with the corrected `eq:err_inputs`: along the dynamics
/// (dual numbers over ℚ), `Ṗ_E = ad*_{U_E} P_E + W_E`, `Q̇_E = Q_E U_E^∧`, and the corrected
/// component form of `W_E` equals the coordinate-free one.
struct PEDot;
impl Identity for PEDot {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let e = equivariant_error(&p.x, &p.d, &p.inertia);
        let w_e = error_input(&e, &p.d, &p.w);
        let (u_e, pdot) = error_dynamics(&e, &w_e);
        let (xl, dl) = p.lifted(&p.w);
        let (inertia, _) = p.dual_parts();
        let el = equivariant_error(&xl, &dl, &inertia);
        let mut r = diff(&du(el.xi.p.0.as_slice()), pdot.0.as_slice());
        let qdot = e.xi.q.to_homogeneous() * SE3::hat(&u_e);
        let rl = el.xi.q.rotation.matrix();
        r.extend(diff(
            &du(rl.as_slice()),
            qdot.fixed_view::<3, 3>(0, 0).into_owned().as_slice(),
        ));
        r.extend(diff(
            &du(el.xi.q.translation.as_slice()),
            qdot.fixed_view::<3, 1>(0, 3).into_owned().as_slice(),
        ));
        r.extend(diff(
            w_e.0.as_slice(),
            kirchhoff_dynamics::equal_forms::se3_error_input(&p.x, &p.d, &p.inertia, &p.w)
                .0
                .as_slice(),
        ));
        r
    }
}

/// `eq:err_inputs` as printed (without `x_d × f_E` in `τ_E`): `Ṗ_E ≠ ad*_{U_E} P_E + W_E`.
struct ErrInputsAsPrinted;
impl Identity for ErrInputsAsPrinted {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let e = equivariant_error(&p.x, &p.d, &p.inertia);
        let w_e = kirchhoff_proofs::printed::error_input_as_printed(&p.x, &p.d, &p.inertia, &p.w);
        let (_, pdot) = error_dynamics(&e, &w_e);
        let (xl, dl) = p.lifted(&p.w);
        let (inertia, _) = p.dual_parts();
        diff(
            &du(equivariant_error(&xl, &dl, &inertia).xi.p.0.as_slice()),
            pdot.0.as_slice(),
        )
    }
}

/// The derivation of `eq:P_E_dot` as printed repeats `Ad*_{Q_d⁻¹}(τ - τ_d)`: its second line,
/// `-ad*_{Ad_{Q_d} U_d} Ad*_{Q_d⁻¹}(P - P_d) + Ad*_{Q_d⁻¹}(ad*_U P + W - ad*_{U_d} P_d - W_d)
/// + Ad*_{Q_d⁻¹}(W - W_d)`, is not `Ṗ_E` (without the repeated term it is).
struct PEDotLine<const PRINTED: bool>;
impl<const PRINTED: bool> Identity for PEDotLine<PRINTED> {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let (x, d, i) = (&p.x, &p.d, &p.inertia);
        let qdi = d.q.inverse();
        let (u, ud) = (i.velocity(&x.p), i.velocity(&d.p));
        let mut line = -SE3::coad(&d.q.adjoint(&ud), &qdi.coadjoint(&(x.p - d.p)))
            + qdi.coadjoint(&(SE3::coad(&u, &x.p) + p.w - SE3::coad(&ud, &d.p) - d.w));
        if PRINTED {
            line += qdi.coadjoint(&(p.w - d.w));
        }
        let (xl, dl) = p.lifted(&p.w);
        let (inertia, _) = p.dual_parts();
        diff(
            &du(equivariant_error(&xl, &dl, &inertia).xi.p.0.as_slice()),
            line.0.as_slice(),
        )
    }
}

#[test]
fn eq_p_e_dot() {
    prove::<PEDot>("eq:P_E_dot, eq:err_dynamics, eq:err_inputs (corrected)", 14);
    refute::<ErrInputsAsPrinted>("eq:err_inputs", 15);
    prove::<PEDotLine<false>>(
        "eq:P_E_dot derivation, second line without the repeated term",
        16,
    );
    refute::<PEDotLine<true>>("eq:P_E_dot derivation, second line", 17);
}

proptest! {
    /// Float: `P_E = 𝕀̄ U_E` on the BlueROV2 (tolerance scaled by `|𝕀̄| |U_E|`).
    #[test]
    fn eq_error_hamiltonian(x in state(), d in desired()) {
        let inertia = kirchhoff_dynamics::vehicle::bluerov2::inertia();
        let e = equivariant_error(&x, &d, &inertia);
        let ibar = error_inertia(&d.q, &inertia);
        let scale = ibar.abs().max() * e.u.0.abs().max();
        prop_assert!((ibar * e.u.0 - e.xi.p.0).abs().max() <= 1e-13 * (1.0 + scale));
    }

    /// Float: the error dynamics under random inputs (dual numbers over f64).
    #[test]
    fn eq_err_dynamics(x in state(), d in desired(), w in momentum(20.0)) {
        let inertia = kirchhoff_dynamics::vehicle::bluerov2::inertia();
        let e = equivariant_error(&x, &d, &inertia);
        let (_, pdot) = error_dynamics(&e, &error_input(&e, &d, &w));
        let p = Point { x, y: x, d, inertia, gains: kirchhoff_dynamics::gains::SE3Gains::new(
            kirchhoff_lie::nalgebra::Matrix3::identity(), kirchhoff_lie::nalgebra::Matrix3::identity(),
            kirchhoff_lie::nalgebra::Matrix3::identity(), kirchhoff_lie::nalgebra::Matrix3::identity()).unwrap(), w };
        let (xl, dl) = p.lifted(&w);
        let el = equivariant_error(&xl, &dl, &inertia.cast());
        let got: Vec<f64> = du(el.xi.p.0.as_slice());
        let scale = 1.0 + pdot.0.abs().max();
        for (k, g) in got.iter().enumerate() {
            prop_assert!((g - pdot.get(k)).abs() <= 1e-11 * scale);
        }
        let _: Wrench<f64, 6> = Momentum::zero();
    }
}

proptest! {
    /// Float: `eq:err_def` equals `eq:err_states`.
    #[test]
    fn eq_err_states(x in state(), d in desired()) {
        let e = x.right_error(&d.state());
        let (re, xe, pie, pe) = kirchhoff_dynamics::equal_forms::se3_error_states(&x, &d);
        prop_assert!((e.q.rotation.matrix() - re).abs().max() < 1e-13);
        prop_assert!((e.q.translation - xe).abs().max() < 1e-12);
        let (a, b) = e.p.split();
        prop_assert!((a - pie).abs().max() < 1e-11 && (b - pe).abs().max() < 1e-12);
    }
}
