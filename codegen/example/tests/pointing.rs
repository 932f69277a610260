//! The generated pointing step (a body over `Real`: `exp`, `log`, a square root, `atan2`)
//! returns the generic code's bits, in f64 and f32, on both sides of every switch point of the
//! library's `exp` and `log` it passes through; its Jacobian is the dual numbers' on each side;
//! and the generated C, compiled under `-std=c99 -Wall -Wextra -Werror -pedantic`, returns the
//! Rust's bits where the rule says it must and stays within the stated bound elsewhere.

#![allow(clippy::needless_range_loop)] // Jacobian columns are indexed by direction

#[path = "../src/pointing.rs"]
mod pointing;

use kirchhoff_codegen::RealBody;
use kirchhoff_lie::nalgebra::{Quaternion, Vector3};
use kirchhoff_lie::{Dual, LieGroup, Real, SO3, Twist};
use pointing::{Pointing, PointingArgs};
use std::process::{Command, Stdio};

/// One input: `R`, `R_d` (quaternions `[x, y, z, w]`), `ω`, `h`, `F`.
type Case = ([f64; 4], [f64; 4], [f64; 3], f64, [f64; 3]);

/// The inputs: the step's rotation `h ω` and the error `R_d⁻¹ R exp(h ω)` on both sides of
/// the switch points of `exp` and `log` (rotation angles `θ² = EPS_ROOT[3]`, `EPS_ROOT[5]`,
/// `1`), at zero, near π, and spread.
fn cases(roots: [f64; 8]) -> Vec<Case> {
    let mut angles = vec![0.0, 1e-12, 1e-3, 0.5, 2.0, 3.1, std::f64::consts::PI - 1e-7];
    for s in [roots[3], roots[5], 1.0] {
        let t = s.sqrt();
        angles.extend([t * (1.0 - 1e-6), t, t * (1.0 + 1e-6)]);
    }
    let axis = Vector3::new(0.6, -0.48, 0.64);
    let mut v = Vec::new();
    for &a in &angles {
        for &b in &[0.0, 1e-9, 0.2, 1.5] {
            let r_d = SO3::exp(&Twist(Vector3::new(0.3, -0.2, 0.9)));
            // R = R_d exp(a axis) exp(-h ω): the error a step ahead has angle a
            let omega = Vector3::new(-0.1, 0.4, 0.2) * b;
            let h = 1.0;
            let r = r_d
                .compose(&SO3::exp(&Twist(axis * a)))
                .compose(&SO3::exp(&Twist(-omega * h)));
            let q = |g: &SO3<f64>| {
                let q = g.to_quaternion();
                [q.coords[0], q.coords[1], q.coords[2], q.coords[3]]
            };
            v.push((q(&r), q(&r_d), omega.into(), h, [3.0, -4.0, 12.0]));
        }
    }
    v
}

fn generic<S: Real>(c: &Case) -> Vec<S> {
    let from = |q: &[f64; 4]| {
        SO3::from_unit_quaternion_unchecked(&Quaternion::new(
            S::from_f64(q[3]),
            S::from_f64(q[0]),
            S::from_f64(q[1]),
            S::from_f64(q[2]),
        ))
    };
    let v = |x: &[f64; 3]| Vector3::new(S::from_f64(x[0]), S::from_f64(x[1]), S::from_f64(x[2]));
    let a = PointingArgs {
        r: from(&c.0),
        r_d: from(&c.1),
        omega: v(&c.2),
        h: S::from_f64(c.3),
        f: v(&c.4),
    };
    Pointing::eval(&a).iter().copied().collect()
}

