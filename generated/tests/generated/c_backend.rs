//! The C99 backend (`kirchhoff-generate export --lang c`): the header and source compile with
//! the system C compiler under `-std=c99 -Wall -Wextra -Werror -pedantic -ffp-contract=off`,
//! and every C function returns the same bits as the generated Rust function, in f64 and f32,
//! on random arguments, for every declared function (the paper's and the planar law); in f64
//! both are also the traced graph evaluated operation by operation. A missing C compiler fails
//! the test (it is never skipped).

use super::common::{Args, desired, planar_args, state};
use crate::rust_outputs;
use kirchhoff_codegen::emit_c::{Names, struct_name};
use kirchhoff_codegen::{Precision, Shape, StoreArguments, Traced};
use kirchhoff_generated_functions::{all, declarations};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::{Config, TestRunner};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A driver reading each function's arguments as hex floats from stdin, printing its outputs.
fn driver(p: Precision) -> String {
    let ty = match p {
        Precision::F64 => "double",
        Precision::F32 => "float",
    };
    let stem = declarations().file_stem(p);
    let mut s = format!(
        "#include <stdio.h>\n#include \"{stem}.h\"\n\nstatic {ty} next(void) {{\n    double v;\n    \
         if (scanf(\"%la\", &v) != 1) {{ fprintf(stderr, \"bad input\\n\"); return 0; }}\n    \
         return ({ty})v;\n}}\n\nint main(void) {{\n    int cases;\n    if (scanf(\"%d\", &cases) != 1) \
         return 1;\n    for (int c = 0; c < cases; c++) {{\n"
    );
    for t in traced() {
        let _ = writeln!(s, "    {{");
        let _ = writeln!(
            s,
            "        {} args;",
            struct_name(&t.args, &Names::of(&declarations(), p))
        );
        for f in &t.args.fields {
            let _ = match f.shape {
                Shape::Scalar => writeln!(s, "        args.{} = next();", f.name),
                Shape::Vector(n) => writeln!(
                    s,
                    "        for (int i = 0; i < {n}; i++) args.{}[i] = next();",
                    f.name
                ),
                Shape::Matrix(r, c) => writeln!(
                    s,
                    "        for (int i = 0; i < {r}; i++) for (int j = 0; j < {c}; j++) args.{}[i][j] = next();",
                    f.name
                ),
            };
        }
        let mut call = vec!["&args".to_string()];
        let outs = if t.outputs.len() == 1 {
            vec!["out".to_string()]
        } else {
            (0..t.outputs.len()).map(|k| format!("out{k}")).collect()
        };
        for ((shape, _), name) in t.outputs.iter().zip(&outs) {
            let n = shape.len();
            let _ = writeln!(s, "        {ty} {name}[{n}];");
            call.push(name.clone());
        }
        let _ = writeln!(
            s,
            "        {}{}({});",
            Names::of(&declarations(), p).prefix,
            t.name,
            call.join(", ")
        );
        for ((shape, _), name) in t.outputs.iter().zip(&outs) {
            let _ = writeln!(
                s,
                "        for (int i = 0; i < {}; i++) printf(\"%a\\n\", (double){name}[i]);",
                shape.len()
            );
        }
        let _ = writeln!(s, "    }}");
    }
    s.push_str("    }\n    return 0;\n}\n");
    s
}

