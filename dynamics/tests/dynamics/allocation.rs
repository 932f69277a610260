//! The BlueROV2 Heavy's thrusters and the two allocators: the published single-axis figures,
//! reachable wrenches met exactly within the bounds, the box-constrained least squares against
//! the interior point solver `clarabel`, and the thrusters' response.

use kirchhoff_dynamics::allocation::{Allocator, BoxLeastSquares, PseudoInverse};
use kirchhoff_dynamics::vehicle::bluerov2::{self, WRENCH_LIMITS};
use kirchhoff_lie::Wrench;
use proptest::prelude::*;

#[test]
fn published_single_axis_capabilities_at_40_newtons() {
    let cap = bluerov2::thrusters()
        .with_symmetric_limit(40.0)
        .axis_capability();
    for k in 0..6 {
        // the published figures are rounded to 0.1 (surge and sway 113.1 are given as 113)
        assert!(
            (cap[k] - WRENCH_LIMITS[k]).abs() <= 0.15,
            "axis {k}: {} vs the published {}",
            cap[k],
            WRENCH_LIMITS[k]
        );
    }
}

#[test]
fn allocation_matrix_columns_are_moment_and_direction() {
    let b = bluerov2::thrusters().allocation_matrix();
    // T1 at (0.156, 0.111, 0.085) pushing along (c, -c, 0): r × d by hand
    let c = std::f64::consts::FRAC_1_SQRT_2;
    let want = [0.085 * c, 0.085 * c, -0.156 * c - 0.111 * c, c, -c, 0.0];
    for (r, w) in want.iter().enumerate() {
        assert!((b[(r, 0)] - w).abs() < 1e-15, "row {r}");
    }
    // T5, vertical at (0.12, 0.218, 0), up: moment (-0.218, 0.12, 0)
    let want = [-0.218, 0.12, 0.0, 0.0, 0.0, -1.0];
    for (r, w) in want.iter().enumerate() {
        assert!((b[(r, 4)] - w).abs() < 1e-15, "row {r}");
    }
    assert_eq!(b.rank(1e-9), 6, "every wrench direction can be produced");
}

/// `max|a - b| ≤ tol (1 + max|b|)`.
fn near(a: &[f64], b: &[f64], tol: f64) -> bool {
    let s = 1.0 + b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol * s)
}

fn wrench(v: [f64; 6]) -> Wrench<f64, 6> {
    Wrench::from_fn(|i| v[i])
}

