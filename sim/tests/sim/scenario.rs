//! The paper's scenario (`sec:simulation`): convergence, monotone Lyapunov function.

use kirchhoff_lie::LieGroup;
use kirchhoff_sim::scenario::Scenario;

/// Below this `L_E` the decrease per sample is smaller than the round-off of one step.
const ROUND_OFF: f64 = 1e-22;

#[test]
fn default_scenario_converges_monotonically() {
    let run = Scenario::paper()
        .build()
        .expect("the default scenario is valid");
    let samples = run.samples().expect("the scenario integrates");
    let l0 = samples[0].lyapunov;
    assert!(l0 > 1.0);
    for w in samples.windows(2) {
        if w[0].lyapunov > ROUND_OFF {
            assert!(
                w[1].lyapunov <= w[0].lyapunov,
                "L increased at t = {}: {:e} -> {:e}",
                w[1].t,
                w[0].lyapunov,
                w[1].lyapunov
            );
        }
    }
    let last = samples.last().unwrap();
    let orders = (l0 / last.lyapunov.max(f64::MIN_POSITIVE)).log10();
    assert!(
        orders >= 15.0,
        "L fell only {orders:.1} orders of magnitude"
    );
    // the state reaches the desired state (errors of the order √L)
    let e = last.x.q.inverse().compose(&last.desired.q).log().0.norm();
    assert!(e < 1e-6, "final pose error {e:e}");
    assert!((last.x.p - last.desired.p).0.norm() < 1e-6);
}

#[test]
fn with_damping_and_current_the_error_stays_bounded() {
    // Robustness study: Wu's damping and a 0.1 m/s current are unknown to the controller, which
    // has no integral action: the error settles to an offset (about 0.2 m here) instead of zero,
    // and L is no longer a Lyapunov function of the true system.
    let mut s = Scenario::paper();
    s.model_terms.linear_damping = kirchhoff_dynamics::vehicle::bluerov2::LINEAR_DAMPING;
    s.model_terms.quadratic_damping = kirchhoff_dynamics::vehicle::bluerov2::QUADRATIC_DAMPING;
    s.model_terms.current = kirchhoff_lie::nalgebra::Vector3::new(0.1, 0.0, 0.0);
    let run = s.build().unwrap();
    let last = *run
        .samples()
        .expect("the scenario integrates")
        .last()
        .unwrap();
    let dx = (last.x.q.translation - last.desired.q.translation).norm();
    assert!(dx.is_finite() && dx < 0.5, "position error {dx}");
    assert!(dx > 1e-3, "an unmodelled current should leave an offset");
}

/// The error-controlled RKMK 5(4) run of the paper's scenario lands on the same output times as
/// the fixed-step RKMK4 run (1 kHz), is closer than it to a run at 4 kHz, with fewer evaluations
/// of the vector field, and keeps `L_E` non-increasing up to its local error.
#[test]
fn adaptive_run_is_more_accurate_for_fewer_evaluations() {
    use kirchhoff_dynamics::closed_loop::{AdaptiveSettings, IntegrationError, StepSettings};
    use kirchhoff_sim::scenario::SE3Sample;
    let run = Scenario::paper().build().expect("valid");
    let fixed = run.samples().expect("the scenario integrates");
    let (step, every, horizon) = (
        run.settings.step(),
        run.settings.output_every(),
        run.settings.horizon(),
    );
    let settings = AdaptiveSettings::new(1e-7, 1e-9, horizon, step * every as f64).unwrap();
    let mut adaptive = Vec::new();
    let (_, stats) = run
        .simulate_adaptive(&settings, |s| adaptive.push(*s))
        .expect("the scenario integrates");
    let mut fine_run = run;
    fine_run.settings = StepSettings::new(step / 4.0, horizon, every * 4).unwrap();
    let fine = fine_run.samples().expect("the scenario integrates");
    assert_eq!(adaptive.len(), fixed.len());
    assert_eq!(fine.len(), fixed.len());
    let distance = |a: &[SE3Sample]| {
        a.iter().zip(&fine).fold(0.0f64, |m, (a, f)| {
            assert!((a.t - f.t).abs() < 1e-9, "sample times {} and {}", a.t, f.t);
            m.max(a.x.q.inverse().compose(&f.x.q).log().0.norm() + (a.x.p - f.x.p).0.norm())
        })
    };
    let (e_adaptive, e_fixed) = (distance(&adaptive), distance(&fixed));
    assert!(
        e_adaptive < 0.1 * e_fixed,
        "adaptive {e_adaptive:e}, fixed {e_fixed:e}"
    );
    assert!(
        stats.evaluations < 4 * run.settings.steps(),
        "{stats:?} against {} evaluations",
        4 * run.settings.steps()
    );
    let rise = adaptive
        .windows(2)
        .map(|w| w[1].lyapunov - w[0].lyapunov)
        .fold(f64::MIN, f64::max);
    // the exact flow has L̇ ≤ 0; a step may add its local error (of the tolerance, here far
    // above round-off), so increases are allowed only at that level once L_E is tiny
    assert!(
        rise <= 1e-16 * adaptive[0].lyapunov,
        "L_E rises by {rise:e}"
    );
    // settings and failures are typed errors
    assert!(AdaptiveSettings::new(0.0, 1e-9, 1.0, 0.1).is_err());
    assert!(AdaptiveSettings::new(1e-6, 1e-9, 1.0, f64::NAN).is_err());
    // an initial step of zero and a minimum of zero would never advance: refused
    assert!(settings.with_steps(0.0, 0.0).is_err());
    assert!(settings.with_steps(1e-3, 0.0).is_err());
    assert!(settings.with_steps(1e-3, 1e-2).is_err());
    let tight = settings.with_steps(1e-3, 1e-3).unwrap();
    assert!(matches!(
        run.simulate_adaptive(&tight, |_| {}),
        Err(IntegrationError::StepTooSmall { .. })
    ));
}

