//! The sampled-data loop with thrusters: disturbance rejection under a current, re-anchoring,
//! delay and noise, determinism; thruster layouts of one's own.

use kirchhoff_dynamics::allocation::BoxLeastSquares;
use kirchhoff_dynamics::model::Kirchhoff;
use kirchhoff_dynamics::sampled::{Noise, SampledLoop, SampledSettings};
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_dynamics::vehicle::bluerov2;
use kirchhoff_lie::nalgebra::Vector3;
use kirchhoff_lie::{LieGroup, SE3};
use kirchhoff_sim::realistic::AllocationMethod;
use kirchhoff_sim::scenario::Scenario;

fn settings(observer_gain: f64, reanchor: bool) -> SampledSettings {
    SampledSettings {
        rate: 100.0,
        substeps: 4,
        delay: 0,
        noise: Noise::default(),
        seed: 1,
        reanchor,
        observer_gain,
        frame: Default::default(),
        restoring: Default::default(),
    }
}

/// The largest position error over the last `tail` seconds of a `horizon`-second run on the
/// helix with Wu's damping and a current, starting on the desired state.
fn steady_error(current: f64, s: SampledSettings, horizon: f64, tail: f64) -> f64 {
    let run = Scenario::paper().build().unwrap();
    let mut terms = bluerov2::damping();
    terms.current = Vector3::new(current, 0.0, 0.0);
    let plant = Kirchhoff {
        terms: Some(terms),
        ..run.plant
    };
    let thrusters = bluerov2::thrusters();
    let allocator = BoxLeastSquares::attitude_first(thrusters);
    let l = SampledLoop {
        plant: &plant,
        tracker: &run.tracker,
        trajectory: &run.helix,
        thrusters: &thrusters,
        allocator: &allocator,
        settings: s,
    };
    let x0 = run.helix.desired(0.0).state();
    let samples = (horizon * s.rate) as usize;
    let mut worst = 0.0f64;
    l.simulate(&x0, samples, |r| {
        if r.t >= horizon - tail {
            worst = worst.max((r.x.q.translation - r.desired.q.translation).norm());
        }
    })
    .expect("the run completes");
    worst
}

#[test]
fn disturbance_observer_removes_the_steady_error_of_a_current() {
    let without = steady_error(0.2, settings(0.0, true), 60.0, 20.0);
    let with = steady_error(0.2, settings(10.0, true), 60.0, 20.0);
    println!(
        "0.2 m/s current, Wu's damping, 100 Hz: steady position error {without:.4} m without, {with:.5} m with the observer"
    );
    assert!(without > 0.1, "{without}");
    assert!(with < 0.01, "{with}");
}

/// The helix translated by `c`: the same task, farther from the inertial origin.
struct Shifted<'a>(
    &'a kirchhoff_dynamics::trajectory::HelixTrajectory,
    Vector3<f64>,
);

impl Trajectory<SE3<f64>, 6> for Shifted<'_> {
    fn desired(&self, t: f64) -> kirchhoff_dynamics::tracking_error::Desired<SE3<f64>, 6> {
        let mut d = self.0.desired(t);
        d.q.translation += self.1;
        d
    }
}

/// The position error at the end of a 20 s run from the paper's perturbation scaled by
/// `1/10`, with the helix `distance` metres from the origin; `None` if it diverges.
fn final_error(distance: f64, s: SampledSettings) -> Option<f64> {
    let run = Scenario::paper().build().unwrap();
    let shift = Vector3::new(distance, 0.0, 0.0);
    let helix = Shifted(&run.helix, shift);
    let thrusters = bluerov2::thrusters().with_symmetric_limit(1e6);
    let allocator = BoxLeastSquares::attitude_first(thrusters);
    let l = SampledLoop {
        plant: &run.plant,
        tracker: &run.tracker,
        trajectory: &helix,
        thrusters: &thrusters,
        allocator: &allocator,
        settings: s,
    };
    let d0 = helix.desired(0.0);
    let mut x0 = d0.state();
    x0.q = x0.q.compose(&SE3::exp(&kirchhoff_lie::Twist::from_fn(|i| {
        [0.15, 0.45, 0.06, 0.1, 0.15, 0.08][i]
    })));
    let mut last = f64::NAN;
    let ok = l.simulate(&x0, (20.0 * s.rate) as usize, |r| {
        last = (r.x.q.translation - r.desired.q.translation).norm()
            + r.desired
                .q
                .rotation
                .inverse()
                .compose(&r.x.q.rotation)
                .log()
                .0
                .norm();
    });
    match ok {
        Ok(_) if last.is_finite() && last < 1e3 => Some(last),
        _ => None,
    }
}

