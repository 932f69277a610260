//! The region of attraction, certified and sampled: `c*` in runs and sweep rows, every certified
//! sample converging, Clopper–Pearson intervals, Haar sampling, the worst samples replayed
//! alone, and sweeps whose memory does not grow with the number of samples.

use super::cli::{Scratch, bin, run, stderr, stdout};
use kirchhoff_dynamics::certified::Hypotheses;
use kirchhoff_sim::stats::{clopper_pearson, haar_angle, incomplete_beta};
use kirchhoff_sim::sweep::{AttitudeDistribution, SampleScenario, SweepSpec, Tally};

/// Clopper–Pearson ends against SciPy's `beta.ppf` (an independent implementation), including
/// the one-sided ends at `k = 0` and `k = n` and a million samples.
#[test]
fn clopper_pearson_matches_an_independent_implementation() {
    #[allow(clippy::type_complexity)]
    let cases: [(usize, usize, f64, f64); 7] = [
        (0, 10, 0.0, 0.3084971078187607),
        (10, 10, 0.6915028921812392, 1.0),
        (7, 10, 0.3475471499400027, 0.9332604888222655),
        (995, 1000, 0.9883705294401879, 0.9983745804824372),
        (10000, 10000, 0.9996311800853812, 1.0),
        (3, 1_000_000, 6.186725501906401e-07, 8.767247788067677e-06),
        (500_000, 1_000_000, 0.49901951919531184, 0.5009804808046882),
    ];
    for (k, n, lo, hi) in cases {
        let (a, b) = clopper_pearson(k, n, 0.95);
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y.abs().max(1e-300) || x == y;
        assert!(
            close(a, lo) && close(b, hi),
            "{k}/{n}: [{a}, {b}], SciPy [{lo}, {hi}]"
        );
    }
    // I_x(a, b) + I_{1-x}(b, a) = 1 (to the prefactor's accuracy, `n ln n · ε`), I_x(1, 1) = x
    for (a, b, x, tol) in [
        (2.0, 3.0, 0.3, 1e-14),
        (50.0, 0.5, 0.99, 1e-13),
        (1e5, 1e5, 0.5, 1e-9),
    ] {
        let s = incomplete_beta(a, b, x) + incomplete_beta(b, a, 1.0 - x);
        assert!((s - 1.0).abs() < tol, "{a} {b} {x}: {s}");
    }
    assert!((incomplete_beta(1.0, 1.0, 0.37) - 0.37).abs() < 1e-15);
}

/// The Haar option draws angles with the distribution `(θ - sin θ)/π` (restricted to
/// `max_angle`): the empirical distribution of 20,000 draws is within the Kolmogorov–Smirnov
/// 99.9 % band (1.95/√n) of it everywhere, and the uniform-angle option's is not.
#[test]
fn haar_sampling_has_the_haar_angle_distribution() {
    let cdf = |t: f64, top: f64| (t - t.sin()) / (top - top.sin());
    for top in [std::f64::consts::PI, 1.0] {
        let spec = SweepSpec {
            samples: 20_000,
            max_angle: top,
            attitude_distribution: AttitudeDistribution::Haar,
            ..SweepSpec::default()
        };
        let ks = |spec: &SweepSpec| {
            let mut a: Vec<f64> = (0..spec.samples).map(|i| spec.variation(i).angle).collect();
            a.sort_by(f64::total_cmp);
            let n = a.len() as f64;
            a.iter()
                .enumerate()
                .map(|(i, t)| (cdf(*t, top) - (i as f64 + 0.5) / n).abs())
                .fold(0.0, f64::max)
        };
        let band = 1.95 / (spec.samples as f64).sqrt();
        let d = ks(&spec);
        assert!(d < band, "Haar, max {top}: KS distance {d} above {band}");
        let uniform = SweepSpec {
            attitude_distribution: AttitudeDistribution::UniformAngle,
            ..spec
        };
        assert!(ks(&uniform) > band, "the uniform angle passes as Haar");
        assert!(spec.variation(7).angle <= top);
    }
    // the inversion: small and large quantiles, continuous across the series' switch at 0.5
    assert!(haar_angle(0.0, 3.0) == 0.0 && (haar_angle(1.0, 3.0) - 3.0).abs() < 1e-12);
    // θ = 0.5 at u = (0.5 - sin 0.5)/π
    let pi = std::f64::consts::PI;
    let u = (0.5 - 0.5f64.sin()) / pi;
    let (below, above) = (
        haar_angle(u * (1.0 - 1e-6), pi),
        haar_angle(u * (1.0 + 1e-6), pi),
    );
    assert!(
        below < 0.5 && above > 0.5 && (above - below) < 1e-6,
        "{below} {above}"
    );
    let tiny = haar_angle(1e-12, std::f64::consts::PI);
    // θ³/6 ≈ u π for small θ
    let want = (6.0 * 1e-12 * std::f64::consts::PI).cbrt();
    assert!((tiny / want - 1.0).abs() < 1e-6, "{tiny} vs {want}");
}

