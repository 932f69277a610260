//! The erratum "The lever arm and convergence" (`docs/errata.md`): a state inside the paper's
//! certified set `{L < c*}` that does not converge under the paper's law on a climbing helix,
//! and converges under the body-frame law; and the certificate printed only where its hypotheses
//! hold.

use super::cli::{Scratch, bin, run, stderr, stdout};
use kirchhoff_dynamics::body_frame::ErrorFrame;
use kirchhoff_dynamics::certified::Hypotheses;
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_lie::nalgebra::Vector3;
use kirchhoff_lie::{LieGroup, SE3, SO3, Twist};
use kirchhoff_sim::config::{self, AnyScenario};
use kirchhoff_sim::scenario::{IntegratorParams, Scenario};
use std::path::Path;

const FILE: &str = "scenarios/lever-arm-counterexample.toml";

fn counterexample() -> Scenario {
    config::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(FILE)).unwrap()
}

/// `L` at the horizon.
fn final_lyapunov(s: &Scenario) -> f64 {
    let mut last = f64::NAN;
    s.build()
        .unwrap()
        .simulate(|x| last = x.lyapunov)
        .unwrap_or_else(|e| panic!("{e}"));
    last
}

/// The file's perturbation is the state: `Q = (exp(0.3 e₂), 0) Q_d(0)` and `P = P_d`,
/// with `L(0) = 400 (1 - cos 0.3)`, inside `{L < c* = 800}`.
#[test]
fn the_counterexample_file_is_the_left_translated_state() {
    let s = counterexample();
    let run = s.build().unwrap();
    let d = run.helix.desired(0.0);
    let left = SE3::new(
        SO3::exp(&Twist(Vector3::new(0.0, 0.3, 0.0))),
        Vector3::zeros(),
    );
    let want = left.compose(&d.q);
    let got = run.x0.q;
    assert!(
        (got.rotation.matrix() - want.rotation.matrix()).norm() < 1e-15
            && (got.translation - want.translation).norm() < 1e-13,
        "{got:?} vs {want:?}"
    );
    assert!(
        (run.x0.p - d.p).0.norm() < 1e-14,
        "{:?} vs {:?}",
        run.x0.p,
        d.p
    );
    let l0 = run
        .tracker
        .lyapunov(&run.tracker.control(&run.x0, &d).error);
    let exact = 400.0 * 2.0 * (0.15f64).sin().powi(2); // 400 (1 - cos 0.3), without cancelling
    assert!((l0 / exact - 1.0).abs() < 1e-12, "{l0} vs {exact}");
    assert_eq!(s.hypotheses(), Hypotheses::UnboundedLeverArm);
}

/// The stall, against the body-frame law's convergence from the same state, at a fixed time.
///
/// At `T = 20 s` the paper's law keeps more than 80 % of `L(0)`; the bound is the smaller of two
/// independent integrations (RKMK 5(4) at `rtol = 1e-9` and RKMK4 at a fixed 10 µs, below the
/// explicit stability limit `2.8 J/(K^x_d |x_d|²) ≈ 25 µs` at `|x_d| = 28 m`) less twice their
/// difference. The mechanism (`docs/errata.md`): the rotation about the inertial origin is an
/// oscillator of inertia `≈ m |x_d|²` damped by `K^R_d` alone, so its decay rate
/// `≈ K^R_d/(2 m |x_d|²)` falls like `1/t²` on the climb and integrates to a finite total;
/// `L` tends to about 13 (about 73 % of `L(0)`), measured to 3000 s by the example
/// `lever_arm_counterexample`. The body-frame law from the same state reduces its `L_B` by more
/// than eight orders of magnitude in the same time.
#[test]
fn the_paper_law_stalls_where_the_body_frame_law_converges() {
    let mut s = counterexample();
    let l0 = 400.0 * 2.0 * (0.15f64).sin().powi(2);
    let horizon = 20.0;
    let mut adaptive = s;
    adaptive.integrator.horizon = horizon;
    adaptive.integrator.rtol = 1e-9;
    adaptive.integrator.atol = 1e-11;
    let l45 = final_lyapunov(&adaptive);
    s.integrator = IntegratorParams::rkmk4(1e-5, horizon, 100_000);
    let l4 = final_lyapunov(&s);
    let bound = l45.min(l4) - 2.0 * (l45 - l4).abs();
    println!("L(0) = {l0}, L(20 s): RKMK 5(4) {l45}, RKMK4 {l4}; bound {bound}");
    assert!(
        (l45 - l4).abs() < 1e-8 * l0,
        "the integrations disagree: {l45} and {l4}"
    );
    assert!(
        bound > 0.8 * l0,
        "L(20 s) >= {bound} is not above 0.8 L(0) = {}",
        0.8 * l0
    );

    let mut body = adaptive;
    body.controller.frame = ErrorFrame::Body;
    assert_eq!(body.hypotheses(), Hypotheses::Hold);
    let run = body.build().unwrap();
    let d = run.helix.desired(0.0);
    let lb0 = kirchhoff_dynamics::body_frame::BodyFrameTracker::new(
        run.tracker.inertia,
        run.tracker.gains,
    );
    let lb0 = lb0.lyapunov(&lb0.error(&run.x0, &d));
    assert!(
        lb0 < 800.0,
        "the body-frame certificate holds from this state too: {lb0}"
    );
    let lb = final_lyapunov(&body);
    println!("L_B: {lb0} -> {lb}");
    assert!(lb < 1e-8 * lb0, "L_B {lb0} -> {lb}");
}

