//! Bodies over `Real`: the groups' `exp`, `log`, their Jacobians and inverses, traced with
//! their branches (the series switch points, the half-turn of `log`, the large-angle and
//! finiteness fallbacks) and compared with the generic `f64` code to the bit, on both sides of
//! every switch point, at `0`, at `π`, around `2π` and at random points; and their Jacobians
//! across each switch against dual numbers.

use kirchhoff_codegen::kirchhoff_lie::nalgebra::{
    Matrix2, Matrix3, Matrix4, Matrix6, Vector3, Vector6,
};
use kirchhoff_codegen::kirchhoff_lie::{Dual, LieGroup, LieJacobians, SE2, SE3, SO2, SO3, Twist};
use kirchhoff_codegen::types::{Vector1, Vector2};
use kirchhoff_codegen::{Error, Function, Kind, Real, RealBody, Traced, arguments};

arguments! {
    /// A tangent vector of SO(3).
    pub struct Rot {
        /// `ω` (rad).
        w: Vector3,
    }
}
arguments! {
    /// A tangent vector of SE(3), rotation first.
    pub struct Pose {
        /// `(ω, v)`.
        u: Vector6,
    }
}
arguments! {
    /// A rotation.
    pub struct Attitude {
        /// `R`.
        r: SO3,
    }
}
arguments! {
    /// A pose.
    pub struct Placement {
        /// `Q`.
        q: SE3,
    }
}
arguments! {
    /// A tangent vector of SO(2).
    pub struct Angle {
        /// `θ`.
        w: Vector1,
    }
}
arguments! {
    /// A tangent vector of SE(2), rotation first.
    pub struct Planar {
        /// `(ω, v₁, v₂)`.
        u: Vector3,
    }
}
arguments! {
    /// A planar pose.
    pub struct PlanarPose {
        /// `Q`.
        q: SE2,
    }
}
arguments! {
    /// A planar rotation.
    pub struct Heading {
        /// `R`.
        r: SO2,
    }
}

macro_rules! body {
    ($name:ident, $args:ident, $out:ty, |$a:ident| $e:expr) => {
        struct $name;
        impl RealBody for $name {
            type Args<S: Real> = $args<S>;
            type Output<S: Real> = $out;
            fn eval<S: Real>($a: &$args<S>) -> $out {
                $e
            }
        }
    };
}

body!(So3Exp, Rot, Matrix3<S>, |a| *SO3::exp(&Twist(a.w)).matrix());
body!(So3Jl, Rot, Matrix3<S>, |a| SO3::left_jacobian(&Twist(a.w)));
body!(So3Jr, Rot, Matrix3<S>, |a| SO3::right_jacobian(&Twist(a.w)));
body!(So3JlInv, Rot, Matrix3<S>, |a| SO3::left_jacobian_inverse(
    &Twist(a.w)
));
body!(So3JrInv, Rot, Matrix3<S>, |a| SO3::right_jacobian_inverse(
    &Twist(a.w)
));
body!(So3Log, Attitude, Vector3<S>, |a| a.r.log().0);
body!(Se3Exp, Pose, Matrix4<S>, |a| SE3::exp(&Twist(a.u))
    .to_homogeneous());
body!(Se3Jl, Pose, Matrix6<S>, |a| SE3::left_jacobian(&Twist(a.u)));
body!(Se3JlInv, Pose, Matrix6<S>, |a| SE3::left_jacobian_inverse(
    &Twist(a.u)
));
body!(Se3JrInv, Pose, Matrix6<S>, |a| SE3::right_jacobian_inverse(
    &Twist(a.u)
));
body!(Se3Log, Placement, Vector6<S>, |a| a.q.log().0);
body!(So2Exp, Angle, Matrix2<S>, |a| SO2::exp(&Twist(a.w))
    .matrix());
body!(So2Log, Heading, Vector1<S>, |a| a.r.log().0);
body!(Se2Exp, Planar, Matrix3<S>, |a| SE2::exp(&Twist(a.u))
    .to_homogeneous());
body!(Se2Jl, Planar, Matrix3<S>, |a| SE2::left_jacobian(&Twist(
    a.u
)));
body!(
    Se2JlInv,
    Planar,
    Matrix3<S>,
    |a| SE2::left_jacobian_inverse(&Twist(a.u))
);
body!(Se2Log, PlanarPose, Vector3<S>, |a| a.q.log().0);

