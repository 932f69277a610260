//! The equivariant error (`eq:err_def`, `eq:err_states`), the Hamiltonian error identity
//! (`eq:error_hamiltonian`, `eq:binert_definition`), the error inputs (`eq:err_inputs`,
//! corrected) and the error dynamics (`eq:P_E_dot`, `eq:err_dynamics`).

use super::common::*;
use kirchhoff_dynamics::tracking_error::{
    equivariant_error, error_dynamics, error_hamiltonian, error_inertia, error_input,
};
use kirchhoff_lie::{LieGroup, SE3, SE3Cotangent};
use proptest::prelude::*;

proptest! {
    /// `eq:err_def` (the group error) equals the components `eq:err_states`.
    #[test]
    fn err_def_equals_err_states(x in state(), d in desired()) {
        let e = x.right_error(&d.state());
        let (re, xe, pie, pe) = kirchhoff_dynamics::equal_forms::se3_error_states(&x, &d);
        assert_close(&se3_coords(&e.q), &re.iter().chain(xe.iter()).copied().collect::<Vec<_>>(), 1e-13, "Q_E");
        let (a, b) = e.p.split();
        assert_close(&a.iter().chain(b.iter()).copied().collect::<Vec<_>>(), &pie.iter().chain(pe.iter()).copied().collect::<Vec<_>>(), 1e-13, "P_E");
        // and it is the product with the inverse in the cotangent group
        let e2 = x.compose(&d.state().inverse());
        assert_close(&e2.p.0.iter().copied().collect::<Vec<_>>(), &e.p.0.iter().copied().collect::<Vec<_>>(), 1e-13, "(Q,P)(Q_d,P_d)⁻¹");
    }

    /// `P_E = 𝕀̄ U_E` and `U_E = ∂H_E/∂P_E = 𝕀̄⁻¹ P_E`, `H_E = ½ P_Eᵀ 𝕀̄⁻¹ P_E`.
    #[test]
    fn error_hamiltonian_identity(x in state(), d in desired()) {
        let inertia = bluerov();
        let e = equivariant_error(&x, &d, &inertia);
        let ibar = error_inertia(&d.q, &inertia);
        // Ī has entries of order M |x_d|²: scale the tolerance by |Ī| |U_E|
        let scale = ibar.abs().max() * e.u.0.abs().max();
        let dev = (ibar * e.u.0 - e.xi.p.0).abs().max();
        prop_assert!(dev <= 1e-14 * 16.0 * (1.0 + scale), "P_E = Ī U_E: {dev:e} vs scale {scale:e}");
        let ibar_inv = ibar.try_inverse().unwrap();
        let h = 0.5 * e.xi.p.0.dot(&(ibar_inv * e.xi.p.0));
        prop_assert!((h - error_hamiltonian(&e)).abs() < 1e-10 * (1.0 + h));
        // the components of U_E are those of eq:err_inputs
        let (we, ve) = kirchhoff_dynamics::equal_forms::se3_error_velocity(&x, &d, &inertia);
        let (a, b) = e.u.split();
        prop_assert!((a - we).norm() + (b - ve).norm() < 1e-12 * (1.0 + e.u.0.norm()));
    }

    /// The coordinate-free error input equals the corrected component form; the printed
    /// `eq:err_inputs` misses `x_d × f_E`.
    #[test]
    fn error_inputs_components(x in state(), d in desired(), w in six(20.0)) {
        let inertia = bluerov();
        let w = kirchhoff_lie::Momentum::from_fn(|i| w[i]);
        let e = equivariant_error(&x, &d, &inertia);
        let free = error_input(&e, &d, &w);
        let comp = kirchhoff_dynamics::equal_forms::se3_error_input(&x, &d, &inertia, &w);
        assert_close(&free.0.iter().copied().collect::<Vec<_>>(), &comp.0.iter().copied().collect::<Vec<_>>(), 1e-12, "W_E");
        let printed = kirchhoff_proofs::printed::error_input_as_printed(&x, &d, &inertia, &w);
        let (_, fe) = comp.split();
        let gap = (printed - comp).0.norm();
        prop_assert!((gap - d.q.translation.cross(&fe).norm()).abs() < 1e-9 * (1.0 + gap));
    }

    /// `eq:P_E_dot`, `eq:err_dynamics`: the time derivative of the error along the dynamics
    /// (by dual numbers) is `Q̇_E = Q_E U_E^∧`, `Ṗ_E = ad*_{U_E} P_E + W_E`.
    #[test]
    fn error_dynamics_hold(x in state(), d in desired(), w in six(20.0)) {
        let inertia = bluerov();
        let w = kirchhoff_lie::Momentum::from_fn(|i| w[i]);
        let e = equivariant_error(&x, &d, &inertia);
        let (u_e, pdot_e) = error_dynamics(&e, &error_input(&e, &d, &w));
        let ed = equivariant_error(&lift_state(&x, &inertia, &w), &lift_desired(&d, &inertia), &inertia.cast());
        let pdot: Vec<f64> = ed.xi.p.0.iter().map(|v| v.du).collect();
        assert_close(&pdot, &pdot_e.0.iter().copied().collect::<Vec<_>>(), 1e-11, "Ṗ_E");
        let qdot = SE3::<f64>::hat(&u_e);
        let qe = e.xi.q.to_homogeneous() * qdot;
        let r = ed.xi.q.rotation.matrix();
        let t = ed.xi.q.translation;
        let got: Vec<f64> = r.iter().map(|v| v.du).chain(t.iter().map(|v| v.du)).collect();
        let want: Vec<f64> = qe.fixed_view::<3, 3>(0, 0).iter().chain(qe.fixed_view::<3, 1>(0, 3).iter()).copied().collect();
        assert_close(&got, &want, 1e-11, "Q̇_E");
        let _ = SE3Cotangent::<f64>::identity();
    }
}
