//! The symbolic engine: simplification rules, hash-consing, symbolic derivatives against dual
//! numbers, traced functions evaluate to what the generic code computes, operation counts.

use kirchhoff_codegen::emit::count;
use kirchhoff_codegen::functions::{all, tracking_args};
use kirchhoff_codegen::{Expr, Graph, Precision, StoreArguments, trace_all};
use kirchhoff_dynamics::scenario::{Run, SE3Sample, Scenario};
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_lie::{Dual, Scalar};
use proptest::prelude::*;
use std::sync::OnceLock;

/// The same node (handles compared by index: `==` of traced values is a branch the generator
/// refuses).
macro_rules! same {
    ($a:expr, $b:expr $(, $m:literal)?) => {
        assert_eq!(($a).0, ($b).0 $(, $m)?)
    };
}
macro_rules! differ {
    ($a:expr, $b:expr $(, $m:literal)?) => {
        assert_ne!(($a).0, ($b).0 $(, $m)?)
    };
}

#[test]
fn simplification_rules() {
    let ((), _) = Graph::trace(|| {
        let [a, b] = Graph::inputs::<2>("v");
        let (zero, one) = (Expr::constant(0.0), Expr::constant(1.0));
        same!(a + zero, a);
        same!(zero + a, a);
        same!(a * one, a);
        same!(a * zero, zero);
        same!(a - a, zero);
        same!(a / a, one);
        same!(-(-a), a);
        same!(a + (-b), a - b);
        same!(a - (-b), a + b);
        same!((-a) * (-b), a * b);
        same!(a * b, b * a, "commutative operands are ordered");
        same!(a + b, b + a);
        same!(-(a - b), b - a);
        same!(
            Expr::constant(2.0) * Expr::constant(3.0),
            Expr::constant(6.0)
        );
        same!(
            (a / Expr::constant(4.0)),
            a * Expr::constant(0.25),
            "exact reciprocal of a power of two"
        );
        differ!(
            (a / Expr::constant(3.0)),
            a * Expr::constant(1.0 / 3.0),
            "1/3 is not exact: keep the division"
        );
        same!(Expr::ratio(1, 2), Expr::constant(0.5));
        // hash-consing: the same expression twice is one node
        let e1 = a * b + a;
        let e2 = b * a + a;
        same!(e1, e2);
    });
}

/// `a x + b y - a z + (c a) w`: the two single-use products with the factor `a` become one,
/// `a (x - z) + b y + (c a) w` (7 operations instead of 8; `(c a) w` has the factors `c a` and
/// `w`), the value unchanged; a product used elsewhere is not factored.
#[test]
fn factoring_saves_operations_and_keeps_the_value() {
    let ((plain, shared), g) = Graph::trace(|| {
        let [a, b, c, x, y, z, w] = Graph::inputs::<7>("v");
        let plain = a * x + b * y - a * z + (c * a) * w;
        let ax = a * x;
        let shared = (ax + a * y, ax);
        (plain, shared)
    });
    let (f, r) = g.factor(&[plain]);
    assert_eq!(count(&g, &[plain]).total(), 8);
    assert_eq!(count(&f, &r).total(), 7, "{:?}", count(&f, &r));
    let v = [1.5, -2.0, 0.25, 3.0, -1.0, 0.5, 2.0];
    let want = g.evaluate(&[plain], &v)[0];
    assert!((f.evaluate(&r, &v)[0] - want).abs() <= 1e-15 * want.abs());
    // `a x` is an output too: factoring `a x + a y` would add an operation
    let (f, r) = g.factor(&[shared.0, shared.1]);
    assert_eq!(
        count(&f, &r).total(),
        count(&g, &[shared.0, shared.1]).total()
    );
}

#[test]
fn symbolic_derivative_equals_dual_numbers() {
    // f(a, b) = (a b + 3) / (a - b)² - a³
    fn f<S: Scalar>(a: S, b: S) -> S {
        let d = a - b;
        (a * b + S::from_i32(3)) / (d * d) - a * a * a
    }
    let ((fa, fb, fe), g) = Graph::trace(|| {
        let [a, b] = Graph::inputs::<2>("v");
        let e = f(a, b);
        (Graph::derivative(e, a), Graph::derivative(e, b), e)
    });
    for (a, b) in [(0.3, -1.2), (2.0, 0.5), (-1.5, 4.0)] {
        let v = g.evaluate(&[fe, fa, fb], &[a, b]);
        assert!((v[0] - f(a, b)).abs() < 1e-12);
        let da = f(Dual::variable(a), Dual::constant(b)).du;
        let db = f(Dual::constant(a), Dual::variable(b)).du;
        assert!(
            (v[1] - da).abs() < 1e-12 * (1.0 + da.abs()),
            "{} vs {da}",
            v[1]
        );
        assert!((v[2] - db).abs() < 1e-12 * (1.0 + db.abs()));
    }
}

proptest! {
    /// The traced control law, evaluated by the graph interpreter, equals the generic law at
    /// states of the paper's scenario and desired samples of its helix.
    #[test]
    fn traced_control_law_evaluates_to_the_generic_law(t in 0.0..30.0f64, k in 0usize..3000) {
        static SAMPLES: OnceLock<(Run, Vec<SE3Sample>)> = OnceLock::new();
        let (run, samples) = SAMPLES.get_or_init(|| {
            let run = Scenario::paper().build().unwrap();
            let s = run.samples().expect("the scenario integrates");
            (run, s)
        });
        let s = &samples[k % samples.len()];
        let d = run.helix.desired(t);
        let f = all().into_iter().find(|f| f.name() == "control_law").unwrap().trace().unwrap();
        let inputs = tracking_args(&s.x, &d, &run.tracker).storage();
        let got = &f.evaluate(&inputs)[0];
        let want = run.tracker.control(&s.x, &d).wrench;
        for (i, g) in got.iter().enumerate() {
            prop_assert!((g - want.get(i)).abs() <= 1e-12 * (1.0 + want.0.abs().max()));
        }
    }
}