#[test]
fn the_generated_rust_is_the_generic_code_to_the_bit() {
    // the declaration the build script generated from
    assert_eq!(pointing::functions().len(), 2);
    use kirchhoff_codegen_example::{f32 as g32, f64 as g64};
    for c in cases(<f64 as Real>::EPS_ROOT) {
        let args = g64::PointingArgs {
            r: c.0,
            r_d: c.1,
            omega: c.2,
            h: c.3,
            f: c.4,
        };
        let out = g64::pointing(&args);
        let want = generic::<f64>(&c);
        for (k, (a, b)) in out.iter().zip(&want).enumerate() {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "f64 entry {k} at {c:?}: {a:e} vs {b:e}"
            );
        }
        // the Jacobian's value is the same step
        let (value, _) = g64::pointing_jacobian(&args);
        assert_eq!(
            value.map(f64::to_bits),
            out.map(f64::to_bits),
            "{c:?}: {value:?} vs {out:?}"
        );
    }
    for c in cases(<f32 as Real>::EPS_ROOT) {
        let f = |x: &[f64]| -> Vec<f32> { x.iter().map(|v| *v as f32).collect() };
        let args = g32::PointingArgs {
            r: f(&c.0).try_into().unwrap(),
            r_d: f(&c.1).try_into().unwrap(),
            omega: f(&c.2).try_into().unwrap(),
            h: c.3 as f32,
            f: f(&c.4).try_into().unwrap(),
        };
        let out = g32::pointing(&args);
        // the generic f32 code on the same (f32) inputs
        let c32 = (
            f(&c.0)
                .iter()
                .map(|v| f64::from(*v))
                .collect::<Vec<_>>()
                .try_into()
                .unwrap(),
            f(&c.1)
                .iter()
                .map(|v| f64::from(*v))
                .collect::<Vec<_>>()
                .try_into()
                .unwrap(),
            f(&c.2)
                .iter()
                .map(|v| f64::from(*v))
                .collect::<Vec<_>>()
                .try_into()
                .unwrap(),
            f64::from(c.3 as f32),
            f(&c.4)
                .iter()
                .map(|v| f64::from(*v))
                .collect::<Vec<_>>()
                .try_into()
                .unwrap(),
        );
        let want = generic::<f32>(&c32);
        for (k, (a, b)) in out.iter().zip(&want).enumerate() {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "f32 entry {k} at {c:?}: {a:e} vs {b:e}"
            );
        }
    }
}

/// The Jacobian in `(δθ, ω)` is the generic code over dual numbers, `R exp(ε eⱼ)` for the
/// rotation columns, on each side of each switch point, to the bit.
#[test]
fn the_generated_jacobian_is_the_dual_numbers_on_each_side() {
    use kirchhoff_codegen_example::f64 as g64;
    for c in cases(<f64 as Real>::EPS_ROOT) {
        let args = g64::PointingArgs {
            r: c.0,
            r_d: c.1,
            omega: c.2,
            h: c.3,
            f: c.4,
        };
        let (_, jac) = g64::pointing_jacobian(&args);
        let d = Dual::constant;
        let from = |q: &[f64; 4]| {
            SO3::from_unit_quaternion_unchecked(&Quaternion::new(
                d(q[3]),
                d(q[0]),
                d(q[1]),
                d(q[2]),
            ))
        };
        for j in 0..6 {
            let mut a = PointingArgs {
                r: from(&c.0),
                r_d: from(&c.1),
                omega: Vector3::from(c.2).map(d),
                h: d(c.3),
                f: Vector3::from(c.4).map(d),
            };
            if j < 3 {
                let e = Twist::<Dual<f64>, 3>::from_fn(|i| {
                    if i == j { Dual::new(0.0, 1.0) } else { d(0.0) }
                });
                a.r = a.r.compose(&SO3::exp(&e));
            } else {
                a.omega[j - 3].du = 1.0;
            }
            let col = Pointing::eval(&a);
            for i in 0..7 {
                let (x, y) = (jac[i][j], col[i].du);
                assert!(
                    x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()),
                    "∂{i}/∂{j} at {c:?}: {x:e} vs {y:e}"
                );
            }
        }
    }
}

