//! The planar vessel on `SE(2) ⋉ se(2)*`: the error system and the theorem proved exactly over
//! ℚ with the same machinery as for SE(3) (`kirchhoff_proofs::exact::check_on`), and the same
//! generic code (`equivariant_error`, `error_input`, `Tracker`) on a second group.

use kirchhoff_dynamics::controller::{Tracker, TrackingGains};
use kirchhoff_dynamics::equal_forms::coordinate_free_law;
use kirchhoff_dynamics::tracking_error::{
    equivariant_error, error_dynamics, error_hamiltonian, error_inertia, error_input,
};
use kirchhoff_lie::{LieGroup, Scalar};
use kirchhoff_proofs::exact::{IdentityOn, Lift, diff, du};
use kirchhoff_proofs::planar::{Planar, PlanarPoint, se2_coords};

fn prove_planar<I: IdentityOn<Planar>>(name: &str, seed: u64) {
    super::common::prove_on::<Planar, I>(&format!("SE(2) {name}"), seed)
}

/// `P_E = 𝕀̄ U_E` with `𝕀̄ = Ad*_{Q_d⁻¹} 𝕀 Ad_{Q_d⁻¹}` symmetric (`eq:binert_definition`,
/// `eq:error_hamiltonian` on SE(2)).
struct Binert;
impl IdentityOn<Planar> for Binert {
    fn residual<S: Scalar>(p: &PlanarPoint<S>) -> Vec<S> {
        let e = equivariant_error(&p.x, &p.d, &p.inertia);
        let ibar = error_inertia(&p.d.q, &p.inertia);
        let mut r = diff((ibar * e.u.0).as_slice(), e.xi.p.0.as_slice());
        r.extend(diff(ibar.as_slice(), ibar.transpose().as_slice()));
        r
    }
}

/// Along the dynamics: `Ṗ_E = ad*_{U_E} P_E + W_E` and `Q̇_E = Q_E U_E^∧` (`eq:P_E_dot`,
/// `eq:err_dynamics` on SE(2)).
struct ErrorSystem;
impl IdentityOn<Planar> for ErrorSystem {
    fn residual<S: Scalar>(p: &PlanarPoint<S>) -> Vec<S> {
        let e = equivariant_error(&p.x, &p.d, &p.inertia);
        let w_e = error_input(&e, &p.d, &p.w);
        let (u_e, pdot) = error_dynamics(&e, &w_e);
        let (xl, dl) = p.lifted(&p.w);
        let (inertia, _) = p.dual_parts();
        let el = equivariant_error(&xl, &dl, &inertia);
        let mut r = diff(&du(el.xi.p.0.as_slice()), pdot.0.as_slice());
        r.extend(diff(
            &du(&se2_coords(&el.xi.q)),
            &du(&se2_coords(&e.xi.q.lift(&u_e))),
        ));
        r
    }
}

/// The tracker: the evaluated law equals the law as derived, and along the closed loop
/// `L̇_E = -U_Eᵀ K_d U_E` for `L_E = H_E + k^R_p (1 - cos ψ_E) + ½ x_Eᵀ K^x_p x_E`.
struct Theorem;
impl IdentityOn<Planar> for Theorem {
    fn residual<S: Scalar>(p: &PlanarPoint<S>) -> Vec<S> {
        let t = Tracker::new(p.inertia, p.gains);
        let out = t.control(&p.x, &p.d);
        let mut r = diff(
            out.wrench.0.as_slice(),
            coordinate_free_law(&t, &p.x, &p.d).0.as_slice(),
        );
        let (xl, dl) = p.lifted(&out.wrench);
        let (inertia, gains) = p.dual_parts();
        let td = Tracker::new(inertia, gains);
        let el = equivariant_error(&xl, &dl, &inertia);
        let ldot = td.lyapunov(&el).du;
        r.push(ldot + t.dissipation(&out.error));
        // L_E from the state (½⟨ΔP, 𝕀⁻¹ΔP⟩ + Φ) equals H_E + Φ
        r.push(t.lyapunov(&out.error) - t.lyapunov_with_error(&p.x, &p.d, &out.error.xi.q));
        r.push(
            t.lyapunov(&out.error)
                - error_hamiltonian(&out.error)
                - t.gains.potential(&out.error.xi.q),
        );
        r
    }
}

#[test]
fn se2_error_hamiltonian_and_binert() {
    prove_planar::<Binert>("eq:binert_definition, eq:error_hamiltonian", 41);
}

#[test]
fn se2_error_system() {
    prove_planar::<ErrorSystem>("eq:P_E_dot, eq:err_dynamics", 42);
}

#[test]
fn se2_theorem() {
    prove_planar::<Theorem>(
        "the law as derived, and the theorem: dL/dt = -dissipation",
        43,
    );
    let _ = kirchhoff_lie::SE2::<f64>::identity();
}