proptest! {
    /// A wrench the thrusters can give is given exactly, within the bounds; and when the
    /// pseudo-inverse's thrusts fit, the two allocators agree.
    #[test]
    fn reachable_wrenches_are_met_exactly(t in proptest::array::uniform8(-1.0..1.0f64)) {
        let th = bluerov2::thrusters();
        let (lo, hi) = th.bounds();
        let t: [f64; 8] = std::array::from_fn(|i| if t[i] < 0.0 { -t[i] * lo[i] } else { t[i] * hi[i] } * 0.999);
        let w = th.wrench(&t);
        let a = BoxLeastSquares::attitude_first(th).allocate(&w);
        prop_assert!(near(a.wrench.0.as_slice(), w.0.as_slice(), 1e-7), "{:?} vs {:?}", a.wrench, w);
        for i in 0..8 {
            prop_assert!(a.thrusts[i] >= lo[i] && a.thrusts[i] <= hi[i]);
        }
        let p = PseudoInverse::new(th).unwrap().allocate(&w);
        if !p.saturated {
            prop_assert!(near(&p.thrusts, &a.thrusts, 1e-6));
        }
    }

    /// The active-set solution is the optimum: its objective is no larger than clarabel's (to
    /// clarabel's tolerance) and the two give the same wrench, for wrenches up to three times
    /// the capability (deep saturation included). (The thrusts themselves may differ along the
    /// allocation matrix's two-dimensional null space, where only the tiny `ε‖t‖²` tells
    /// solutions apart, below clarabel's tolerance; ours has the smaller norm.)
    #[test]
    fn box_least_squares_equals_clarabel(v in proptest::array::uniform6(-3.0..3.0f64)) {
        let th = bluerov2::thrusters();
        let (lo, hi) = th.bounds();
        let w = wrench(std::array::from_fn(|k| v[k] * WRENCH_LIMITS[k]));
        let a = BoxLeastSquares::attitude_first(th);
        let ours = a.allocate(&w).thrusts;
        // clarabel at 1e-12, or at 1e-10 where it stops short of 1e-12 (in deep saturation its
        // status can be AlmostSolved with an objective 1e-5 relative above the optimum)
        let theirs = super::clarabel::solve(&a, &w, (&lo, &hi), Some(1e-12))
            .or_else(|_| super::clarabel::solve(&a, &w, (&lo, &hi), Some(1e-10)));
        prop_assert!(theirs.is_ok(), "clarabel: {theirs:?}");
        let theirs = theirs.unwrap();
        let (fo, ft) = (a.objective(&w, &ours), a.objective(&w, &theirs));
        prop_assert!(fo <= ft + 1e-8 * ft.abs().max(1.0), "ours {fo} > clarabel's {ft}");
        let (wo, wt) = (th.wrench(&ours), th.wrench(&theirs));
        prop_assert!(near(wo.0.as_slice(), wt.0.as_slice(), 1e-6), "{wo:?} vs {wt:?}");
        let norm = |t: &[f64; 8]| t.iter().map(|x| x * x).sum::<f64>();
        prop_assert!(norm(&ours) <= norm(&theirs) * (1.0 + 1e-6) + 1e-9);
        for i in 0..8 {
            prop_assert!(ours[i] >= lo[i] && ours[i] <= hi[i]);
        }
    }

    /// Under saturation the weighted allocator keeps the torque error no larger than the
    /// clipped pseudo-inverse's (attitude first).
    #[test]
    fn attitude_comes_first_under_saturation(v in proptest::array::uniform6(-3.0..3.0f64)) {
        let th = bluerov2::thrusters();
        let w = wrench(std::array::from_fn(|k| v[k] * WRENCH_LIMITS[k]));
        let a = BoxLeastSquares::attitude_first(th).allocate(&w);
        let p = PseudoInverse::new(th).unwrap().allocate(&w);
        let torque_error = |x: &Wrench<f64, 6>| (x.split().0 - w.split().0).norm();
        let weighted = |x: &Wrench<f64, 6>| 100.0 * torque_error(x).powi(2) + (x.split().1 - w.split().1).norm_squared();
        prop_assert!(weighted(&a.wrench) <= weighted(&p.wrench) * (1.0 + 1e-9) + 1e-9);
    }
}

#[test]
fn thruster_response_lag_deadband_and_saturation() {
    let mut th = bluerov2::thrusters();
    th.time_constant = 0.1;
    th.deadband = 0.5;
    let (lo, hi) = th.bounds();
    let zero = [0.0; 8];
    let mut cmd = [10.0; 8];
    cmd[1] = 0.3; // inside the deadband
    cmd[2] = 1e3; // beyond the forward limit
    cmd[3] = -1e3; // beyond the reverse limit
    let after = th.respond(&zero, &cmd, 0.1);
    let a = 1.0 - (-1.0f64).exp();
    assert!((after[0] - 10.0 * a).abs() < 1e-12);
    assert_eq!(after[1], 0.0);
    assert!((after[2] - hi[2] * a).abs() < 1e-9);
    assert!((after[3] - lo[3] * a).abs() < 1e-9);
    // held long enough, the thrust reaches the (saturated) command
    let mut t = zero;
    for _ in 0..200 {
        t = th.respond(&t, &cmd, 0.01);
    }
    assert!((t[2] - hi[2]).abs() < 1e-6 && (t[0] - 10.0).abs() < 1e-6);
}

/// Thrusters that cannot produce every wrench direction are refused by the pseudo-inverse with
/// a typed error: all eight horizontal (no heave, roll or pitch), and the Heavy with one
/// vertical thruster pushing sideways, which still has full rank, is accepted.
#[test]
fn rank_deficient_thrusters_are_refused() {
    use kirchhoff_dynamics::validation::ParameterError;
    let mut flat = bluerov2::thrusters();
    for t in &mut flat.thrusters[4..] {
        t.direction = [1.0, 0.0, 0.0];
    }
    assert!(matches!(
        flat.full_rank(),
        Err(ParameterError::ThrustersRankDeficient { .. })
    ));
    assert!(matches!(
        PseudoInverse::new(flat),
        Err(ParameterError::ThrustersRankDeficient { .. })
    ));
    let mut one = bluerov2::thrusters();
    one.thrusters[7].direction = [0.0, 1.0, 0.0];
    assert!(PseudoInverse::new(one).is_ok());
}