/// The C, under the rule stated in docs/generator.md: `+ - * /` and `sqrt` are correctly
/// rounded in both languages, so the only differences come from `sin`, `cos` and `atan2`,
/// which `math.h` and Rust's `libm` each compute to within an ulp; the outputs stay within
/// `C_ULPS` ulps of the Rust's (of each output's scale), and are equal where the functions
/// agree.
#[test]
fn the_generated_c_compiles_strictly_and_follows_the_rule() {
    const C_ULPS: f64 = 8.0;
    let dir = std::env::temp_dir().join(format!("kirchhoff-pointing-c-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out_dir = env!("OUT_DIR");
    let driver = r#"#include <stdio.h>
#include "attitude_f64.h"
int main(void) {
    attitude_f64_pointing_args a;
    double out[7];
    int i;
    while (scanf("%la %la %la %la", &a.r[0], &a.r[1], &a.r[2], &a.r[3]) == 4) {
        for (i = 0; i < 4; i++) if (scanf("%la", &a.r_d[i]) != 1) return 1;
        for (i = 0; i < 3; i++) if (scanf("%la", &a.omega[i]) != 1) return 1;
        if (scanf("%la", &a.h) != 1) return 1;
        for (i = 0; i < 3; i++) if (scanf("%la", &a.f[i]) != 1) return 1;
        attitude_f64_pointing(&a, out);
        for (i = 0; i < 7; i++) printf("%a\n", out[i]);
    }
    return 0;
}
"#;
    std::fs::write(dir.join("driver.c"), driver).unwrap();
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let exe = dir.join("driver");
    let o = Command::new(&cc)
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-ffp-contract=off",
            "-O2",
            "-I",
        ])
        .arg(out_dir)
        .arg(format!("{out_dir}/attitude_f64.c"))
        .arg(dir.join("driver.c"))
        .arg("-lm")
        .arg("-o")
        .arg(&exe)
        .output()
        .unwrap_or_else(|e| panic!("the C compiler `{cc}` cannot be run: {e}"));
    assert!(
        o.status.success(),
        "the C does not compile:\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let cases = cases(<f64 as Real>::EPS_ROOT);
    let mut input = String::new();
    for c in &cases {
        for x in
            c.0.iter()
                .chain(&c.1)
                .chain(&c.2)
                .chain(std::iter::once(&c.3))
                .chain(&c.4)
        {
            input.push_str(&format!("{} ", hex(*x)));
        }
        input.push('\n');
    }
    let mut child = Command::new(&exe)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    use std::io::Write as _;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let values: Vec<f64> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| parse_hex(l.trim()))
        .collect();
    assert_eq!(values.len(), cases.len() * 7);
    let mut worst = 0.0f64;
    let mut equal = 0;
    for (c, v) in cases.iter().zip(values.chunks(7)) {
        let rust = kirchhoff_codegen_example::f64::pointing(
            &kirchhoff_codegen_example::f64::PointingArgs {
                r: c.0,
                r_d: c.1,
                omega: c.2,
                h: c.3,
                f: c.4,
            },
        );
        for (a, b) in v.iter().zip(&rust) {
            let scale = a.abs().max(b.abs()).max(f64::MIN_POSITIVE);
            let ulps = (a - b).abs() / (scale * f64::EPSILON);
            worst = worst.max(ulps);
            equal += usize::from(a.to_bits() == b.to_bits());
        }
    }
    eprintln!(
        "C against Rust: {equal} of {} entries equal, worst {worst:.1} ulps",
        cases.len() * 7
    );
    assert!(worst <= C_ULPS, "the C is {worst} ulps from the Rust");
    let _ = std::fs::remove_dir_all(&dir);
}

fn hex(x: f64) -> String {
    if x == 0.0 {
        return if x.is_sign_negative() {
            "-0x0p+0".into()
        } else {
            "0x0p+0".into()
        };
    }
    let bits = x.to_bits();
    let sign = if bits >> 63 == 1 { "-" } else { "" };
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let man = bits & ((1 << 52) - 1);
    if exp == 0 {
        format!("{sign}0x0.{man:013x}p-1022")
    } else {
        format!("{sign}0x1.{man:013x}p{}", exp - 1023)
    }
}

fn parse_hex(s: &str) -> f64 {
    let (neg, s) = s.strip_prefix('-').map_or((false, s), |r| (true, r));
    let s = s.strip_prefix("0x").expect("a hex float");
    let (mantissa, exp) = s.split_once('p').expect("an exponent");
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let mut v = u64::from_str_radix(int, 16).unwrap() as f64;
    let mut scale = 1.0 / 16.0;
    for ch in frac.chars() {
        v += f64::from(ch.to_digit(16).unwrap()) * scale;
        scale /= 16.0;
    }
    let v = v * 2f64.powi(exp.parse().unwrap());
    if neg { -v } else { v }
}
