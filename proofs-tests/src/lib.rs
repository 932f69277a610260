//! # kirchhoff-proofs
//!
//! The reference suite for Hampsey, van Goor, Banavar and Mahony, *Tracking Control for a
//! Dynamic Model of an Underwater Submersible* (IFAC 2026): every identity the controller's
//! proof rests on and every correction to the printed equations, checked against the generic
//! code of `kirchhoff-lie` and `kirchhoff-dynamics` (and the generated code).
//!
//! The tests (`tests/proofs.rs`, one binary, grouped by the paper's sections) are named after
//! the equation labels they check.
//!
//! | identity | float property test (f64) | exact (ℚ, randomised proof) |
//! | --- | --- | --- |
//! | group axioms, SO(3), SE(3), `SE(3) ⋉ ℝ⁶` (`eq:group_mul`) | `float::eq_group_mul` (and every group and scalar in `kirchhoff-lie`) | `eq_group_mul_exact` |
//! | `Ad_{XY} = Ad_X Ad_Y`, `⟨Ad*_X P, u⟩ = ⟨P, Ad_X u⟩`, cotangent `Ad` | `float::adjoint_identities_float` | `adjoint_identities` |
//! | `eq:ad_ids` (time derivatives of `Ad_X`, `Ad*_{X⁻¹}`) | `float::adjoint_identities_float` (central differences) | `eq_ad_ids` |
//! | `eq:trace_id` (corrected sign), `eq:so3_proj` | | `eq_trace_id` |
//! | `eq:se3_dynamics`: energy, Kirchhoff's integrals, components | in `kirchhoff-dynamics` (and Fossen's `m2c`) | `eq_se3_dynamics_conservation` |
//! | `eq:err_def` = `eq:err_states` | `eq_err_states` | `eq_err_def_equals_eq_err_states` |
//! | `P_E = 𝕀̄ U_E` (`eq:error_hamiltonian`, `eq:binert_definition`) | `eq_error_hamiltonian` | `eq_binert_definition` |
//! | `eq:P_E_dot`, `eq:err_dynamics` with the corrected `eq:err_inputs` | `eq_err_dynamics` | `eq_p_e_dot` |
//! | coordinate-free law = `eq:tau_input`, `eq:f_input` | `eq_tau_input` | `eq_tau_input_exact` |
//! | `eq:dot_H_id` | | `eq_dot_h_id` |
//! | `eq:dot_potential` (corrected factor) | | `eq_dot_potential` |
//! | theorem: `L̇_E = -ω_Eᵀ K^R_d ω_E - v_Eᵀ K^x_d v_E` | `theorem_dissipation` (dual numbers), `theorem_monotone_along_simulations` | `theorem_exact` |
//! | footnote: Hessian of `tr(K^R_p(I - R_E))` PD iff `λᵢ + λⱼ > 0` | `footnote_hessian` (faer) | |
//! | generated code = generic code | `generated_equals_generic` | |
//! | the printed `L_E` is not monotone | `printed_lyapunov_is_not_monotone` | `theorem_exact` (refutation) |
//! | every equation label is cited in the code's documentation and in a test | `labels::every_equation_label_is_cited_in_the_code_and_in_a_test` | |
//! | spectrum of the linearised closed loop along the helix (analysis, not proof) | `closed_loop_spectrum_along_the_default_helix` | |
//! | beyond the paper: `eq:restoring` (`W_rest = -∇V`), the energy with the potential, the advected form | `dynamics::restoring::fossen_restoring_cross_check` (Fossen's `g(η)`) | `future_work::eq_restoring_exact`, `advected_form_exact` |
//! | the restoring laws: ignored (refuted), compensated, credited, the moment left uncancelled on level trajectories, credit = retuned compensation | `sampled::every_restoring_law_flies_the_realistic_vehicle` (in `kirchhoff-sim`) | `future_work::restoring_laws_exact`, `credit_is_compensation_with_retuned_gains_exact` |
//! | the lever arm: the body-frame law (`eq:body_law`, `eq:body_lyapunov`), its independence of the origin, the moving origin (refuted), the damping schedule | `dynamics::body_frame` (flown 1000 m away) | `future_work::lever_arm_candidates_exact`, `body_frame_law_with_restoring_exact` |
//! | the certified level `c* = λ₁ + λ₂` (half turns about the eigenvectors of `K^R_p`) | `statistics::every_certified_sample_converges_on_the_ideal_model` (in `kirchhoff-sim`) | `certified::certified_level_exact` |
//! | the reference vectors (`vectors/`, 34 digits from mpmath; `docs/conformance.md`) | `vectors::reference_vectors_f64`, `_f32` ([`vectors`] loads them and decides the rule exactly) | |
//!
//! The exact checks evaluate each identity at [`exact::POINTS`] random rational points drawn
//! from a set of [`exact::SAMPLE_SET`] values per parameter; [`exact`] explains why passing is
//! a randomised proof, and each test prints its degree bound and the resulting probability bound.
//! `docs/errata.md` lists the printed equations that fail, each with a test that finds an exact
//! counterexample to the printed form and proves the corrected one.

pub mod degree;
pub mod exact;
pub mod planar;
pub mod printed;
pub mod rational;
pub mod strategies;
pub mod vectors;
