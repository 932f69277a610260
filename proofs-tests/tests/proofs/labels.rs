//! Every labelled equation of the paper is cited in the documentation of the code that implements
//! it and in a test that checks it (by label, or by a test named after it: `eq:P_E_dot` →
//! `eq_p_e_dot`).

use std::path::{Path, PathBuf};

/// The paper's equation labels (`\label{eq:…}` in the IFAC 2026 source), in order of appearance,
/// with their printed numbers (the first numbered line, `d/dt Ad_X`, is unlabelled and is (1)).
const LABELS: [(&str, u32); 16] = [
    ("eq:ad_ids", 2),
    ("eq:so3_proj", 3),
    ("eq:trace_id", 4),
    ("eq:se3_dynamics", 5),
    ("eq:group_mul", 6),
    ("eq:err_def", 7),
    ("eq:err_states", 8),
    ("eq:error_hamiltonian", 9),
    ("eq:binert_definition", 10),
    ("eq:err_inputs", 11),
    ("eq:P_E_dot", 12),
    ("eq:err_dynamics", 13),
    ("eq:tau_input", 14),
    ("eq:f_input", 15),
    ("eq:dot_H_id", 16),
    ("eq:dot_potential", 17),
];

/// Labels of the equations this project adds beyond the paper (`docs/math.md`, sections 11 and
/// 12): held to the same rule.
const OWN_LABELS: [&str; 3] = ["eq:restoring", "eq:body_law", "eq:body_lyapunov"];

/// The text of every `.rs` file below `dirs` (relative to the workspace root), but this one.
fn sources(dirs: &[&str]) -> String {
    fn walk(dir: &Path, out: &mut String) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
        paths.sort();
        for p in paths {
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|e| e == "rs") && !p.ends_with("proofs/labels.rs") {
                out.push_str(&std::fs::read_to_string(&p).unwrap_or_default());
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut out = String::new();
    for d in dirs {
        walk(&root.join(d), &mut out);
    }
    assert!(!out.is_empty(), "no sources found below {dirs:?}");
    out
}

#[test]
fn every_equation_label_is_cited_in_the_code_and_in_a_test() {
    let code = sources(&["lie/src", "dynamics/src", "codegen/src"]);
    let tests = sources(&[
        "lie/tests",
        "dynamics/tests",
        "codegen/tests",
        "generated/tests",
        "proofs-tests/tests",
    ])
    .to_lowercase();
    let mut missing = Vec::new();
    for label in LABELS.map(|l| l.0).into_iter().chain(OWN_LABELS) {
        if !code.contains(&format!("`{label}`")) {
            missing.push(format!(
                "{label}: not in the documentation of lie/, dynamics/ or codegen/"
            ));
        }
        let test_name = label.replace(':', "_").to_lowercase();
        if !tests.contains(&label.to_lowercase()) && !tests.contains(&test_name) {
            missing.push(format!("{label}: no test cites it or is named after it"));
        }
    }
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}

/// `docs/math.md` gives every label with its printed number, in its label table.
#[test]
fn the_math_notes_give_every_label_with_its_printed_number() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let math = std::fs::read_to_string(root.join("docs/math.md")).expect("docs/math.md");
    let table = &math[math
        .find("## Labels and printed numbers")
        .expect("the label table")..];
    let mut missing = Vec::new();
    for (label, number) in LABELS {
        let row = format!("| `{label}` | ({number}) |");
        if !table.contains(&row) {
            missing.push(row);
        }
    }
    for label in OWN_LABELS {
        let row = format!("| `{label}` | (not in the paper) |");
        if !table.contains(&row) {
            missing.push(row);
        }
    }
    assert!(
        missing.is_empty(),
        "docs/math.md lacks the rows\n{}",
        missing.join("\n")
    );
}
