//! Failure behaviour of the library: every checked constructor fed random, extreme and
//! non-finite values, the scenario parser fed random bytes and random documents, and the
//! drivers fed states and steps that cannot be integrated. Nothing panics; an `Ok` is a valid
//! value; a failed run says when.

use kirchhoff_dynamics::closed_loop::{
    AdaptiveSettings, Divergence, IntegrationError, StepSettings,
};
use kirchhoff_dynamics::gains::{SE3Gains, SO3Gains};
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::validation::ParameterError;
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6};
use kirchhoff_sim::config::{Format, parse};
use kirchhoff_sim::scenario::Scenario;
use proptest::prelude::*;

/// Values of every magnitude, either sign, zero and the non-finite ones.
fn extreme() -> BoxedStrategy<f64> {
    prop_oneof![
        4 => (-320.0..308.0f64, any::<bool>()).prop_map(|(e, neg)| {
            let v = 10f64.powf(e);
            if neg { -v } else { v }
        }),
        4 => -100.0..100.0f64,
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(f64::MAX),
        1 => Just(f64::MIN_POSITIVE),
    ]
    .boxed()
}

/// A symmetric matrix of extreme entries, or a scaled multiple of the identity.
fn matrix3() -> BoxedStrategy<Matrix3<f64>> {
    prop_oneof![
        proptest::array::uniform9(extreme()).prop_map(|a| {
            let m = Matrix3::from_row_slice(&a);
            (m + m.transpose()) * 0.5
        }),
        (extreme(), proptest::array::uniform3(0.1..10.0f64))
            .prop_map(|(s, d)| Matrix3::from_diagonal(&d.into()) * s),
    ]
    .boxed()
}

fn is_valid_inertia(i: &Inertia<f64, 6>) -> bool {
    let (m, inv) = (i.matrix(), i.inverse());
    m.iter().chain(inv.iter()).all(|x| x.is_finite())
        && (inv * m - Matrix6::identity()).abs().max() <= 1e-8
}