/// The rotation angles that matter: zero, both sides of every switch point of the series
/// (`θ² = EPS_ROOT[3]`, `EPS_ROOT[5]`, `1`), around π and 2π, large, and a spread.
fn angles() -> Vec<f64> {
    let roots = <f64 as Real>::EPS_ROOT;
    let mut v = vec![0.0, 1e-300, 1e-160, 1e-20, 1e-9, 1e-5, 0.3, 1.0, 2.0, 3.0];
    for switch_sq in [roots[3], roots[5], 1.0, roots[3] * roots[3], roots[1]] {
        let t = switch_sq.sqrt();
        for f in [1.0 - 1e-9, 1.0 - 1e-15, 1.0, 1.0 + 1e-15, 1.0 + 1e-9] {
            v.push(t * f);
        }
        v.push(f64::from_bits(t.to_bits() - 1));
        v.push(f64::from_bits(t.to_bits() + 1));
    }
    let pi = std::f64::consts::PI;
    for t in [
        pi,
        pi - 1e-12,
        pi - 1e-6,
        pi + 1e-9,
        2.0 * pi,
        2.0 * pi - 1e-9,
        4.0 * pi,
        10.0,
        1e3,
    ] {
        v.push(t);
    }
    v
}

/// Axes: along each coordinate, and two oblique ones.
fn axes() -> Vec<Vector3<f64>> {
    vec![
        Vector3::x(),
        Vector3::y(),
        -Vector3::z(),
        Vector3::new(0.6, -0.48, 0.64),
        Vector3::new(-0.2, 0.9, 0.3).normalize(),
    ]
}

fn trace(f: Function) -> Traced {
    let name = f.name().to_string();
    f.trace().unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Every output entry of the traced graph equals the generic code's, bit for bit.
fn same_bits(t: &Traced, entries: &[f64], generic: &[f64], at: &str) {
    let traced = &t.evaluate(entries)[0];
    assert_eq!(traced.len(), generic.len());
    for (k, (a, b)) in traced.iter().zip(generic).enumerate() {
        assert!(
            a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
            "{}: entry {k} at {at}: traced {a:e}, generic {b:e}",
            t.name
        );
    }
}

#[test]
fn so3_exp_log_and_jacobians_are_the_generic_code_on_every_path() {
    let exp = trace(Function::real::<So3Exp>("so3_exp", ""));
    let log = trace(Function::real::<So3Log>("so3_log", ""));
    let jacobians = [
        (
            trace(Function::real::<So3Jl>("so3_jl", "")),
            SO3::<f64>::left_jacobian as fn(&Twist<f64, 3>) -> Matrix3<f64>,
        ),
        (
            trace(Function::real::<So3Jr>("so3_jr", "")),
            SO3::<f64>::right_jacobian,
        ),
        (
            trace(Function::real::<So3JlInv>("so3_jl_inv", "")),
            SO3::<f64>::left_jacobian_inverse,
        ),
        (
            trace(Function::real::<So3JrInv>("so3_jr_inv", "")),
            SO3::<f64>::right_jacobian_inverse,
        ),
    ];
    assert!(
        exp.ops().cmp > 0 && log.ops().cmp > 0,
        "the branches are traced"
    );
    for theta in angles() {
        for axis in axes() {
            let w = axis * theta;
            let at = format!("ω = {theta:e} {axis:?}");
            let generic = SO3::exp(&Twist(w));
            same_bits(
                &exp,
                w.as_slice(),
                generic.matrix().transpose().as_slice(),
                &at,
            );
            for (t, f) in &jacobians {
                same_bits(t, w.as_slice(), f(&Twist(w)).transpose().as_slice(), &at);
            }
            // log of the rotation, read from its stored quaternion as the generated code does
            let q = generic.to_quaternion();
            let stored = [q.coords[0], q.coords[1], q.coords[2], q.coords[3]];
            let r = <SO3<f64> as Kind<f64>>::read(&stored);
            same_bits(&log, &stored, r.log().0.as_slice(), &at);
        }
    }
    // the half-turns of log: w = 0 exactly, and w of either sign
    for stored in [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.6, 0.8, 0.0],
        [0.0, 0.6, 0.8, -1e-17],
        [0.0, 0.6, 0.8, 1e-17],
    ] {
        let r = <SO3<f64> as Kind<f64>>::read(&stored);
        same_bits(
            &log,
            &stored,
            r.log().0.as_slice(),
            &format!("q = {stored:?}"),
        );
    }
}