#[test]
fn reanchoring_makes_the_loop_independent_of_the_origin() {
    // with a fixed origin the loop stiffens with the lever arm |x_d|: sampled at 1 kHz it
    // converges on the paper's helix (radius 2 m), at 100 Hz it is lost already there
    let fast = SampledSettings {
        rate: 1000.0,
        substeps: 1,
        ..settings(0.0, false)
    };
    let fixed = final_error(0.0, fast).expect("converges at 1 kHz");
    assert!(fixed < 1e-3, "{fixed}");
    assert!(final_error(0.0, settings(0.0, false)).is_none_or(|e| e > 1.0));
    // re-anchored, the run 1000 m away is the run at the origin, to round-off of the shift
    let near = final_error(0.0, settings(0.0, true)).unwrap();
    let far = final_error(1000.0, settings(0.0, true)).unwrap();
    assert!(near < 1e-3 && (near - far).abs() < 1e-6, "{near} vs {far}");
}

#[test]
fn thrusts_stay_within_bounds_and_runs_are_reproducible_with_delay_and_noise() {
    let run = Scenario::paper().build().unwrap();
    let mut terms = bluerov2::damping();
    terms.current = Vector3::new(0.1, 0.05, 0.0);
    let plant = Kirchhoff {
        terms: Some(terms),
        ..run.plant
    };
    let mut thrusters = bluerov2::thrusters();
    thrusters.time_constant = 0.05;
    let allocator = BoxLeastSquares::attitude_first(thrusters);
    let mut s = settings(10.0, true);
    s.delay = 8; // 20 ms at 4 substeps of 2.5 ms
    s.noise = Noise {
        attitude: 1e-3,
        position: 2e-3,
        momentum: 0.02,
    };
    let (lo, hi) = thrusters.bounds();
    let go = |seed: u64| {
        let l = SampledLoop {
            plant: &plant,
            tracker: &run.tracker,
            trajectory: &run.helix,
            thrusters: &thrusters,
            allocator: &allocator,
            settings: SampledSettings { seed, ..s },
        };
        let mut out = Vec::new();
        l.simulate(&run.x0, 1000, |r| {
            for i in 0..8 {
                assert!(r.allocation.thrusts[i] >= lo[i] && r.allocation.thrusts[i] <= hi[i]);
                assert!(r.thrusts[i] >= lo[i] - 1e-9 && r.thrusts[i] <= hi[i] + 1e-9);
            }
            out.push((r.t, r.x.q.translation, r.allocation.thrusts));
        })
        .expect("completes");
        out
    };
    let (a, b, c) = (go(7), go(7), go(8));
    assert_eq!(a, b, "the same seed gives the same run");
    assert_ne!(a, c, "another seed gives other noise");
    // the initial 4.8 rad error saturates the thrusters at first
    assert!(
        a.iter()
            .take(50)
            .any(|(_, _, t)| (0..8).any(|i| t[i] <= lo[i] + 1e-9 || t[i] >= hi[i] - 1e-9))
    );
}

/// The frozen-time linearisation of `candidate`'s loop at the helix's desired state placed
/// `distance` metres from the origin: `(stiffest |λ|, slowest stable control rate)`.
fn origin_study(
    distance: f64,
    candidate: kirchhoff_dynamics::linearization::OriginCandidate,
) -> (f64, f64) {
    let run = Scenario::paper().build().unwrap();
    let d0 = run.helix.desired(0.0);
    let direction = d0.q.translation.normalize();
    kirchhoff_dynamics::linearization::origin_study(
        &run.tracker,
        &run.plant.ideal,
        &d0,
        &direction,
        distance,
        candidate,
    )
}