/// A horizon that is not a multiple of the output interval ends with a sample at the horizon.
#[test]
fn adaptive_samples_end_at_the_horizon() {
    let run = Scenario::paper().build().expect("valid");
    let settings =
        kirchhoff_dynamics::closed_loop::AdaptiveSettings::new(1e-6, 1e-8, 1.05, 0.1).unwrap();
    let mut t = Vec::new();
    let (_, stats) = run
        .simulate_adaptive(&settings, |s| t.push(s.t))
        .expect("integrates");
    assert_eq!(t.len(), 12, "{t:?}");
    assert!((t[10] - 1.0).abs() < 1e-12 && t[11] == 1.05, "{t:?}");
    assert!(stats.accepted > 0);
}

/// The paper's scenario with `controller.frame = "body"` flies the body-frame law: it
/// converges, and the recorded `L` (now `L_B`) does not increase beyond the integrator's error.
#[test]
fn the_paper_scenario_flies_the_body_frame_law_as_an_option() {
    use kirchhoff_dynamics::body_frame::ErrorFrame;
    let mut s = kirchhoff_sim::scenario::Scenario::paper();
    s.controller.frame = ErrorFrame::Body;
    let run = s.build().unwrap();
    let samples = run.samples().unwrap();
    for w in samples.windows(2) {
        assert!(
            w[1].lyapunov <= w[0].lyapunov * (1.0 + 1e-9) + 1e-12,
            "L_B rose from {} to {} at t = {}",
            w[0].lyapunov,
            w[1].lyapunov,
            w[1].t
        );
    }
    let last = samples.last().unwrap();
    let e = (last.x.q.translation - last.desired.q.translation).norm();
    assert!(e < 1e-3, "{e} m off the helix");
    // and the paper's law is the default, with its outputs
    assert_eq!(
        kirchhoff_sim::scenario::Scenario::paper().controller.frame,
        ErrorFrame::Spatial
    );
}

/// A manifest written before the restoring keys were spelled `centre_of_…` (and before the
/// certificate recorded its hypotheses) still loads and replays: the realistic vehicle's 0.5 s,
/// whose manifest and CSV the command wrote then (`tests/data/old-realistic`), gives the same
/// CSV byte for byte.
#[test]
fn an_old_manifest_replays_to_the_same_csv() {
    let data = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/old-realistic");
    let manifest = std::fs::read_to_string(data.join("manifest.json")).unwrap();
    assert!(manifest.contains("\"center_of_gravity\"") && !manifest.contains("hypotheses"));
    let dir = super::cli::Scratch::new("old-manifest");
    let out = dir.join("replay");
    let o = super::cli::run(
        super::cli::bin()
            .args(["--config"])
            .arg(data.join("manifest.json"))
            .args(["--no-plots", "--out"])
            .arg(&out),
    );
    assert!(o.status.success(), "{}", super::cli::stderr(&o));
    assert_eq!(
        std::fs::read(out.join("trajectory.csv")).unwrap(),
        std::fs::read(data.join("trajectory.csv")).unwrap()
    );
    let new = std::fs::read_to_string(out.join("manifest.json")).unwrap();
    assert!(new.contains("\"centre_of_gravity\"") && !new.contains("center_of"));
}