#[test]
fn se3_exp_log_and_jacobians_are_the_generic_code_on_every_path() {
    let exp = trace(Function::real::<Se3Exp>("se3_exp", ""));
    let log = trace(Function::real::<Se3Log>("se3_log", ""));
    let jl = trace(Function::real::<Se3Jl>("se3_jl", ""));
    let jl_inv = trace(Function::real::<Se3JlInv>("se3_jl_inv", ""));
    let jr_inv = trace(Function::real::<Se3JrInv>("se3_jr_inv", ""));
    for theta in angles() {
        for axis in axes() {
            for v in [
                Vector3::zeros(),
                Vector3::new(0.3, -1.0, 2.0),
                Vector3::new(1e3, 0.0, -1e-3),
            ] {
                let u = Vector6::new(
                    axis.x * theta,
                    axis.y * theta,
                    axis.z * theta,
                    v.x,
                    v.y,
                    v.z,
                );
                let at = format!("u = {u:?}");
                let g = SE3::exp(&Twist(u));
                same_bits(
                    &exp,
                    u.as_slice(),
                    g.to_homogeneous().transpose().as_slice(),
                    &at,
                );
                same_bits(
                    &jl,
                    u.as_slice(),
                    SE3::left_jacobian(&Twist(u)).transpose().as_slice(),
                    &at,
                );
                same_bits(
                    &jl_inv,
                    u.as_slice(),
                    SE3::left_jacobian_inverse(&Twist(u)).transpose().as_slice(),
                    &at,
                );
                same_bits(
                    &jr_inv,
                    u.as_slice(),
                    SE3::right_jacobian_inverse(&Twist(u))
                        .transpose()
                        .as_slice(),
                    &at,
                );
                let mut stored = [0.0; 7];
                let q = g.rotation.to_quaternion();
                stored[..4].copy_from_slice(&[q.coords[0], q.coords[1], q.coords[2], q.coords[3]]);
                stored[4..].copy_from_slice(g.translation.as_slice());
                let back = <SE3<f64> as Kind<f64>>::read(&stored);
                same_bits(&log, &stored, back.log().0.as_slice(), &at);
            }
        }
    }
}

#[test]
fn so2_and_se2_are_the_generic_code_on_every_path() {
    let so2_exp = trace(Function::real::<So2Exp>("so2_exp", ""));
    let so2_log = trace(Function::real::<So2Log>("so2_log", ""));
    let se2_exp = trace(Function::real::<Se2Exp>("se2_exp", ""));
    let se2_jl = trace(Function::real::<Se2Jl>("se2_jl", ""));
    let se2_jl_inv = trace(Function::real::<Se2JlInv>("se2_jl_inv", ""));
    let se2_log = trace(Function::real::<Se2Log>("se2_log", ""));
    for theta in angles() {
        for sign in [1.0, -1.0] {
            let w = sign * theta;
            let at = format!("θ = {w:e}");
            let r = SO2::exp(&Twist(Vector1::new(w)));
            same_bits(&so2_exp, &[w], r.matrix().transpose().as_slice(), &at);
            let mut stored = Vec::new();
            <SO2<f64> as kirchhoff_codegen::Store<f64>>::store(&r, &mut stored);
            same_bits(
                &so2_log,
                &stored,
                <SO2<f64> as Kind<f64>>::read(&stored).log().0.as_slice(),
                &at,
            );
            for v in [Vector2::zeros(), Vector2::new(0.5, -2.0)] {
                let u = Vector3::new(w, v.x, v.y);
                let g = SE2::exp(&Twist(u));
                same_bits(
                    &se2_exp,
                    u.as_slice(),
                    g.to_homogeneous().transpose().as_slice(),
                    &at,
                );
                same_bits(
                    &se2_jl,
                    u.as_slice(),
                    SE2::left_jacobian(&Twist(u)).transpose().as_slice(),
                    &at,
                );
                same_bits(
                    &se2_jl_inv,
                    u.as_slice(),
                    SE2::left_jacobian_inverse(&Twist(u)).transpose().as_slice(),
                    &at,
                );
                let mut stored = Vec::new();
                <SE2<f64> as kirchhoff_codegen::Store<f64>>::store(&g, &mut stored);
                same_bits(
                    &se2_log,
                    &stored,
                    <SE2<f64> as Kind<f64>>::read(&stored).log().0.as_slice(),
                    &at,
                );
            }
        }
    }
}