/// The summary prints "certifies convergence" exactly where the hypotheses hold: the named
/// scenarios, their level and body-frame variants, and the counterexample.
#[test]
fn a_certificate_is_printed_only_where_its_hypotheses_hold() {
    let dir = Scratch::new("hypotheses");
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(FILE);
    let file = file.to_str().unwrap();
    let certifies = "the theorem certifies convergence";
    #[allow(clippy::type_complexity)]
    let cases: [(&[&str], Option<Hypotheses>); 7] = [
        // the paper's helix climbs: invariance only
        (&[], Some(Hypotheses::UnboundedLeverArm)),
        (&["--set", "helix.climb_rate=0"], Some(Hypotheses::Hold)),
        (
            &["--set", "controller.frame=\"body\""],
            Some(Hypotheses::Hold),
        ),
        (
            &["--scenario", "cybership2-figure-eight"],
            Some(Hypotheses::Hold),
        ),
        (
            &["--scenario", "bluerov2-realistic"],
            Some(Hypotheses::OutsideTheorem),
        ),
        (&["--wu-damping"], Some(Hypotheses::OutsideTheorem)),
        (&["--config", file], Some(Hypotheses::UnboundedLeverArm)),
    ];
    for (i, (flags, want)) in cases.iter().enumerate() {
        let out = dir.join(&format!("r{i}"));
        let mut args: Vec<&str> = vec!["--horizon", "0.5", "--no-plots", "--out"];
        args.push(out.to_str().unwrap());
        args.extend_from_slice(flags);
        let o = run(bin().args(&args));
        assert!(o.status.success(), "{flags:?}: {}", stderr(&o));
        let text = stdout(&o);
        let manifest: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("manifest.json")).unwrap())
                .unwrap();
        let c = &manifest["certificate"];
        let inside = c["initial"].as_f64().unwrap() < c["level"].as_f64().unwrap();
        let status = Hypotheses::from_name(c["hypotheses"].as_str().unwrap());
        assert_eq!(status, *want, "{flags:?}: {c}");
        assert_eq!(
            text.contains(certifies),
            inside && status == Some(Hypotheses::Hold),
            "{flags:?}:\n{text}"
        );
        if status == Some(Hypotheses::UnboundedLeverArm) && inside {
            assert!(
                text.contains("convergence NOT certified") && text.contains("docs/errata.md"),
                "{text}"
            );
        }
    }
    // the scenarios the library names agree with the command
    for (name, want) in [
        ("bluerov2-helix", Hypotheses::UnboundedLeverArm),
        ("cybership2-figure-eight", Hypotheses::Hold),
    ] {
        let h = match config::scenario_of(name, config::default_table(name).unwrap()).unwrap() {
            AnyScenario::Helix(s) => s.hypotheses(),
            AnyScenario::Planar(s) => s.hypotheses(),
            AnyScenario::Realistic(_) => Hypotheses::OutsideTheorem,
        };
        assert_eq!(h, want, "{name}");
    }
}

/// A sweep whose horizon is too short to converge in says so: the warning (on stderr and in the
/// summary), and the samples counted as not converged within the horizon, apart from failures.
#[test]
fn a_horizon_too_short_is_said() {
    let dir = Scratch::new("short-horizon");
    let out = dir.join("s");
    let o = run(bin()
        .args([
            "sweep",
            "--samples",
            "4",
            "--horizon",
            "0.5",
            "--no-plots",
            "--out",
        ])
        .arg(&out));
    assert!(o.status.success(), "{}", stderr(&o));
    let (text, err) = (stdout(&o), stderr(&o));
    assert!(
        err.starts_with("warning: the 0.5 s horizon is shorter than"),
        "{err}"
    );
    assert!(
        text.contains("  warning               the 0.5 s horizon is shorter than"),
        "{text}"
    );
    assert!(
        text.contains("  within the horizon    4 not converged within the 0.5 s horizon"),
        "{text}"
    );
    assert!(
        text.contains("  hypotheses            hold for 0 of 4 samples; 4 fly the paper's law on a helix whose lever arm |x_d| grows without bound"),
        "{text}"
    );
    assert!(text.contains("  certified             0 of 4"), "{text}");
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    for line in csv.lines().skip(1) {
        let r = kirchhoff_sim::sweep::SweepRow::parse(line).unwrap();
        assert!(r.unconverged_within_horizon(), "{r:?}");
        assert_eq!(r.hypotheses, Some(Hypotheses::UnboundedLeverArm));
    }
    // the paper's 30 s needs no warning
    let o = run(bin()
        .args(["sweep", "--samples", "2", "--no-plots", "--out"])
        .arg(dir.join("t")));
    assert!(
        o.status.success() && stderr(&o).is_empty(),
        "{}",
        stderr(&o)
    );
}