/// On the ideal model every sample the theorem certifies (`L(0) < c*`, its hypotheses holding)
/// converges: 160 samples on the level helix (a bounded lever arm) with attitude errors by the
/// Haar measure, position errors up to 2 m and momenta, the gains scaled by up to 50 % (so `c*`
/// varies). On the paper's climbing helix the same samples are inside `{L < c*}` but not
/// certified.
#[test]
fn every_certified_sample_converges_on_the_ideal_model() {
    let mut spec = SweepSpec {
        samples: 160,
        seed: 11,
        attitude_distribution: AttitudeDistribution::Haar,
        max_position: 2.0,
        max_momentum: 2.0,
        gain_error: 0.5,
        ..SweepSpec::default()
    };
    let climbing = spec;
    spec.base.ideal.helix.climb_rate = 0.0;
    spec.check().unwrap();
    let mut tally = Tally::new(&spec);
    for i in 0..spec.samples {
        let r = spec.sample(i);
        assert_eq!(r.hypotheses, Some(Hypotheses::Hold));
        match climbing.scenario_of(&climbing.variation(i)).unwrap() {
            SampleScenario::Ideal(sc) => {
                assert_eq!(sc.hypotheses(), Hypotheses::UnboundedLeverArm)
            }
            SampleScenario::Realistic(_) => unreachable!("an ideal sweep"),
        }
        assert!(r.certified_level > 0.0 && r.initial_lyapunov > 0.0, "{r:?}");
        if r.certified() {
            assert!(r.converged, "certified sample {i} did not converge: {r:?}");
        }
        tally.push(&r);
    }
    let report = tally.report();
    println!(
        "{} of {} certified, {} converged; the certificate covers {:?} of the converged",
        report.certified, report.rows, report.converged, report.coverage
    );
    // the certificate is neither empty nor everything here: it covers part of the basin
    assert!(
        report.certified > 10 && report.certified < report.rows,
        "{report:?}"
    );
    assert_eq!(report.certified, report.certified_converged);
    let (lo, hi) = report.coverage_interval;
    assert!(lo <= report.coverage.unwrap() && report.coverage.unwrap() <= hi);
    assert_eq!(
        report.angle_bins.iter().map(|b| b.samples).sum::<usize>(),
        160
    );
}

/// A sample replayed alone is the sweep's sample: its scenario simulated gives the row's final
/// errors bit for bit, on the ideal model and the realistic vehicle (its own noise seed).
#[test]
fn a_replayed_sample_is_the_sweeps_sample() {
    for realistic in [false, true] {
        let spec = SweepSpec {
            samples: 5,
            horizon: 8.0,
            inertia_error: 0.2,
            gain_error: 0.3,
            max_position: 1.0,
            realistic,
            ..SweepSpec::default()
        };
        let row = spec.sample(3);
        let (pos, att) = match spec.scenario_of(&spec.variation(3)).unwrap() {
            SampleScenario::Ideal(s) => {
                let last = *s.build().unwrap().samples().unwrap().last().unwrap();
                errors(&last)
            }
            SampleScenario::Realistic(r) => {
                let mut last = None;
                r.build()
                    .unwrap()
                    .simulate(|s| {
                        last = Some(s.base);
                        false
                    })
                    .unwrap();
                errors(&last.unwrap())
            }
        };
        assert_eq!(
            (pos, att),
            (row.final_position_error, row.final_attitude_error)
        );
    }
}

fn errors(s: &kirchhoff_sim::scenario::SE3Sample) -> (f64, f64) {
    use kirchhoff_lie::LieGroup;
    let d = &s.desired.q;
    (
        (s.x.q.translation - d.translation).norm(),
        d.rotation.inverse().compose(&s.x.q.rotation).log().0.norm(),
    )
}

