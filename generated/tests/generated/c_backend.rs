//! The C99 backend (`kirchhoff-codegen -- export --lang c`): the header and source compile with
//! the system C compiler under `-std=c99 -Wall -Wextra -Werror -pedantic -ffp-contract=off`,
//! and every C function returns the same bits as the generated Rust function, in f64 and f32,
//! on random arguments. A missing C compiler fails the test (it is never skipped).

use super::common::{Args, desired, state};
use kirchhoff_codegen::Precision;
use kirchhoff_codegen::emit_c::prefix;
use kirchhoff_codegen::functions::{Shape, all};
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
    let stem = kirchhoff_codegen::export_file_stem(p);
    let mut s = format!(
        "#include <stdio.h>\n#include \"{stem}.h\"\n\nstatic {ty} next(void) {{\n    double v;\n    \
         if (scanf(\"%la\", &v) != 1) {{ fprintf(stderr, \"bad input\\n\"); return 0; }}\n    \
         return ({ty})v;\n}}\n\nint main(void) {{\n    int cases;\n    if (scanf(\"%d\", &cases) != 1) \
         return 1;\n    for (int c = 0; c < cases; c++) {{\n"
    );
    for t in all() {
        let _ = writeln!(s, "    {{");
        let mut call = Vec::new();
        for a in &t.args {
            let n = a.shape.len();
            let decl = match a.shape {
                Shape::Scalar => format!("{ty} {}", a.name),
                _ => format!("{ty} {}[{n}]", a.name),
            };
            let _ = writeln!(s, "        {decl};");
            let _ = writeln!(
                s,
                "        for (int i = 0; i < {n}; i++) (&{})[i] = next();",
                if matches!(a.shape, Shape::Scalar) {
                    a.name.to_string()
                } else {
                    format!("{}[0]", a.name)
                }
            );
            call.push(a.name.to_string());
        }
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
        let _ = writeln!(s, "        {}{}({});", prefix(p), t.name, call.join(", "));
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
    let (h, c) = kirchhoff_codegen::export_c(p);
    let stem = kirchhoff_codegen::export_file_stem(p);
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

/// Every function's arguments, flattened in the order of its declaration.
fn flat_inputs(a: &Args) -> Vec<f64> {
    let mut v = Vec::new();
    for t in all() {
        for arg in &t.args {
            let vals: Vec<f64> = match arg.name {
                "q" => a.q.to_vec(),
                "x" => a.x.to_vec(),
                "pi" => a.pi.to_vec(),
                "p" => a.p.to_vec(),
                "q_d" => a.q_d.to_vec(),
                "x_d" => a.x_d.to_vec(),
                "pi_d" => a.pi_d.to_vec(),
                "p_d" => a.p_d.to_vec(),
                "tau_d" => a.tau_d.to_vec(),
                "f_d" => a.f_d.to_vec(),
                "i_inv" => a.i_inv.iter().flatten().copied().collect(),
                "k_rp" => a.k_rp.to_vec(),
                "k_rd" => a.k_rd.iter().flatten().copied().collect(),
                "k_xp" => a.k_xp.iter().flatten().copied().collect(),
                "k_xd" => a.k_xd.iter().flatten().copied().collect(),
                other => panic!("an argument this test does not know: {other}"),
            };
            assert_eq!(vals.len(), arg.shape.len());
            v.extend(vals);
        }
    }
    v
}

macro_rules! outputs {
    ($m:ident, $a:expr, $conv:expr) => {{
        let a = $a;
        let c = $conv;
        let mut v: Vec<f64> = Vec::new();
        let g = |x: &[f64; 3]| x.map(c);
        let g4 = |x: &[f64; 4]| x.map(c);
        let m3 = |x: &[[f64; 3]; 3]| x.map(|r| r.map(c));
        let m6 = |x: &[[f64; 6]; 6]| x.map(|r| r.map(c));
        use kirchhoff_generated::$m as k;
        let (q, x, pi, p) = (g4(&a.q), g(&a.x), g(&a.pi), g(&a.p));
        let (q_d, x_d, pi_d, p_d) = (g4(&a.q_d), g(&a.x_d), g(&a.pi_d), g(&a.p_d));
        let (tau_d, f_d, i_inv) = (g(&a.tau_d), g(&a.f_d), m6(&a.i_inv));
        let (k_rp, k_rd, k_xp, k_xd) = (g(&a.k_rp), m3(&a.k_rd), m3(&a.k_xp), m3(&a.k_xd));
        let u = k::control_law(
            &q, &x, &pi, &p, &q_d, &x_d, &pi_d, &p_d, &tau_d, &f_d, &i_inv, &k_rp, &k_rd, &k_xp,
            &k_xd,
        );
        v.extend(u.iter().map(|x| *x as f64));
        let (u, j) = k::control_law_jacobian(
            &q, &x, &pi, &p, &q_d, &x_d, &pi_d, &p_d, &tau_d, &f_d, &i_inv, &k_rp, &k_rd, &k_xp,
            &k_xd,
        );
        v.extend(u.iter().map(|x| *x as f64));
        v.extend(j.iter().flatten().map(|x| *x as f64));
        let l = k::lyapunov(
            &q, &x, &pi, &p, &q_d, &x_d, &pi_d, &p_d, &i_inv, &k_rp, &k_xp,
        );
        v.push(l as f64);
        let (l, grad) = k::lyapunov_gradient(
            &q, &x, &pi, &p, &q_d, &x_d, &pi_d, &p_d, &i_inv, &k_rp, &k_xp,
        );
        v.push(l as f64);
        v.extend(grad.iter().map(|x| *x as f64));
        let f = k::closed_loop(
            &q, &x, &pi, &p, &q_d, &x_d, &pi_d, &p_d, &tau_d, &f_d, &i_inv, &k_rp, &k_rd, &k_xp,
            &k_xd,
        );
        v.extend(f.iter().map(|x| *x as f64));
        let (f, j) = k::closed_loop_jacobian(
            &q, &x, &pi, &p, &q_d, &x_d, &pi_d, &p_d, &tau_d, &f_d, &i_inv, &k_rp, &k_rd, &k_xp,
            &k_xd,
        );
        v.extend(f.iter().map(|x| *x as f64));
        v.extend(j.iter().flatten().map(|x| *x as f64));
        v
    }};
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
    let strategy = (state(), desired(), super::common::tracker());
    for _ in 0..cases {
        let (x, d, t) = strategy.new_tree(&mut runner).unwrap().current();
        args.push(Args::new(&x, &d, &t));
    }
    for p in [Precision::F64, Precision::F32] {
        let exe = compile(&dir, p);
        let mut input = format!("{}\n", args.len());
        for a in &args {
            for v in flat_inputs(a) {
                let _ = writeln!(input, "{}", hex(v));
            }
        }
        // from a file: a pipe could fill both ways at once
        let input_path = dir.join(format!("input_{}.txt", p.name()));
        std::fs::write(&input_path, input).unwrap();
        let out = Command::new(&exe)
            .stdin(Stdio::from(std::fs::File::open(&input_path).unwrap()))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let c: Vec<f64> = String::from_utf8(out.stdout)
            .unwrap()
            .lines()
            .map(parse_hex)
            .collect();
        let rust: Vec<f64> = args
            .iter()
            .flat_map(|a| match p {
                Precision::F64 => outputs!(f64, a, |x: f64| x),
                Precision::F32 => outputs!(f32, a, |x: f64| x as f32),
            })
            .collect();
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
    }
    let _ = std::fs::remove_dir_all(&dir);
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