/// The Jacobian of a branching body, across each switch point: each side's derivative is the
/// dual numbers' on that side (the generic code over `Dual<f64>`), to the bit.
#[test]
fn jacobians_across_a_switch_are_the_dual_numbers_on_each_side() {
    let e = trace(Function::real::<So3Exp>("so3_exp", "").jacobian(&["w"]));
    for theta in angles() {
        let axis = Vector3::new(0.6, -0.48, 0.64);
        let w = axis * theta;
        // exp: the columns are ∂/∂ωⱼ of the matrix entries (row-major)
        let out = &e.evaluate(w.as_slice())[1];
        for j in 0..3 {
            let mut d = w.map(Dual::constant);
            d[j].du = 1.0;
            let m = SO3::exp(&Twist(d)).matrix().transpose();
            for (r, x) in m.iter().enumerate() {
                let a = out[r * 3 + j];
                assert!(
                    a.to_bits() == x.du.to_bits() || (a.is_nan() && x.du.is_nan()),
                    "∂exp/∂ω{j} entry {r} at θ = {theta:e}: {a:e} vs {:e}",
                    x.du
                );
            }
        }
    }
}

/// What cannot be traced is refused, naming the function, the argument and the operation.
#[test]
fn to_f64_of_a_traced_value_is_refused_by_name() {
    body!(Printing, Rot, Vector3<S>, |a| {
        let _ = a.w[0].to_f64();
        a.w
    });
    let e = Function::real::<Printing>("printing", "")
        .trace()
        .unwrap_err();
    assert!(
        matches!(&e, Error::Untraceable { operation: "to_f64", arguments, .. } if arguments == &["w"]),
        "{e:?}"
    );
    assert!(
        e.to_string()
            .contains("printing: the body calls `to_f64` on a value depending on `w`"),
        "{e}"
    );
}

/// The f32 angles that matter: both sides of f32's switch points, 0, π, 2π.
fn angles_f32() -> Vec<f32> {
    let roots = <f32 as Real>::EPS_ROOT;
    let mut v = vec![0.0f32, 1e-30, 1e-10, 1e-4, 0.3, 1.0, 2.0, 3.0];
    for switch_sq in [roots[3], roots[5], 1.0, roots[3] * roots[3], roots[1]] {
        let t = (switch_sq as f32).sqrt();
        for bits in [
            t.to_bits() - 2,
            t.to_bits() - 1,
            t.to_bits(),
            t.to_bits() + 1,
            t.to_bits() + 2,
        ] {
            v.push(f32::from_bits(bits));
        }
    }
    let pi = std::f32::consts::PI;
    v.extend([pi, pi - 1e-6, 2.0 * pi, 4.0 * pi, 10.0, 1e3]);
    v
}

fn same_bits_f32(t: &Traced, entries: &[f32], generic: &[f32], at: &str) {
    let traced = &t.evaluate_f32(entries)[0];
    for (k, (a, b)) in traced.iter().zip(generic).enumerate() {
        assert!(
            a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
            "{} (f32): entry {k} at {at}: traced {a:e}, generic {b:e}",
            t.name
        );
    }
}