/// The command: a run's summary and manifest state `c*` and whether the run starts inside the
/// certified set; a sweep's summary, rows and manifest give the intervals, the certified
/// fraction, the bins and the worst samples, and `--replay` writes one sample's trajectory.
#[test]
fn runs_and_sweeps_report_the_certificate_and_the_intervals() {
    let dir = Scratch::new("certified");
    let o = run(bin()
        .args(["--horizon", "2", "--no-plots", "--out"])
        .arg(dir.join("run")));
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("certified set         L(0) = "), "{text}");
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("run/manifest.json")).unwrap())
            .unwrap();
    // the paper's K^R_p = 400 I: c* = 800
    assert_eq!(m["certificate"]["level"], 800.0);
    let sweep = dir.join("sweep");
    let o = run(bin()
        .args(["sweep", "--samples", "24", "--horizon", "10", "--out"])
        .arg(&sweep));
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for want in [
        "converged             ",
        "95 % Clopper–Pearson",
        "certified             ",
        "converged by angle    ",
        "slowest               ",
        "largest peak wrench   ",
        "peak memory           ",
    ] {
        assert!(text.contains(want), "summary lacks {want:?}: {text}");
    }
    let csv = std::fs::read_to_string(sweep.join("sweep.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = header.iter().position(|h| *h == "certified").unwrap();
    let certified = csv
        .lines()
        .skip(1)
        .filter(|l| l.split(',').nth(col) == Some("yes"))
        .count();
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(sweep.join("manifest.json")).unwrap())
            .unwrap();
    let st = &m["statistics"];
    assert_eq!(st["certified"], certified);
    assert_eq!(st["angle_bins"].as_array().unwrap().len(), 12);
    let slowest = st["slowest"][0][0].as_u64().unwrap();
    // the slowest sample alone, its full trajectory
    let o = run(bin()
        .args(["sweep", "--samples", "24", "--horizon", "10", "--no-plots"])
        .args(["--replay", &slowest.to_string(), "--out"])
        .arg(dir.join("replay")));
    assert!(o.status.success(), "{}", stderr(&o));
    let rows = std::fs::read_to_string(dir.join("replay/trajectory.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows, 1 + 1001, "a sample every 10 ms for 10 s");
    let o = run(bin().args(["sweep", "--samples", "24", "--replay", "24"]));
    assert_eq!(
        o.status.code(),
        Some(2),
        "an index past the sweep is refused"
    );
}

/// Memory flat in the number of samples: a million short samples take the peak resident memory
/// of ten thousand (rows are written as their block finishes; the tally keeps counts and a few
/// indices); and `--progress` prints the rate and the estimated time left when stderr is not a
/// terminal. (About a minute in the test profile; 21 s in release, `docs/performance.md`.)
#[test]
fn a_sweep_keeps_its_memory_flat_and_shows_its_progress() {
    let dir = Scratch::new("flat");
    let peak = |samples: usize| {
        let o = run(bin()
            .args([
                "sweep",
                "--samples",
                &samples.to_string(),
                "--horizon",
                "0.002",
            ])
            .args(["--progress", "--no-plots", "--out"])
            .arg(dir.join(&samples.to_string())));
        assert!(o.status.success(), "{}", stderr(&o));
        let err = stderr(&o);
        assert!(
            err.contains(&format!("sweep: {samples}/{samples} samples (100.0 %)"))
                && err.contains("samples/s")
                && err.contains("left"),
            "{err}"
        );
        let text = stdout(&o);
        let line = text
            .lines()
            .find(|l| l.contains("peak memory"))
            .unwrap_or_else(|| panic!("{text}"));
        line.split_whitespace()
            .nth(2)
            .unwrap()
            .parse::<f64>()
            .unwrap()
    };
    let (small, large) = (peak(10_000), peak(1_000_000));
    println!("peak memory: {small} MiB at 10,000 samples, {large} MiB at 1,000,000");
    let rows = std::fs::read_to_string(dir.join("1000000/manifest.json")).unwrap();
    assert!(rows.contains("\"rows\": 1000000"), "{rows}");
    assert!(large <= small + 2.0, "{small} MiB -> {large} MiB");
}