/// The continuous-time candidates of the origin study: the body-frame law's linearised loop is
/// the same at any distance from the origin (no re-anchoring, no sampling needed for it), while
/// a damping schedule `K^x_d / (1 + |x_d|²)` only slows the growth to linear.
#[test]
fn the_body_frame_law_does_not_stiffen_with_the_distance() {
    use kirchhoff_dynamics::linearization::OriginCandidate::{BodyFrame, DampingScheduled};
    let at = |distance: f64, body: bool| {
        origin_study(distance, if body { BodyFrame } else { DampingScheduled })
    };
    let (l0, r0) = at(0.0, true);
    for distance in [2.0, 100.0, 1000.0] {
        let (l, r) = at(distance, true);
        assert!(
            (l / l0 - 1.0).abs() < 1e-9,
            "|λ| {l} at {distance} m, {l0} at 0"
        );
        assert!(
            (r / r0 - 1.0).abs() < 1e-6,
            "rate {r} Hz at {distance} m, {r0} at 0"
        );
    }
    assert!(r0 < 40.0, "{r0} Hz");
    let (s100, _) = at(100.0, false);
    let (s1000, _) = at(1000.0, false);
    assert!(
        (s1000 / s100 / 10.0 - 1.0).abs() < 0.1,
        "scheduled: {s100} -> {s1000}: linear"
    );
}

/// The study of the README ("The inertial origin"): with a fixed origin the stiffest mode and the
/// slowest stable sampling rate grow like the square of the distance, and 100 Hz suffices only
/// within about a metre; re-anchored, both are those at the origin, at any distance.
#[test]
fn the_origin_study_of_the_readme() {
    use kirchhoff_dynamics::linearization::OriginCandidate::{Fixed, Reanchored};
    let (l0, r0) = origin_study(0.0, Reanchored);
    let (l1, r1) = origin_study(1.0, Fixed);
    let (l10, r10) = origin_study(10.0, Fixed);
    let (l100, r100) = origin_study(100.0, Fixed);
    assert!(
        (37.0..39.0).contains(&l0) && (35.0..38.0).contains(&r0),
        "{l0} {r0}"
    );
    assert!(
        r1 > 100.0 && origin_study(0.9, Fixed).1 < 100.0,
        "100 Hz is the limit near 1 m: {r1}"
    );
    for (l, r) in [(l10, r10), (l100, r100)] {
        assert!(l > l0 && r > r0);
    }
    assert!((l100 / l10 / 100.0 - 1.0).abs() < 0.1 && (r100 / r10 / 100.0 - 1.0).abs() < 0.1);
    let _ = l1;
}

/// `bluerov2-realistic` converges to the helix within the thrusters' limits and stays on it.
#[test]
fn realistic_scenario_converges_within_the_thrusters_limits() {
    use kirchhoff_sim::realistic::RealisticScenario;
    let run = RealisticScenario::bluerov2().build().unwrap();
    let (lo, hi) = run.thrusters.bounds();
    let mut worst_late = (0.0f64, 0.0f64);
    let mut saturated = 0;
    run.simulate(|s| {
        for i in 0..8 {
            assert!(s.control.thrusts[i] >= lo[i] - 1e-9 && s.control.thrusts[i] <= hi[i] + 1e-9);
        }
        saturated += usize::from(s.control.allocation.saturated);
        if s.base.t > 30.0 {
            let d = &s.base.desired.q;
            let e = (s.base.x.q.translation - d.translation).norm();
            let a = d
                .rotation
                .inverse()
                .compose(&s.base.x.q.rotation)
                .log()
                .0
                .norm();
            worst_late = (worst_late.0.max(e), worst_late.1.max(a));
        }
        false
    })
    .expect("completes");
    println!(
        "realistic: after 30 s at most {:.4} m and {:.4} rad off the helix; {saturated} recorded samples saturated",
        worst_late.0, worst_late.1
    );
    // noise of 2 mm and 1 mrad on the measurements
    assert!(worst_late.0 < 0.01 && worst_late.1 < 0.01, "{worst_late:?}");
    assert!(
        saturated > 0,
        "the 4.8 rad initial error saturates the thrusters"
    );
}

