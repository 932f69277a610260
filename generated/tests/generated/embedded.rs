//! The generated code on a microcontroller: the firmware of `generated/firmware` is built for a
//! Cortex-M4F (`thumbv7em-none-eabihf`) and run on QEMU's `mps2-an386`, on eight states of the
//! paper's closed-loop scenario (and of the planar scenario). Checked against the host:
//!
//! * every generated function, f32 and f64, returns on the target the same bits as on the host
//!   (the same IEEE operations in the same order; no contraction into fused multiply-adds);
//! * the generic f32 tracker of `kirchhoff-dynamics` (`Tracker::wrench`) returns the same bits
//!   on the target as on the host;
//! * the target's f32 `u` is within `1e-4` of the wrench scale of the host's f64 generic law, and
//!   the f32 Jacobian within `1e-4` of the Jacobian's scale of the f64 one (the bounds docs/embedding.md
//!   states);
//! * the footprint table in docs/embedding.md is the one measured now.
//!
//! It needs the target, `qemu-system-arm` and `llvm-tools`, which a fresh machine with only Rust
//! does not have, so the tests are `#[ignore]`d by `cargo test --workspace` and run by
//! `bash .ci/run` (which installs all three) as
//! `cargo test --workspace --test generated -- --ignored embedded`. Run that way, a missing tool
//! fails the test with the command that installs it; it is never skipped.

#[path = "../../firmware/cases.rs"]
mod cases;
#[path = "../../firmware/generic.rs"]
mod generic;

use crate::rust_outputs;
use kirchhoff_codegen::Body;
use kirchhoff_generated_functions::embedded::{self, Report};
use kirchhoff_generated_functions::{ControlLaw, TrackingArgs};
use std::sync::OnceLock;
use std::time::Duration;

const FUNCTIONS: [(&str, &str); 8] = [
    ("control_law", "tracking"),
    ("control_law_jacobian", "tracking"),
    ("lyapunov", "lyapunov"),
    ("lyapunov_gradient", "lyapunov"),
    ("closed_loop", "tracking"),
    ("closed_loop_jacobian", "tracking"),
    ("planar_law", "planar"),
    ("planar_law_jacobian", "planar"),
];

fn firmware() -> &'static (Report, std::path::PathBuf) {
    static RUN: OnceLock<(Report, std::path::PathBuf)> = OnceLock::new();
    RUN.get_or_init(|| {
        let elf = embedded::build_firmware().unwrap_or_else(|e| panic!("{e}"));
        let report = embedded::run_firmware(&elf, Duration::from_secs(120))
            .unwrap_or_else(|e| panic!("{e}"));
        (report, elf)
    })
}

fn storage<'a>(c: &'a cases::Case, which: &str) -> &'a [f64] {
    match which {
        "tracking" => &c.tracking,
        "lyapunov" => &c.lyapunov,
        _ => &c.planar,
    }
}

#[test]
#[ignore = "needs the thumbv7em-none-eabihf target, qemu-system-arm and llvm-tools; bash .ci/run runs it"]
fn generated_functions_give_the_same_bits_on_the_target_as_on_the_host() {
    let (report, _) = firmware();
    let cases = cases::cases();
    let mut compared = 0;
    for (k, c) in cases.iter().enumerate() {
        for (f, which) in FUNCTIONS {
            let s = storage(c, which);
            let host64 = rust_outputs!(f64, f64, f, s);
            let host32 = rust_outputs!(f32, f32, f, s);
            let t64 = report
                .value("f64", f, k)
                .unwrap_or_else(|| panic!("no f64 {f} {k}"));
            let t32 = report
                .value("f32", f, k)
                .unwrap_or_else(|| panic!("no f32 {f} {k}"));
            assert_eq!(t64.len(), host64.len(), "{f}");
            assert_eq!(t32.len(), host32.len(), "{f}");
            for (i, (t, h)) in t64.iter().zip(&host64).enumerate() {
                assert_eq!(*t, h.to_bits(), "f64 {f}, case {k}, output {i}");
            }
            for (i, (t, h)) in t32.iter().zip(&host32).enumerate() {
                assert_eq!(
                    *t as u32,
                    (*h as f32).to_bits(),
                    "f32 {f}, case {k}, output {i}"
                );
            }
            compared += t64.len() + t32.len();
        }
    }
    // 290 outputs per case and precision (6 + 78 + 1 + 13 + 12 + 156 + 3 + 21)
    assert_eq!(compared, 8 * 2 * 290);
}

#[test]
#[ignore = "needs the thumbv7em-none-eabihf target, qemu-system-arm and llvm-tools; bash .ci/run runs it"]
fn generic_f32_tracker_gives_the_same_bits_on_the_target() {
    let (report, _) = firmware();
    let cases = cases::cases();
    assert_eq!(report.generic.len(), cases.len());
    for (k, c) in cases.iter().enumerate() {
        let s: Vec<f32> = c.tracking.iter().map(|x| *x as f32).collect();
        let args = kirchhoff_generated::f32::TrackingArgs::from_storage(&s[..].try_into().unwrap());
        let host = generic::generic_wrench(&args).map(f32::to_bits);
        let (case, target) = &report.generic[k];
        assert_eq!((*case, target.as_slice()), (k, host.as_slice()), "case {k}");
    }
}

/// Largest `|a - b|` over the scale `max|b|`.
fn relative(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

#[test]
#[ignore = "needs the thumbv7em-none-eabihf target, qemu-system-arm and llvm-tools; bash .ci/run runs it"]
fn target_f32_law_and_jacobian_are_within_the_stated_bounds_of_the_host_f64() {
    let (report, _) = firmware();
    let mut worst = (0.0f64, 0.0f64);
    for (k, c) in cases::cases().iter().enumerate() {
        let f32s = |f: &str| -> Vec<f64> {
            report
                .value("f32", f, k)
                .unwrap()
                .iter()
                .map(|b| f64::from(f32::from_bits(*b as u32)))
                .collect()
        };
        // the host's f64 generic law (the declaration's body: Tracker::wrench_with_error)
        let exact = ControlLaw::eval(
            &kirchhoff_codegen::Arguments::read(&c.tracking[..]) as &TrackingArgs<f64>
        );
        let u = f32s("control_law");
        let e = relative(&u, exact.0.as_slice());
        assert!(
            e <= 1e-4,
            "case {k}: f32 u off by {e:e} of the wrench scale"
        );
        let jac32 = f32s("control_law_jacobian");
        let jac64 = rust_outputs!(f64, f64, "control_law_jacobian", &c.tracking);
        let ej = relative(&jac32[6..], &jac64[6..]);
        assert!(
            ej <= 1e-4,
            "case {k}: f32 Jacobian off by {ej:e} of its scale"
        );
        worst = (worst.0.max(e), worst.1.max(ej));
    }
    println!(
        "worst f32 deviation on the target: u {:.1e}, Jacobian {:.1e}",
        worst.0, worst.1
    );
}

#[test]
#[ignore = "needs the thumbv7em-none-eabihf target, qemu-system-arm and llvm-tools; bash .ci/run runs it"]
fn readme_quotes_the_measured_footprint() {
    let table = embedded::footprint_table().unwrap_or_else(|e| panic!("{e}"));
    let readme = include_str!("../../../docs/embedding.md");
    assert!(
        readme.contains(&table),
        "docs/embedding.md's footprint table is stale; `cargo run -p kirchhoff-generated-functions -- footprint` prints:\n{table}"
    );
}