#[test]
fn inertia_at_extreme_scales() {
    let m = *kirchhoff_dynamics::vehicle::bluerov2::inertia().matrix();
    // representable inverses are accepted at any scale where the inverse is accurate
    for s in [1e-150, 1e-20, 1.0, 1e20, 1e150] {
        let i = Inertia::new(m * s).unwrap_or_else(|e| panic!("scale {s:e}: {e}"));
        assert!(is_valid_inertia(&i), "scale {s:e}");
    }
    // no inverse that overflows or underflows
    let e = Inertia::new(Matrix6::identity() * 1e-310).unwrap_err();
    assert!(
        matches!(e, ParameterError::InertiaNotInvertible { .. }),
        "{e:?}"
    );
    for s in [1e308, 1e-308] {
        if let Ok(i) = Inertia::new(Matrix6::identity() * s) {
            assert!(is_valid_inertia(&i), "scale {s:e}: {:?}", i.inverse());
        }
    }
    // ill-conditioned is not indefinite, and says so
    let mut ill = Matrix6::identity();
    ill[(0, 0)] = 1e-13;
    let e = Inertia::new(ill).unwrap_err();
    assert!(
        matches!(e, ParameterError::InertiaIllConditioned { .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("ill-conditioned"), "{e}");
}

#[test]
fn gains_are_judged_relative_to_their_scale() {
    let i = Matrix3::identity();
    for s in [1e-13, 1e-100, 1.0, 1e100] {
        SE3Gains::new(i * s, i * s, i * s, i * s).unwrap_or_else(|e| panic!("{s:e}: {e}"));
    }
    let e = SE3Gains::new(i, i * 0.0, i, i).unwrap_err();
    assert!(e.to_string().contains("positive definite"), "{e}");
    let e = SE3Gains::new(i, Matrix3::from_diagonal(&[1.0, 1.0, 1e-13].into()), i, i).unwrap_err();
    assert!(e.to_string().contains("ill-conditioned"), "{e}");
    let e = SO3Gains::new(Matrix3::from_diagonal(&[-1.0, 1.0, 3.0].into()), i).unwrap_err();
    assert!(e.to_string().contains("-1.0000e0 and 1.0000e0"), "{e}");
}

/// The fixed-step driver fails, with the time, instead of returning NaN samples.
#[test]
fn fixed_step_driver_fails_on_non_finite_states() {
    let mut s = Scenario::paper();
    s.integrator.horizon = 0.1;
    let mut run = s.build().unwrap();
    let mut recorded = 0;
    run.x0.p = kirchhoff_lie::Momentum::from_fn(|k| if k == 2 { f64::NAN } else { 0.0 });
    let e = run.simulate(|_| recorded += 1).unwrap_err();
    assert_eq!(e, IntegrationError::NonFinite { t: 0.0 });
    assert_eq!(recorded, 0);
    // a step far beyond the stability limit: the momentum overflows within a few steps
    s.integrator.step = 1.0;
    s.integrator.horizon = 100.0;
    s.integrator.output_every = 1;
    let run = s.build().unwrap();
    let mut samples = Vec::new();
    let e = run.simulate(|x| samples.push(*x)).unwrap_err();
    assert!(
        matches!(
            e,
            IntegrationError::Diverged { .. } | IntegrationError::NonFinite { .. }
        ),
        "{e:?}"
    );
    assert!(e.time() < 100.0, "{e}");
    assert!(samples.iter().all(|x| x.lyapunov.is_finite()));
    // and samples() says so too
    assert!(run.samples().is_err());
}

/// The paper's helix whose desired sample is replaced from `after` on: a feed-forward that is
/// NaN (the reference is not finite) or a desired momentum so large that the wrench overflows
/// (the reference finite).
struct Spoiled {
    helix: kirchhoff_dynamics::trajectory::HelixTrajectory,
    after: f64,
    nan_feed_forward: bool,
}

impl kirchhoff_dynamics::trajectory::Trajectory<kirchhoff_lie::SE3<f64>, 6> for Spoiled {
    fn desired(
        &self,
        t: f64,
    ) -> kirchhoff_dynamics::tracking_error::Desired<kirchhoff_lie::SE3<f64>, 6> {
        let mut d = self.helix.desired(t);
        if t > self.after {
            if self.nan_feed_forward {
                d.w.0[4] = f64::NAN;
            } else {
                d.p.0[3] = 1e300;
            }
        }
        d
    }
}

/// A run stops before it records a sample whose wrench, `L_E` or reference is not finite, and
/// says which: no recorded sample has a NaN (a summary of its peaks would skip one).
#[test]
fn no_sample_with_a_non_finite_value_is_recorded() {
    use kirchhoff_dynamics::closed_loop::{ClosedLoop, simulate};
    let mut s = Scenario::paper();
    s.integrator.horizon = 0.5;
    s.integrator.output_every = 1;
    let run = s.build().unwrap();
    for nan_feed_forward in [true, false] {
        let trajectory = Spoiled {
            helix: run.helix,
            after: 0.05,
            nan_feed_forward,
        };
        let cl = ClosedLoop::new(&run.plant, &run.tracker, &trajectory);
        let mut samples = Vec::new();
        let e = simulate(&cl, run.x0, &run.settings, |x| samples.push(*x)).unwrap_err();
        if nan_feed_forward {
            assert!(
                matches!(e, IntegrationError::ReferenceNonFinite { .. }),
                "{e:?}"
            );
            assert!(e.to_string().contains("desired trajectory"), "{e}");
        } else {
            assert!(matches!(e, IntegrationError::NonFinite { .. }), "{e:?}");
        }
        assert!(e.time() > 0.05 && e.time() < 0.06, "{e}");
        assert!(!samples.is_empty());
        for x in &samples {
            assert!(x.wrench.0.iter().all(|w| w.is_finite()), "t = {}", x.t);
            assert!(x.lyapunov.is_finite() && x.dissipation.is_finite());
        }
    }
}

/// The divergence bound is stated and checked at every recorded sample.
#[test]
fn divergence_bound_is_the_stated_one() {
    let d = Divergence::default();
    assert_eq!(d.bound(443.0), 443e3);
    assert_eq!(d.bound(1e-9), 1e3);
    assert!(Divergence::new(1.0, 1.0).is_err());
    assert!(Divergence::new(10.0, 0.0).is_err());
    assert!(Divergence::new(f64::NAN, 1.0).is_err());
    // a bound just above L(0) stops the run at its first sample beyond it
    let mut s = Scenario::paper();
    s.integrator.horizon = 1.0;
    s.model_terms.disturbance_force = kirchhoff_lie::nalgebra::Vector3::new(500.0, 0.0, 0.0);
    s.integrator.divergence_growth = 1.01;
    let run = s.build().unwrap();
    let mut last = 0.0;
    match run.simulate(|x| last = x.lyapunov) {
        Err(IntegrationError::Diverged { t, lyapunov, bound }) => {
            assert!(lyapunov > bound && last == lyapunov && t > 0.0 && t < 1.0);
        }
        other => panic!("{other:?}"),
    }
}

/// Settings that would hang or overflow are refused.
#[test]
fn settings_that_cannot_run_are_refused() {
    assert!(StepSettings::new(1e-308, 1.0, 1).is_err());
    assert!(StepSettings::new(1e-3, f64::INFINITY, 1).is_err());
    assert!(StepSettings::new(1e-3, 1.0, 0).is_err());
    let a = AdaptiveSettings::new(1e-6, 1e-9, 1.0, 0.1).unwrap();
    assert!(a.with_steps(0.0, 0.0).is_err());
    assert!(a.with_steps(1e-3, 1e-300).is_err());
    assert!(AdaptiveSettings::new(1e-6, 1e-9, 1.0, 1e-300).is_err());
    // an output interval beyond the horizon gives the samples at 0 and the horizon
    let a = AdaptiveSettings::new(1e-6, 1e-9, 0.5, 2.0).unwrap();
    assert_eq!(a.samples(), 2);
}

/// A TOML number of any magnitude, or `nan`/`inf`.
fn number() -> impl Strategy<Value = String> {
    extreme().prop_map(|v| {
        if v.is_nan() {
            "nan".to_string()
        } else if v.is_infinite() {
            if v > 0.0 { "inf".into() } else { "-inf".into() }
        } else {
            format!("{v:e}")
        }
    })
}

/// The scenario's fields: table, key and the shape of the value.
const FIELDS: &[(&str, &str, Shape)] = &[
    ("vehicle", "j", Shape::Matrix),
    ("vehicle", "d", Shape::Matrix),
    ("vehicle", "m", Shape::Matrix),
    ("gains", "k_rp", Shape::Matrix),
    ("gains", "k_rd", Shape::Matrix),
    ("gains", "k_xp", Shape::Matrix),
    ("gains", "k_xd", Shape::Matrix),
    ("helix", "radius", Shape::Number),
    ("helix", "rate", Shape::Number),
    ("helix", "climb_rate", Shape::Number),
    ("helix", "heading_offset", Shape::Number),
    ("perturbation", "position", Shape::Vector(3)),
    ("perturbation", "rotation", Shape::Vector(3)),
    ("perturbation", "momentum", Shape::Vector(6)),
    ("integrator", "method", Shape::Method),
    ("integrator", "step", Shape::Number),
    ("integrator", "horizon", Shape::Number),
    ("integrator", "output_every", Shape::Count),
    ("integrator", "rtol", Shape::Number),
    ("integrator", "atol", Shape::Number),
    ("integrator", "divergence_growth", Shape::Number),
    ("integrator", "divergence_floor", Shape::Number),
    ("model_terms", "linear_damping", Shape::Vector(6)),
    ("model_terms", "quadratic_damping", Shape::Vector(6)),
    ("model_terms", "current", Shape::Vector(3)),
    ("model_terms", "disturbance_force", Shape::Vector(3)),
    ("model_terms", "disturbance_torque", Shape::Vector(3)),
    ("other", "nonsense", Shape::Number),
];

#[derive(Clone, Copy, Debug)]
enum Shape {
    Number,
    Count,
    Method,
    Vector(usize),
    Matrix,
}

/// A value of the given shape, or (one time in eight) of another one.
fn value(shape: Shape) -> BoxedStrategy<String> {
    let right = match shape {
        Shape::Number => number().boxed(),
        Shape::Count => prop_oneof![
            (0u64..100_000).prop_map(|n| n.to_string()),
            Just("-3".into())
        ]
        .boxed(),
        Shape::Method => prop_oneof![
            Just("\"rkmk4\"".to_string()),
            Just("\"rkmk45\"".to_string()),
            Just("\"rk4\"".to_string()),
        ]
        .boxed(),
        Shape::Vector(n) => proptest::collection::vec(number(), n..=n)
            .prop_map(|v| format!("[{}]", v.join(", ")))
            .boxed(),
        Shape::Matrix => proptest::collection::vec(proptest::collection::vec(number(), 3), 3)
            .prop_map(|m| {
                let rows: Vec<String> = m.iter().map(|r| format!("[{}]", r.join(", "))).collect();
                format!("[{}]", rows.join(", "))
            })
            .boxed(),
    };
    let wrong = prop_oneof![
        number(),
        Just("true".to_string()),
        proptest::collection::vec(number(), 0..8).prop_map(|v| format!("[{}]", v.join(", "))),
    ];
    prop_oneof![7 => right, 1 => wrong].boxed()
}

/// A scenario document: random fields of the scenario (each at most once) with values mostly of
/// the right shape, now and then of a wrong one or an unknown table.
fn toml_document() -> impl Strategy<Value = String> {
    proptest::collection::btree_set(0..FIELDS.len(), 0..10)
        .prop_flat_map(|picked| {
            picked
                .into_iter()
                .map(|i| (Just(i), value(FIELDS[i].2)))
                .collect::<Vec<_>>()
        })
        .prop_map(|entries| {
            let mut doc = String::new();
            let mut table = "";
            for (i, v) in entries {
                let (t, k, _) = FIELDS[i];
                if t != table {
                    doc.push_str(&format!("[{t}]\n"));
                    table = t;
                }
                doc.push_str(&format!("{k} = {v}\n"));
            }
            doc
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(
        std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(256)
    ))]

    /// Random bytes: a typed error or a scenario, never a panic.
    #[test]
    fn parser_survives_random_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        for format in [Format::Toml, Format::Json] {
            if let Ok(s) = parse(&text, format) {
                let _ = s.build();
            }
        }
    }

    /// The same random documents as JSON manifests: a typed error or a scenario.
    #[test]
    fn parser_survives_random_json_manifests(doc in toml_document(), status in 0..3usize) {
        let Ok(value) = toml::from_str::<serde_json::Value>(&doc) else {
            return Ok(());
        };
        let status = [
            serde_json::json!("complete"),
            serde_json::json!({"incomplete": {"t": 1.0, "reason": "x"}}),
            serde_json::json!(17),
        ][status]
            .clone();
        let manifest = serde_json::json!({
            "generator": "kirchhoff test",
            "status": status,
            "scenario": value,
            "files": [],
        });
        match parse(&manifest.to_string(), Format::Json) {
            Err(e) => prop_assert!(e.to_string().len() < 600, "{e}"),
            Ok(s) => {
                let _ = s.build();
            }
        }
    }

    /// Random documents: parsed or refused with a short message; a parsed one builds or is
    /// refused with a typed error, and what builds is a valid run.
    #[test]
    fn parser_and_build_survive_random_documents(doc in toml_document()) {
        match parse(&doc, Format::Toml) {
            Err(e) => prop_assert!(e.to_string().len() < 600, "{e}"),
            Ok(s) => match s.build() {
                Err(e) => prop_assert!(!e.to_string().is_empty()),
                Ok(run) => {
                    prop_assert!(run.settings.steps() >= 1);
                    prop_assert!(is_valid_inertia(&run.tracker.inertia));
                    // the same scenario round-trips through JSON as a manifest
                    let m = kirchhoff_sim::config::Manifest::new(
                        &kirchhoff_sim::config::AnyScenario::Helix(s),
                        Default::default(),
                        vec![],
                    );
                    let json = serde_json::to_string(&m).unwrap();
                    prop_assert_eq!(parse(&json, Format::Json).unwrap(), s);
                }
            },
        }
    }

    /// Inertias and gains: no panic, and `Ok` only with a valid value.
    #[test]
    fn inertia_and_gain_constructors_return_valid_values_or_errors(
        j in matrix3(), d in matrix3(), m in matrix3(),
        k in proptest::collection::vec(matrix3(), 4),
    ) {
        if let Ok(i) = Inertia::from_blocks(j, d, m) {
            prop_assert!(is_valid_inertia(&i), "{j} {d} {m}");
        }
        if let Ok(g) = SE3Gains::new(k[0], k[1], k[2], k[3]) {
            prop_assert!(g.k_rd.iter().chain(g.k_xp.iter()).all(|x| x.is_finite()));
        }
        let _ = SO3Gains::new(k[0], k[1]);
        let mut s = Scenario::paper();
        s.gains.k_rp = k[0];
        let _ = s.build();
    }

    /// Settings: no panic, and `Ok` only with settings that run.
    #[test]
    fn settings_constructors_return_valid_values_or_errors(
        step in extreme(), horizon in extreme(), every in 0usize..100,
        rtol in extreme(), atol in extreme(),
    ) {
        if let Ok(s) = StepSettings::new(step, horizon, every) {
            prop_assert!(s.steps() >= 1 && (s.steps() as f64) <= kirchhoff_dynamics::closed_loop::MAX_STEPS);
            // the last step ends exactly at the horizon
            prop_assert_eq!(s.time(s.steps()), horizon);
        }
        if let Ok(a) = AdaptiveSettings::new(rtol, atol, horizon, step) {
            prop_assert!(a.initial_step() > 0.0 && a.min_step() > 0.0);
            prop_assert!(a.min_step() <= a.initial_step());
        }
        let mut s = Scenario::paper();
        s.integrator.step = step;
        s.integrator.horizon = horizon;
        s.integrator.rtol = rtol;
        let _ = s.build();
    }
}

proptest! {
    /// The allocation-free Jacobi eigenvalues (`validation::symmetric_eigenvalues`, what every
    /// SPD check uses, `no_std`) equal nalgebra's dynamic symmetric eigen-solver to a few ulps
    /// of the largest eigenvalue, for symmetric 6x6 matrices of any sign and scale from 1e-150
    /// to 1e150, and for matrices with repeated eigenvalues.
    #[test]
    fn jacobi_eigenvalues_equal_nalgebra(entries in proptest::array::uniform21(-1.0..1.0f64), exp in -150i32..150, repeated in proptest::bool::ANY) {
        use kirchhoff_lie::nalgebra::{DMatrix, Matrix6};
        let mut a = Matrix6::zeros();
        let mut k = 0;
        for i in 0..6 {
            for j in i..6 {
                a[(i, j)] = entries[k];
                a[(j, i)] = entries[k];
                k += 1;
            }
        }
        if repeated {
            // Q diag(1, 1, 1, -2, -2, 5) Qᵀ with an orthogonal Q from the entries
            let q = a.qr().q();
            a = q * Matrix6::from_diagonal(&kirchhoff_lie::nalgebra::Vector6::new(1.0, 1.0, 1.0, -2.0, -2.0, 5.0)) * q.transpose();
            a = (a + a.transpose()) * 0.5;
        }
        let a = a * 10f64.powi(exp);
        let mut jacobi = kirchhoff_dynamics::validation::symmetric_eigenvalues(&a);
        jacobi.sort_by(f64::total_cmp);
        let mut want: Vec<f64> = DMatrix::from_iterator(6, 6, a.iter().copied()).symmetric_eigenvalues().iter().copied().collect();
        want.sort_by(f64::total_cmp);
        let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for (x, y) in jacobi.iter().zip(&want) {
            prop_assert!((x - y).abs() <= 64.0 * f64::EPSILON * scale, "{jacobi:?} vs {want:?}");
        }
    }
}
