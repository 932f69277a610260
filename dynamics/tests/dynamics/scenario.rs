//! The paper's scenario (`sec:simulation`): convergence, monotone Lyapunov function.

use kirchhoff_dynamics::scenario::Scenario;
use kirchhoff_lie::LieGroup;

/// Below this `L_E` the decrease per sample is smaller than the round-off of one step.
const ROUND_OFF: f64 = 1e-22;

#[test]
fn default_scenario_converges_monotonically() {
    let run = Scenario::paper()
        .build()
        .expect("the default scenario is valid");
    let samples = run.samples();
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
    s.model_terms.linear_damping = kirchhoff_dynamics::vehicle::LINEAR_DAMPING;
    s.model_terms.quadratic_damping = kirchhoff_dynamics::vehicle::QUADRATIC_DAMPING;
    s.model_terms.current = [0.1, 0.0, 0.0];
    let run = s.build().unwrap();
    let last = *run.samples().last().unwrap();
    let dx = (last.x.q.translation - last.desired.q.translation).norm();
    assert!(dx.is_finite() && dx < 0.5, "position error {dx}");
    assert!(dx > 1e-3, "an unmodelled current should leave an offset");
}
