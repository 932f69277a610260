//! Section `sec:simulation`: along simulated closed-loop trajectories `L_E` is non-increasing
//! (and the printed `L_E` is not); the generated code equals the generic code; the spectrum of
//! the linearised closed loop along the default helix.

use kirchhoff_dynamics::controller::Tracker;
use kirchhoff_dynamics::tracking_error::equivariant_error;
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_lie::nalgebra::Matrix3;
use kirchhoff_lie::{SE3Cotangent, Twist};
use kirchhoff_proofs::strategies::{desired, gains, state};
use kirchhoff_sim::scenario::Scenario;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: 8, ..ProptestConfig::default() })]

    /// From random perturbations with random gains (3 s at 1 kHz), `L_E` never increases by
    /// more than the integrator's error (relative `1e-9`, RKMK4 at this step).
    #[test]
    fn theorem_monotone_along_simulations(dx in proptest::array::uniform3(-2.0..2.0f64), dr in proptest::array::uniform3(-2.0..2.0f64), g in gains()) {
        let mut s = Scenario::paper();
        s.gains = g;
        s.gains.k_rp = g.k_rp * 20.0;
        s.perturbation.position = dx;
        s.perturbation.rotation = dr;
        s.integrator.horizon = 3.0;
        s.integrator.output_every = 1;
        let samples = s.build().unwrap().samples().expect("the scenario integrates");
        let l0 = samples[0].lyapunov;
        for w in samples.windows(2) {
            prop_assert!(w[1].lyapunov <= w[0].lyapunov + 1e-9 * l0, "L rose at t = {}: {:e} -> {:e}", w[1].t, w[0].lyapunov, w[1].lyapunov);
        }
    }

    /// Generated code equals generic code (the full comparison is in `kirchhoff-generated`).
    #[test]
    fn generated_equals_generic(x in state(), d in desired(), g in gains()) {
        let inertia = kirchhoff_dynamics::vehicle::bluerov2::inertia();
        let g = kirchhoff_dynamics::gains::SE3Gains { k_rp: Matrix3::from_diagonal(&g.k_rp.diagonal()), ..g };
        let t = Tracker { inertia, gains: g };
        let u = kirchhoff_generated::f64::control_law(&args(&x, &d, &t));
        let w = t.control(&x, &d).wrench;
        for (k, uk) in u.iter().enumerate() {
            prop_assert!((uk - w.get(k)).abs() <= 1e-12 * (1.0 + w.0.abs().max()));
        }
    }
}

/// The generated struct of the SE(3) functions at a state, desired sample and controller,
/// filled through the declaration's storage (the layout is the generator's).
fn args(
    x: &SE3Cotangent<f64>,
    d: &kirchhoff_dynamics::tracking_error::Desired<kirchhoff_lie::SE3<f64>, 6>,
    t: &kirchhoff_dynamics::controller::SE3Tracker<f64>,
) -> kirchhoff_generated::f64::TrackingArgs {
    use kirchhoff_codegen::StoreArguments;
    let s = kirchhoff_generated_functions::tracking_args(x, d, t).storage();
    kirchhoff_generated::f64::TrackingArgs::from_storage(&s.try_into().expect("length"))
}

/// The printed `L_E` (no halves on the potential) increases along a closed loop: lightly damped
/// gains, so that potential and kinetic energy exchange (`dL_printed/dt = -dissipation +
/// ⟨∇Φ, U_E⟩` has no sign), while the corrected `L_E` falls at every step.
#[test]
fn printed_lyapunov_is_not_monotone() {
    let mut s = Scenario::paper();
    let diag = |k: f64| Matrix3::identity() * k;
    s.gains.k_rd = diag(2.0);
    s.gains.k_xd = diag(4.0);
    s.integrator.horizon = 5.0;
    s.integrator.output_every = 1;
    let run = s.build().unwrap();
    let samples = run.samples().expect("the scenario integrates");
    let printed: Vec<f64> = samples
        .iter()
        .map(|s| {
            let e = equivariant_error(&s.x, &s.desired, &run.tracker.inertia);
            let h = kirchhoff_dynamics::tracking_error::error_hamiltonian(&e);
            h + 2.0 * (s.lyapunov - h)
        })
        .collect();
    let rises = printed
        .windows(2)
        .filter(|w| w[1] > w[0] && w[0] > 1e-20)
        .count();
    println!("printed L_E rises at {rises} of {} samples", printed.len());
    assert!(rises > 0);
    assert!(
        samples.windows(2).all(|w| w[1].lyapunov <= w[0].lyapunov),
        "the corrected L_E must not rise"
    );
}

/// Analysis, not a proof: the 12x12 Jacobian of the closed loop at the equilibrium
/// (`Q = Q_d`, `P = P_d`) of the default helix, frozen at several times (from the generated
/// code), and its eigenvalues (faer). The theorem is about the time-varying system; a frozen-time
/// spectrum only suggests the local decay rate. Printed with `--nocapture`.
#[test]
fn closed_loop_spectrum_along_the_default_helix() {
    let run = Scenario::paper().build().unwrap();
    let mut slowest = f64::INFINITY;
    for t in [0.0, 10.0, 20.0, 30.0] {
        let d = run.helix.desired(t);
        let x = d.state();
        let (_, j) = kirchhoff_generated::f64::closed_loop_jacobian(&args(&x, &d, &run.tracker));
        let m = faer::Mat::<f64>::from_fn(12, 12, |r, c| j[r][c]);
        let eig = m.eigenvalues().expect("eigenvalues");
        assert_eq!(eig.len(), 12);
        let max_re = eig.iter().map(|e| e.re).fold(f64::MIN, f64::max);
        let min_re = eig.iter().map(|e| e.re).fold(f64::MAX, f64::min);
        println!("t = {t:4.1}: Re λ ∈ [{min_re:.3}, {max_re:.3}] (frozen-time linearisation)");
        assert!(eig.iter().all(|e| e.re.is_finite() && e.im.is_finite()));
        slowest = slowest.min(-max_re);
    }
    println!(
        "slowest frozen-time decay rate: {slowest:.3} 1/s (e-folding time {:.2} s)",
        1.0 / slowest
    );
    let _ = Twist::<f64, 6>::zero();
}