/// Compiles the exported C and the driver into an executable; panics with the compiler's
/// message if it fails or is missing.
fn compile(dir: &Path, p: Precision) -> PathBuf {
    let (h, c) = kirchhoff_codegen::export_c(&declarations(), p).expect("the functions generate");
    let stem = declarations().file_stem(p);
    std::fs::write(dir.join(format!("{stem}.h")), h).unwrap();
    std::fs::write(dir.join(format!("{stem}.c")), c).unwrap();
    std::fs::write(dir.join(format!("driver_{}.c", p.name())), driver(p)).unwrap();
    let exe = dir.join(format!("driver_{}", p.name()));
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let flags = [
        "-std=c99",
        "-Wall",
        "-Wextra",
        "-Werror",
        "-pedantic",
        "-ffp-contract=off",
        "-O2",
    ];
    // the generated file under the strictest flags on its own
    let out = Command::new(&cc)
        .args(flags)
        .arg("-c")
        .arg(dir.join(format!("{stem}.c")))
        .arg("-o")
        .arg(dir.join(format!("{stem}.o")))
        .output()
        .unwrap_or_else(|e| panic!("the C compiler `{cc}` cannot be run: {e}"));
    assert!(
        out.status.success(),
        "{stem}.c does not compile:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = Command::new(&cc)
        .args(flags)
        .arg(dir.join(format!("driver_{}.c", p.name())))
        .arg(dir.join(format!("{stem}.o")))
        .arg("-o")
        .arg(&exe)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "the driver does not compile:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    exe
}

fn traced() -> Vec<Traced> {
    kirchhoff_codegen::trace_all(&all()).expect("the functions generate")
}

/// A function's argument entries: the SE(3) functions' from a random state, the planar law's
/// from a random planar state.
fn storage(t: &Traced, a: &Args, planar: &[f64]) -> Vec<f64> {
    match t.args.name {
        "TrackingArgs" => a.0.to_vec(),
        "LyapunovArgs" => a.lyapunov().to_storage().to_vec(),
        "PlanarArgs" => planar.to_vec(),
        other => panic!("an argument struct this test does not know: {other}"),
    }
}

#[test]
fn c_functions_equal_the_rust_functions_bit_for_bit() {
    let dir = std::env::temp_dir().join(format!("kirchhoff-c-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cases = 64;
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    });
    let mut args = Vec::new();
    let strategy = (state(), desired(), super::common::tracker(), planar_args());
    for _ in 0..cases {
        let (x, d, t, pl) = strategy.new_tree(&mut runner).unwrap().current();
        args.push((Args::new(&x, &d, &t), pl.storage()));
    }
    let traced = traced();
    for p in [Precision::F64, Precision::F32] {
        let exe = compile(&dir, p);
        let mut input = format!("{}\n", args.len());
        for (a, pl) in &args {
            for t in &traced {
                for v in storage(t, a, pl) {
                    let _ = writeln!(input, "{}", hex(v));
                }
            }
        }
        let c = run(&exe, &dir.join(format!("input_{}.txt", p.name())), &input);
        let mut rust: Vec<f64> = Vec::new();
        let mut graph: Vec<f64> = Vec::new();
        for (a, pl) in &args {
            for t in &traced {
                let s = storage(t, a, pl);
                rust.extend(match p {
                    Precision::F64 => rust_outputs!(f64, f64, t.name.as_str(), s),
                    Precision::F32 => rust_outputs!(f32, f32, t.name.as_str(), s),
                });
                if p == Precision::F64 {
                    graph.extend(t.evaluate(&s).into_iter().flatten());
                }
            }
        }
        assert_eq!(c.len(), rust.len(), "{}: output count", p.name());
        let differ = c
            .iter()
            .zip(&rust)
            .filter(|(a, b)| a.to_bits() != b.to_bits())
            .count();
        assert_eq!(
            differ,
            0,
            "{}: {differ} of {} outputs differ in their bits between C and Rust",
            p.name(),
            c.len()
        );
        // and both are the traced graph itself, evaluated operation by operation
        if p == Precision::F64 {
            let first = graph
                .iter()
                .zip(&c)
                .position(|(a, b)| a.to_bits() != b.to_bits());
            assert!(
                first.is_none(),
                "the C functions differ from the graph they are emitted from, first at output {first:?} of {}: {:?} vs {:?}",
                c.len(),
                first.map(|i| graph[i]),
                first.map(|i| c[i])
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Runs the driver on `input` (written to `path` first: a pipe could fill both ways at once)
/// and parses its outputs; panics with its message if it fails.
fn run(exe: &Path, path: &Path, input: &str) -> Vec<f64> {
    std::fs::write(path, input).unwrap();
    let out = Command::new(exe)
        .stdin(Stdio::from(std::fs::File::open(path).unwrap()))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(parse_hex)
        .collect()
}

/// A value as C99's hex float (`%a`), exactly.
fn hex(v: f64) -> String {
    if v == 0.0 {
        return if v.is_sign_negative() {
            "-0x0p+0".into()
        } else {
            "0x0p+0".into()
        };
    }
    let bits = v.to_bits();
    let sign = if bits >> 63 == 1 { "-" } else { "" };
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let man = bits & ((1u64 << 52) - 1);
    if exp == 0 {
        format!("{sign}0x0.{man:013x}p-1022")
    } else {
        format!("{sign}0x1.{man:013x}p{}", exp - 1023)
    }
}

/// Parses C's `%a` output.
fn parse_hex(s: &str) -> f64 {
    let s = s.trim();
    let (neg, s) = match s.strip_prefix('-') {
        Some(r) => (true, r),
        None => (false, s),
    };
    let s = s
        .strip_prefix("0x")
        .unwrap_or_else(|| panic!("not a hex float: {s}"));
    let (mant, exp) = s.split_once('p').unwrap();
    let exp: i32 = exp.parse().unwrap();
    let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
    let mut v = u64::from_str_radix(int, 16).unwrap() as f64;
    let mut scale = 1.0 / 16.0;
    for ch in frac.chars() {
        v += ch.to_digit(16).unwrap() as f64 * scale;
        scale /= 16.0;
    }
    let v = v * 2f64.powi(exp);
    if neg { -v } else { v }
}

/// The C program of docs/embedding.md compiles against the exported f32 files under the
/// strict flags and runs to exit status 0 (the law returns the feed-forward on the desired
/// state).
#[test]
fn readme_c_example_compiles_and_runs() {
    let readme = include_str!("../../../docs/embedding.md");
    let program = readme
        .split("## Embedding")
        .nth(1)
        .and_then(|s| s.split("```c\n").nth(1))
        .and_then(|s| s.split("```").next())
        .expect("docs/embedding.md has a C program");
    let dir = std::env::temp_dir().join(format!("kirchhoff-c-readme-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = Precision::F32;
    let (h, c) = kirchhoff_codegen::export_c(&declarations(), p).unwrap();
    let stem = declarations().file_stem(p);
    std::fs::write(dir.join(format!("{stem}.h")), h).unwrap();
    std::fs::write(dir.join(format!("{stem}.c")), c).unwrap();
    std::fs::write(dir.join("main.c"), program).unwrap();
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let exe = dir.join("readme");
    let out = Command::new(&cc)
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-ffp-contract=off",
        ])
        .arg(dir.join("main.c"))
        .arg(dir.join(format!("{stem}.c")))
        .arg("-o")
        .arg(&exe)
        .output()
        .unwrap_or_else(|e| panic!("the C compiler `{cc}` cannot be run: {e}"));
    assert!(
        out.status.success(),
        "docs/embedding.md's C program does not compile:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let status = Command::new(&exe).status().unwrap();
    assert!(
        status.success(),
        "docs/embedding.md's C program exits with {status}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The quantity of the tracker vectors a function's first output is checked against.
fn vector_quantity(function: &str) -> (&'static str, &'static str) {
    match function {
        f if f.starts_with("control_law") => ("SE3", "wrench"),
        f if f.starts_with("lyapunov") => ("SE3", "lyapunov"),
        f if f.starts_with("closed_loop") => ("SE3", "closed_loop"),
        f if f.starts_with("planar_law") => ("SE2", "wrench"),
        other => panic!("a function this test does not know: {other}"),
    }
}

#[test]
fn c_functions_pass_the_tracker_vectors() {
    use super::vectors::{se2_storage, se3_storage, tracker_files};
    use kirchhoff_proofs::vectors::{Precision as P, Record, is_the_repository_set};
    let (se3, se2) = tracker_files();
    // every vector of both files at least once: the shorter file's are taken again in turn
    let (spatial, planar) = (
        &se3.quantities["wrench"].vectors,
        &se2.quantities["wrench"].vectors,
    );
    let cases: Vec<_> = (0..spatial.len().max(planar.len()))
        .map(|k| {
            let i = k % spatial.len();
            (i, spatial[i].clone(), k % planar.len())
        })
        .collect();
    let dir = std::env::temp_dir().join(format!("kirchhoff-c-vectors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let traced = traced();
    let mut failures = Vec::new();
    let mut checked = 0;
    for (p, rule) in [(Precision::F64, P::F64), (Precision::F32, P::F32)] {
        let record = Record::new(&format!("generated-c-{}", p.name()));
        let exe = compile(&dir, p);
        let mut input = format!("{}\n", cases.len());
        for (_, v, j) in &cases {
            let (a, l) = se3_storage(v);
            let pl = se2_storage(&se2.quantities["wrench"].vectors[*j]);
            for t in &traced {
                let s = match t.args.name {
                    "TrackingArgs" => &a,
                    "LyapunovArgs" => &l,
                    _ => &pl,
                };
                for x in s {
                    let _ = writeln!(input, "{}", hex(*x));
                }
            }
        }
        let c = run(&exe, &dir.join(format!("vectors_{}.txt", p.name())), &input);
        let mut at = 0;
        for (i, _, j) in &cases {
            for t in &traced {
                let (group, name) = vector_quantity(&t.name);
                let file = if group == "SE3" { &se3 } else { &se2 };
                let q = &file.quantities[name];
                let v = &q.vectors[if group == "SE3" { *i } else { *j }];
                let first = t.outputs[0].0.len();
                if v.applies(rule) {
                    record.write(group, name, &v.why, &c[at..at + first]);
                    let o = q.check(v, &c[at..at + first], rule);
                    checked += 1;
                    if !o.pass {
                        failures.push(format!(
                            "C {} [{}]: {:.1} ulps ({})",
                            t.name,
                            v.why,
                            o.ulps,
                            p.name()
                        ));
                    }
                }
                at += t.outputs.iter().map(|(s, _)| s.len()).sum::<usize>();
            }
        }
        assert_eq!(at, c.len(), "{}: output count", p.name());
    }
    let _ = std::fs::remove_dir_all(&dir);
    println!("{checked} vector checks of the C functions");
    assert!(checked >= 150 || !is_the_repository_set(), "only {checked}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