/// A thruster layout of one's own: validated once with typed errors (a zero or non-finite
/// entry, a layout that cannot heave), directions normalised, and a tilted layout flies.
#[test]
fn thruster_layouts_are_validated_and_flown() {
    use kirchhoff_dynamics::validation::ParameterError;
    use kirchhoff_sim::realistic::{RealisticScenario, ThrusterParams};
    let base = RealisticScenario::bluerov2();
    let with = |f: &dyn Fn(&mut ThrusterParams)| {
        let mut s = base;
        f(&mut s.thrusters);
        s
    };
    // directions of any non-zero length mean the same thruster
    let longer = with(&|t| t.layout[4].direction = [0.0, 0.0, -2.5]);
    assert_eq!(
        longer.thrusters.thrusters().unwrap(),
        base.thrusters.thrusters().unwrap()
    );
    let zero = with(&|t| t.layout[3].direction = [0.0; 3]);
    assert!(matches!(
        zero.build().unwrap_err(),
        ParameterError::OutOfRange {
            what: "thrusters.layout[3].direction",
            ..
        }
    ));
    let nan = with(&|t| t.layout[6].position[1] = f64::NAN);
    assert!(matches!(
        nan.build().unwrap_err(),
        ParameterError::NonFinite {
            what: "thrusters.layout[6].position",
            index: Some(1),
            ..
        }
    ));
    // every thruster horizontal: no heave force, no roll or pitch torque
    for method in [
        AllocationMethod::BoxLeastSquares,
        AllocationMethod::PseudoInverse,
    ] {
        let mut flat = with(&|t| {
            for p in &mut t.layout[4..] {
                p.direction = [1.0, 0.0, 0.0];
            }
        });
        flat.allocation.method = method;
        let e = flat.build().unwrap_err();
        assert!(
            matches!(e, ParameterError::ThrustersRankDeficient { .. }),
            "{method:?}: {e}"
        );
        assert!(
            e.to_string()
                .contains("cannot produce every wrench direction"),
            "{e}"
        );
    }
    // the vertical thrusters tilted 15° outward (a vehicle of one's own) still track the helix
    let (s, c) = (15f64.to_radians().sin(), 15f64.to_radians().cos());
    let mut tilted = with(&|t| {
        for p in &mut t.layout[4..] {
            p.direction = [0.0, s * p.position[1].signum(), -c];
        }
    });
    tilted.integrator.horizon = 40.0;
    let run = tilted.build().unwrap();
    let mut last = None;
    run.simulate(|x| {
        last = Some(x.base);
        false
    })
    .expect("completes");
    let l = last.unwrap();
    let e = (l.x.q.translation - l.desired.q.translation).norm();
    assert!(e < 0.01, "{e} m off the helix after 40 s");
}

/// The restoring study's rows (`docs/studies.md`): with Wu's weight and buoyancy every law and
/// either error converges on the realistic vehicle, and the costs are those of the table.
#[test]
fn every_restoring_law_flies_the_realistic_vehicle() {
    use kirchhoff_dynamics::body_frame::ErrorFrame;
    use kirchhoff_dynamics::restoring::RestoringLaw;
    use kirchhoff_sim::realistic::RealisticScenario;
    for frame in [ErrorFrame::Spatial, ErrorFrame::Body] {
        for law in [
            RestoringLaw::Ignore,
            RestoringLaw::Compensate,
            RestoringLaw::Credit,
        ] {
            let mut s = RealisticScenario::bluerov2();
            s.controller.frame = frame;
            s.controller.restoring = law;
            let c = s.build().unwrap().cost().unwrap();
            println!("{frame:?} {law:?}: {c:?}");
            assert!(
                c.rms_position_error < 3e-3 && c.max_attitude_error < 1e-2,
                "{c:?}"
            );
            assert!(c.peak_thrust < 40.2 && c.rms_thrust < 2.6, "{c:?}");
        }
    }
}

/// A sweep's restoring errors move the plant's centres and buoyancy, not the controller's
/// model.
#[test]
fn sweeps_vary_the_restoring_parameters_unknown_to_the_controller() {
    use kirchhoff_sim::sweep::SweepSpec;
    let spec = SweepSpec {
        samples: 4,
        horizon: 10.0,
        max_centre_error: 0.02,
        net_buoyancy_error: 5.0,
        realistic: true,
        ..SweepSpec::default()
    };
    spec.check().unwrap();
    let rows: Vec<_> = (0..4).map(|i| spec.sample(i)).collect();
    for r in &rows {
        let g = kirchhoff_lie::nalgebra::Vector3::from(r.centre_of_gravity_error).norm();
        assert!(
            g > 0.0 && g <= 0.02 && r.buoyancy_error.abs() <= 5.0,
            "{r:?}"
        );
        assert!(r.failure.is_none(), "{r:?}");
    }
    // the rows differ by their restoring errors: the plant changed
    assert_ne!(rows[0].final_position_error, rows[1].final_position_error);
    // without restoring errors the earlier variations are as before (drawn first)
    let plain = SweepSpec {
        max_centre_error: 0.0,
        net_buoyancy_error: 0.0,
        ..spec
    };
    assert_eq!(plain.variation(2).angle, spec.variation(2).angle);
}