/// No regression of the operation counts (the issue's bounds: `u` at most 470, `u` with its
/// Jacobian at most 1345; published generators need 519-607 and 1884-2540 for this function).
#[test]
fn operation_counts() {
    let counts: Vec<(String, usize)> = trace_all(&all())
        .unwrap()
        .into_iter()
        .map(|t| (t.name.clone(), t.ops().total()))
        .collect();
    let get = |n: &str| counts.iter().find(|(m, _)| m == n).unwrap().1;
    for (name, most) in [
        ("control_law", 470),
        ("control_law_jacobian", 1345),
        ("lyapunov", 202),
        ("lyapunov_gradient", 632),
        ("closed_loop", 610),
        ("closed_loop_jacobian", 1711),
    ] {
        assert!(
            get(name) <= most,
            "{name} needs {} operations (at most {most})",
            get(name)
        );
    }
    for (n, c) in &counts {
        assert!(*c > 0, "{n}");
    }
}

/// The README's table of operation counts is the one `ops` prints (it fails when stale).
#[test]
fn readme_quotes_the_current_operation_counts() {
    let readme = include_str!("../../README.md");
    let table = kirchhoff_codegen::ops_table(&all()).unwrap();
    assert!(
        readme.contains(&table),
        "README.md's ops table is stale; `cargo run -p kirchhoff-codegen -- ops` prints:\n{table}"
    );
}

/// The f64 export kept in the repository for review is what the generator writes now (it fails
/// when it is stale, so a change to the generic code shows its effect on the generated code).
#[test]
fn checked_in_export_is_current() {
    let name = kirchhoff_codegen::export_file_name(Precision::F64);
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../generated/export")
        .join(&name);
    let kept = std::fs::read_to_string(&path).unwrap_or_default();
    let now = kirchhoff_codegen::export(&all(), Precision::F64).unwrap();
    assert!(
        kept == now,
        "generated/export/{name} is stale: run `cargo run -p kirchhoff-codegen -- export --scalar f64 --out generated/export`"
    );
}

#[test]
fn generated_source_is_formatted_rust_with_both_precisions() {
    let code = kirchhoff_codegen::generate(&all(), &[Precision::F64, Precision::F32]).unwrap();
    let file: syn::File = syn::parse_str(&code).expect("parses");
    // f64, f32, and the lanes forms of control_law: f64x2, f64x4, f64x8, f32x2, f32x4, f32x8
    assert_eq!(file.items.len(), 8);
    for m in [
        "f64", "f32", "f64x2", "f64x4", "f64x8", "f32x2", "f32x4", "f32x8",
    ] {
        assert!(code.contains(&format!("pub mod {m} {{")), "{m}");
    }
    for f in all() {
        let lanes = if f.name() == "control_law" { 6 } else { 0 };
        assert_eq!(
            code.matches(&format!("pub fn {}(", f.name())).count(),
            2 + lanes,
            "{}",
            f.name()
        );
    }
    assert!(code.contains("Operations:"));
    assert!(code.contains("eq:tau_input"));
}

/// The exported file compiles on its own in a `#![no_std]`, `#![forbid(unsafe_code)]` crate with
/// warnings denied: an embedded project can copy it as it is.
#[test]
fn exported_file_compiles_standalone_without_std() {
    let dir = std::env::temp_dir().join(format!("kirchhoff-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let exe = env!("CARGO_BIN_EXE_kirchhoff-codegen");
    let out = std::process::Command::new(exe)
        .args(["export", "--scalar", "f32", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::write(
        dir.join("lib.rs"),
        "#![no_std]\n#![forbid(unsafe_code)]\npub mod kirchhoff_generated_f32;\n",
    )
    .unwrap();
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = std::process::Command::new(rustc)
        .args([
            "--edition",
            "2024",
            "--crate-type",
            "lib",
            "-D",
            "warnings",
            "--crate-name",
            "embedded",
        ])
        .arg(dir.join("lib.rs"))
        .arg("--out-dir")
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The README's section "Generating code for your own function" quotes the example crate's
/// files as they are (the crate is built and tested with the workspace).
#[test]
fn readme_quotes_the_example_crate() {
    let readme = include_str!("../../README.md");
    for (file, text) in [
        (
            "src/attitude.rs",
            include_str!("../example/src/attitude.rs"),
        ),
        ("build.rs", include_str!("../example/build.rs")),
        ("src/lib.rs", include_str!("../example/src/lib.rs")),
    ] {
        assert!(
            readme.contains(&format!("```rust,ignore\n{text}```")),
            "README.md does not quote codegen/example/{file}"
        );
    }
    let test = include_str!("../example/tests/example.rs");
    let call = test
        .split("    // README: call\n")
        .nth(1)
        .and_then(|t| t.split("    // README: end").next())
        .expect("the example test marks the call");
    let call: String = call
        .lines()
        .map(|l| format!("{}\n", l.strip_prefix("    ").unwrap_or(l)))
        .collect();
    assert!(
        readme.contains(&format!("```rust,ignore\n{call}```")),
        "README.md does not quote the example's call"
    );
}
