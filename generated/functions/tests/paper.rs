//! The paper's declared functions through the generator: traced functions evaluate to what
//! the generic code computes, their operation counts, the checked-in export and the tables the
//! guides quote.

use kirchhoff_codegen::{Precision, StoreArguments, trace_all};
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_generated_functions::{all, declarations, tracking_args};
use kirchhoff_sim::scenario::{Run, SE3Sample, Scenario};
use proptest::prelude::*;
use std::sync::OnceLock;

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

/// docs/generator.md's table of operation counts is the one `ops` prints (it fails when stale).
#[test]
fn readme_quotes_the_current_operation_counts() {
    let readme = include_str!("../../../docs/generator.md");
    let table = kirchhoff_codegen::ops_table(&all()).unwrap();
    assert!(
        readme.contains(&table),
        "docs/generator.md's ops table is stale; `cargo run -p kirchhoff-generated-functions -- ops` prints:\n{table}"
    );
}

/// The f64 export kept in the repository for review is what the generator writes now (it fails
/// when it is stale, so a change to the generic code shows its effect on the generated code).
#[test]
fn checked_in_export_is_current() {
    let name = format!("{}.rs", declarations().file_stem(Precision::F64));
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../export")
        .join(&name);
    let kept = std::fs::read_to_string(&path).unwrap_or_default();
    let now = kirchhoff_codegen::export(&declarations(), Precision::F64).unwrap();
    assert!(
        kept == now,
        "generated/export/{name} is stale: run `cargo run -p kirchhoff-generated-functions -- export --scalar f64 --out generated/export`"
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

/// docs/generator.md ("Generating code for your own function") quotes the example crate's
/// files as they are (the crate is built and tested with the workspace).
#[test]
fn readme_quotes_the_example_crate() {
    let readme = include_str!("../../../docs/generator.md");
    for (file, text) in [
        (
            "src/attitude.rs",
            include_str!("../../../codegen/example/src/attitude.rs"),
        ),
        (
            "build.rs",
            include_str!("../../../codegen/example/build.rs"),
        ),
        (
            "src/pointing.rs",
            include_str!("../../../codegen/example/src/pointing.rs"),
        ),
        (
            "src/lib.rs",
            include_str!("../../../codegen/example/src/lib.rs"),
        ),
    ] {
        assert!(
            readme.contains(&format!("```rust,ignore\n{text}```")),
            "docs/generator.md does not quote codegen/example/{file}"
        );
    }
    let toml = include_str!("../../../codegen/example/Cargo.toml");
    assert!(
        readme.contains(&format!("```toml\n{toml}```")),
        "docs/generator.md does not quote codegen/example/Cargo.toml"
    );
    let test = include_str!("../../../codegen/example/tests/example.rs");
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
        "docs/generator.md does not quote the example's call"
    );
}

/// The exported file compiles on its own in a `#![no_std]`, `#![forbid(unsafe_code)]` crate with
/// warnings denied: an embedded project can copy it as it is.
#[test]
fn exported_file_compiles_standalone_without_std() {
    let dir = std::env::temp_dir().join(format!("kirchhoff-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let exe = env!("CARGO_BIN_EXE_kirchhoff-generate");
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