/// The `f32` code is traced with `f32`'s switch points and constants: each path computes what
/// the generic `f32` code computes, to the bit.
#[test]
fn the_f32_code_is_the_generic_f32_code_on_every_path() {
    let exp = trace(Function::real::<So3Exp>("so3_exp", ""));
    let log = trace(Function::real::<So3Log>("so3_log", ""));
    let jl_inv = trace(Function::real::<So3JlInv>("so3_jl_inv", ""));
    let se3_exp = trace(Function::real::<Se3Exp>("se3_exp", ""));
    let se2_log = trace(Function::real::<Se2Log>("se2_log", ""));
    assert!(exp.single.is_some());
    for theta in angles_f32() {
        for axis in axes() {
            let axis = axis.map(|x| x as f32);
            let w = axis * theta;
            let at = format!("ω = {theta:e} {axis:?}");
            let g = SO3::exp(&Twist(w));
            same_bits_f32(&exp, w.as_slice(), g.matrix().transpose().as_slice(), &at);
            same_bits_f32(
                &jl_inv,
                w.as_slice(),
                SO3::left_jacobian_inverse(&Twist(w)).transpose().as_slice(),
                &at,
            );
            let q = g.to_quaternion();
            let stored = [q.coords[0], q.coords[1], q.coords[2], q.coords[3]];
            let r = <SO3<f32> as Kind<f32>>::read(&stored);
            same_bits_f32(&log, &stored, r.log().0.as_slice(), &at);
            let u = kirchhoff_codegen::kirchhoff_lie::nalgebra::Vector6::new(
                w.x, w.y, w.z, 0.5, -1.0, 2.0,
            );
            same_bits_f32(
                &se3_exp,
                u.as_slice(),
                SE3::exp(&Twist(u)).to_homogeneous().transpose().as_slice(),
                &at,
            );
            let p = SE2::exp(&Twist(Vector3::new(w.z, 0.5, -2.0)));
            let mut stored = Vec::new();
            <SE2<f32> as kirchhoff_codegen::Store<f32>>::store(&p, &mut stored);
            same_bits_f32(
                &se2_log,
                &stored,
                <SE2<f32> as Kind<f32>>::read(&stored).log().0.as_slice(),
                &at,
            );
        }
    }
}

/// A branch is an `if`/`else` on a named condition in Rust and in C, each side computing only
/// what it needs; the count is the worst path's, and every path is counted.
#[test]
fn branches_are_if_else_blocks_counted_per_path() {
    let f = || Function::real::<So3Exp>("so3_exp", "exp of a rotation vector.");
    let rust = kirchhoff_codegen::generate(&[f()], &[kirchhoff_codegen::emit::Precision::F64])
        .expect("generates");
    // the series switch: a named condition, then the two sides, the closed form's `sin` and
    // `sqrt` only on its own side
    let cond = rust
        .lines()
        .find(|l| l.trim_start().starts_with("let c") && l.contains(" < 0.000006055454452393344"))
        .unwrap_or_else(|| panic!("no named condition in\n{rust}"));
    let name = cond.trim_start()["let ".len()..].split(' ').next().unwrap();
    let at = rust.find(&format!("= if {name} {{")).expect("an if on it");
    let (before, after) = rust.split_at(at);
    assert!(
        !before.contains("libm::sin"),
        "sin computed before the branch:\n{rust}"
    );
    assert!(after.contains("} else {") && after.contains("libm::sin"));
    let t = trace(f());
    let paths = t.paths();
    assert_eq!(paths.worst.ops, t.ops(), "the count is the worst path's");
    assert!(paths.best.ops.total() < paths.worst.ops.total());
    assert!(paths.count() >= 3, "{paths:?}");
    assert_eq!(paths.totals.keys().last(), Some(&t.ops().total()));
    assert_eq!(paths.totals.keys().next(), Some(&paths.best.ops.total()));
    // the worst path is the closed form (the series is cheaper): it takes the condition's
    // `false` side
    assert!(paths.worst.taken.iter().any(|(_, side)| !side));
    let doc = format!(
        "{} on the worst path; {} on the cheapest; {} paths",
        t.ops(),
        paths.best.ops.total(),
        paths.count()
    );
    assert!(rust.contains(&doc), "{doc}\n{rust}");
    // C: the results declared, then assigned on each side
    let set = kirchhoff_codegen::Declarations::new("branchy", vec![f()]);
    let (_, c) =
        kirchhoff_codegen::export_c(&set, kirchhoff_codegen::emit::Precision::F64).expect("C");
    let cname = name.to_string();
    assert!(c.contains(&format!("const int {cname} = ")), "{c}");
    assert!(c.contains(&format!("if ({cname}) {{")), "{c}");
    assert!(c.contains("} else {"));
    assert!(c.contains(&doc), "{c}");
}
