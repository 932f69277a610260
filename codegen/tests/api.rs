//! The public generator API: every kind's storage round trip, group Jacobians against the
//! library's own exponential over dual numbers, and the generation-time errors (each names the
//! function and the argument, none panics).

use kirchhoff_codegen::types::*;
use kirchhoff_codegen::{
    Affine, Arguments, Body, Error, Function, Precision, Scalar, StoreArguments, arguments,
    generate,
};
use kirchhoff_lie::{Dual, LieGroup, Momentum, Twist};
use proptest::prelude::*;

arguments! {
    /// Everything the tests need.
    pub struct Pair {
        /// A vector `a`.
        a: Vector3,
        /// A vector `b`.
        b: Vector3,
        /// A rotation `r`.
        r: SO3,
        /// A scalar `k`.
        k: Scalar,
    }
}

arguments! {
    /// Another struct.
    pub struct Other {
        /// A vector `a`.
        a: Vector3,
    }
}

mod again {
    use kirchhoff_codegen::arguments;
    arguments! {
        /// A struct with the name of another and other fields.
        pub struct Other {
            /// A scalar `z`.
            z: Scalar,
        }
    }
    /// `z`.
    pub struct Z;
    impl kirchhoff_codegen::Body for Z {
        type Args<S: kirchhoff_codegen::Scalar> = Other<S>;
        type Output<S: kirchhoff_codegen::Scalar> = S;
        fn eval<S: kirchhoff_codegen::Scalar>(a: &Other<S>) -> S {
            a.z
        }
    }
}

macro_rules! body {
    ($name:ident, $args:ident, $out:ident, |$a:ident| $e:expr) => {
        struct $name;
        impl Body for $name {
            type Args<S: Scalar> = $args<S>;
            type Output<S: Scalar> = $out<S>;
            #[allow(unreachable_code, clippy::diverging_sub_expression)]
            fn eval<S: Scalar>($a: &$args<S>) -> $out<S> {
                $e
            }
        }
    };
}

body!(Rotated, Pair, Vector3, |a| a.r.act(&a.a) * a.k);
body!(Branch, Pair, Vector3, |a| if a.a == a.b {
    a.a
} else {
    a.b
});
body!(
    IsZero,
    Pair,
    Vector3,
    |a| if num_traits::Zero::is_zero(&a.k) {
        a.a
    } else {
        a.b
    }
);
body!(DivZero, Pair, Vector3, |a| a.b / S::zero());
body!(Infinite, Pair, Vector3, |a| a.a
    * S::from_f64(f64::INFINITY));
body!(Panics, Pair, Vector3, |a| Vector3::new(
    a.a[7], a.a.x, a.a.y
));
body!(Quadratic, Pair, Vector3, |a| a.a * a.a.dot(&a.b));
body!(OtherBody, Other, Vector3, |a| a.a);

impl Affine for Quadratic {
    fn expansion_point<S: Scalar>(a: &Pair<S>) -> Pair<S> {
        *a
    }
}
impl Affine for Rotated {
    fn expansion_point<S: Scalar>(a: &Pair<S>) -> Pair<S> {
        Pair {
            a: Vector3::zeros(),
            ..*a
        }
    }
}

/// `cases` random `Pair`s.
fn pair() -> impl Strategy<Value = Pair<f64>> {
    (
        proptest::array::uniform3(-2.0..2.0f64),
        proptest::array::uniform3(-2.0..2.0f64),
        kirchhoff_proofs::strategies::rotation(),
        0.1..3.0f64,
    )
        .prop_map(|(a, b, r, k)| Pair {
            a: Vector3::from(a),
            b: Vector3::from(b),
            r,
            k,
        })
}

proptest! {
    /// Every kind reads back what it stores.
    #[test]
    fn storage_round_trips(p in pair(), x in kirchhoff_proofs::strategies::state(), angle in -3.2..3.2f64) {
        let back = Pair::read(&p.storage());
        prop_assert_eq!(back.a, p.a);
        prop_assert_eq!(back.k, p.k);
        prop_assert!((back.r.matrix() - p.r.matrix()).abs().max() < 1e-14, "a few ulps");
        let mut s = Vec::new();
        kirchhoff_codegen::Store::store(&x, &mut s);
        prop_assert_eq!(s.len(), 13);
        let y: SE3Cotangent<f64> = kirchhoff_codegen::Kind::read(&s);
        prop_assert!((y.q.rotation.matrix() - x.q.rotation.matrix()).abs().max() < 1e-14, "a few ulps");
        prop_assert_eq!(y.p, x.p);
        let q = SE2::new(SO2::from_angle(angle), Vector2::new(1.0, -2.0));
        let mut s = Vec::new();
        kirchhoff_codegen::Store::store(&q, &mut s);
        let r: SE2<f64> = kirchhoff_codegen::Kind::read(&s);
        prop_assert_eq!(r, q);
    }

    /// The Jacobian with respect to a rotation is on its tangent, right perturbation: each
    /// column equals the dual part of the body at `R exp(ε e_j)`, with `exp` the library's own
    /// over dual numbers (not the generator's perturbation); the plain columns are the entries.
    #[test]
    fn rotation_jacobian_is_the_right_perturbation(p in pair()) {
        let t = Function::new::<Rotated>("rotated", "`k R a`.").jacobian(&["r", "a", "k"]).trace().unwrap();
        let out = t.evaluate(&p.storage());
        let (value, jac) = (&out[0], &out[1]);
        let want = p.r.act(&p.a) * p.k;
        for i in 0..3 {
            prop_assert!((value[i] - want[i]).abs() < 1e-14);
        }
        let c = Dual::constant;
        let r = SO3::from_matrix_unchecked(p.r.matrix().map(c));
        for j in 0..7 {
            let mut a = p.a.map(c);
            let mut k = c(p.k);
            let mut rj = r;
            if j < 3 {
                let e = Twist::<Dual<f64>, 3>::from_fn(|i| if i == j { Dual::new(0.0, 1.0) } else { c(0.0) });
                rj = r.compose(&SO3::exp(&e));
            } else if j < 6 {
                a[j - 3].du = 1.0;
            } else {
                k.du = 1.0;
            }
            let d = rj.act(&a) * k;
            for i in 0..3 {
                prop_assert!((jac[i * 7 + j] - d[i].du).abs() < 1e-13, "column {}", j);
            }
        }
    }
}

fn err(f: Function) -> Error {
    match f.trace() {
        Err(e) => e,
        Ok(_) => panic!("{} generated", f.name()),
    }
}

/// The message names the function and every argument given.
fn names(e: &Error, function: &str, args: &[&str]) {
    let m = e.to_string();
    assert!(m.starts_with(function), "{m}");
    for a in args {
        assert!(m.contains(&format!("`{a}`")), "{m} should name `{a}`");
    }
}

#[test]
fn a_branch_on_a_traced_value_is_refused() {
    let e = err(Function::new::<Branch>("branchy", ""));
    assert!(
        matches!(
            e,
            Error::SymbolicBranch {
                operation: "==",
                ..
            }
        ),
        "{e:?}"
    );
    names(&e, "branchy", &["a", "b"]);
    let e = err(Function::new::<IsZero>("zero_test", ""));
    assert!(
        matches!(
            e,
            Error::SymbolicBranch {
                operation: "is_zero",
                ..
            }
        ),
        "{e:?}"
    );
    names(&e, "zero_test", &["k"]);
}

#[test]
fn a_division_by_zero_and_a_non_finite_constant_are_refused() {
    let e = err(Function::new::<DivZero>("divides", ""));
    assert!(matches!(e, Error::DivisionByZero { .. }), "{e:?}");
    names(&e, "divides", &["b"]);
    assert!(!e.to_string().contains("`a`"), "{e}");
    let e = err(Function::new::<Infinite>("infinite", ""));
    assert!(matches!(e, Error::NonFinite { .. }), "{e:?}");
    names(&e, "infinite", &[]);
}

#[test]
fn a_panicking_body_is_an_error() {
    let e = err(Function::new::<Panics>("out_of_bounds", ""));
    assert!(matches!(e, Error::Panicked { .. }), "{e:?}");
    assert!(e.to_string().contains("index"), "{e}");
}

#[test]
fn jacobian_requests_are_checked() {
    let e = err(Function::new::<Rotated>("f", "").jacobian(&["a", "c"]));
    assert!(matches!(&e, Error::UnknownArgument { argument, .. } if argument == "c"));
    names(&e, "f", &["c", "a", "b", "r", "k"]);
    let e = err(Function::new::<Rotated>("f", "").jacobian(&["a", "a"]));
    assert!(matches!(e, Error::RepeatedArgument { .. }));
    names(&e, "f", &["a"]);
    let e = err(Function::new::<Rotated>("f", "").jacobian(&[]));
    assert!(matches!(e, Error::EmptyJacobian { .. }));
}

#[test]
fn affine_recomposition_is_checked() {
    // not affine in `a`: the Jacobian columns depend on it
    let e = err(Function::new::<Quadratic>("quadratic", "")
        .jacobian(&["a"])
        .affine::<Quadratic>(&["a"]));
    assert!(matches!(e, Error::NotAffine { .. }), "{e:?}");
    names(&e, "quadratic", &["a"]);
    // a group argument, or one the Jacobian does not cover
    let e = err(Function::new::<Rotated>("g", "")
        .jacobian(&["r", "a"])
        .affine::<Rotated>(&["r"]));
    assert!(e.to_string().contains("group"), "{e}");
    let e = err(Function::new::<Rotated>("g", "")
        .jacobian(&["r"])
        .affine::<Rotated>(&["a"]));
    assert!(matches!(e, Error::NotAffine { .. }), "{e:?}");
    // the legitimate use: `k R a` is affine in `a`, recomposed about `a = 0`, same values
    let p = Pair {
        a: Vector3::new(0.3, -1.0, 2.0),
        b: Vector3::zeros(),
        r: SO3::from_matrix_unchecked(kirchhoff_lie::nalgebra::Matrix3::identity()),
        k: 2.0,
    };
    let t = Function::new::<Rotated>("g", "")
        .jacobian(&["r", "a"])
        .affine::<Rotated>(&["a"])
        .trace()
        .unwrap();
    let v = &t.evaluate(&p.storage())[0];
    assert!((v[2] - 4.0).abs() < 1e-15, "{v:?}");
}

#[test]
fn names_and_forms_are_checked() {
    for bad in ["Type", "type", "t3", "out", "2x", "a-b"] {
        let e = err(Function::new::<Rotated>(bad, ""));
        assert!(matches!(e, Error::InvalidName { .. }), "{bad}: {e:?}");
    }
    let e = err(Function::new::<Rotated>("f", "")
        .jacobian(&["a"])
        .jacobian_form::<OtherBody>());
    assert!(matches!(e, Error::FormMismatch { .. }), "{e:?}");
    // two functions with one name, two different structs with one name
    let twice = [
        Function::new::<Rotated>("f", ""),
        Function::new::<Rotated>("f", ""),
    ];
    assert!(matches!(
        generate(&twice, &[Precision::F64]),
        Err(Error::Duplicate { .. })
    ));
    let clash = [
        Function::new::<OtherBody>("f", ""),
        Function::new::<again::Z>("g", ""),
    ];
    let e = generate(&clash, &[Precision::F64]).unwrap_err();
    assert!(e.to_string().contains("`Other`"), "{e}");
    // the same struct shared by two functions is emitted once
    let shared = [
        Function::new::<Rotated>("f", ""),
        Function::new::<Branch>("h", "").jacobian(&["k"]),
    ];
    // (the second fails: its body branches)
    assert!(generate(&shared, &[Precision::F64]).is_err());
    let code = generate(
        &[
            Function::new::<Rotated>("f", ""),
            Function::new::<Rotated>("h", ""),
        ],
        &[Precision::F64],
    )
    .unwrap();
    assert_eq!(code.matches("pub struct Pair").count(), 1);
}

#[test]
fn generated_docs_state_storage_and_jacobian_columns() {
    let code = generate(
        &[Function::new::<Rotated>("rotated", "`k R a`.").jacobian(&["r", "k"])],
        &[Precision::F64],
    )
    .unwrap();
    assert!(code.contains("unit quaternion `[x, y, z, w]`"), "{code}");
    assert!(
        code.contains("0-2: `r` (tangent, right perturbation), 3: `k`"),
        "{code}"
    );
    assert!(
        code.contains("pub fn rotated(args: &Pair) -> ([f64; 3], [[f64; 4]; 3])"),
        "{code}"
    );
    let _ = Momentum::<f64, 3>::zero();
}

arguments! {
    /// A vector `x` and a scalar `x_0`: the vector's first entry would be the local `x_0` too.
    pub struct Colliding {
        /// A vector.
        x: Vector3,
        /// A scalar.
        x_0: Scalar,
    }
}
body!(CollidingBody, Colliding, Vector3, |a| a.x * a.x_0);

arguments! {
    /// A field named as a C++ keyword.
    pub struct Cpp {
        /// `new`, a C++ keyword.
        new: Scalar,
    }
}
body!(CppBody, Cpp, Vector3, |a| Vector3::new(a.new, a.new, a.new));

/// Names that would compile in Rust but not in C or C++ (or shadow one another in the generated
/// code) are refused at generation time, naming the fields.
#[test]
fn colliding_locals_and_cpp_keywords_are_refused() {
    let e = err(Function::new::<CollidingBody>("f", ""));
    assert!(matches!(e, Error::NameCollision { .. }), "{e:?}");
    let text = e.to_string();
    assert!(text.contains("`x`") && text.contains("`x_0`"), "{text}");
    let e = err(Function::new::<CppBody>("f", ""));
    assert!(
        matches!(e, Error::InvalidName { ref name, .. } if name == "new"),
        "{e:?}"
    );
    for keyword in ["class", "template", "namespace", "this", "bool"] {
        let e = err(Function::new::<Rotated>(keyword, ""));
        assert!(matches!(e, Error::InvalidName { .. }), "{keyword}: {e:?}");
    }
}

/// A set's name gives the C files, the include guard and the symbol prefix, and its headers
/// say where the declarations are and how to regenerate them: two sets compile into one
/// program, from C and from C++.
#[test]
fn two_named_sets_live_in_one_c_program() {
    use kirchhoff_codegen::{Declarations, export, export_c};
    let first = Declarations::new("first_set", vec![Function::new::<Rotated>("rotate", "")])
        .origin("tests/api.rs: first")
        .regenerate("cargo test -p kirchhoff-codegen");
    let second = Declarations::new("second_set", vec![Function::new::<Rotated>("rotate", "")]);
    let dir = std::env::temp_dir().join(format!("kirchhoff-sets-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for set in [&first, &second] {
        let (h, c) = export_c(set, Precision::F64).unwrap();
        let stem = set.file_stem(Precision::F64);
        assert!(
            h.contains(&format!("#ifndef {}_H", stem.to_uppercase())),
            "{h}"
        );
        assert!(
            h.contains(&format!("void {}_f64_rotate(", set.name())),
            "{h}"
        );
        assert!(c.contains(&format!("#include \"{stem}.h\"")), "{c}");
        std::fs::write(dir.join(format!("{stem}.h")), h).unwrap();
        std::fs::write(dir.join(format!("{stem}.c")), c).unwrap();
    }
    let (h, _) = export_c(&first, Precision::F64).unwrap();
    assert!(h.contains("Declared in `tests/api.rs: first`"), "{h}");
    assert!(
        h.contains("regenerate with `cargo test -p kirchhoff-codegen`"),
        "{h}"
    );
    let rust = export(&first, Precision::F32).unwrap();
    assert!(rust.starts_with("//! `first_set` (f32)"), "{rust}");
    let main = "#include \"first_set_f64.h\"\n#include \"second_set_f64.h\"\n\
                int main(void) {\n    first_set_f64_pair a = {0};\n    \
                second_set_f64_pair b = {0};\n    double o[3], p[3];\n    \
                a.k = 1.0; b.k = 2.0;\n    first_set_f64_rotate(&a, o);\n    \
                second_set_f64_rotate(&b, p);\n    return (int)(o[0] + p[0]);\n}\n";
    std::fs::write(dir.join("main.c"), main).unwrap();
    std::fs::copy(dir.join("main.c"), dir.join("main.cpp")).unwrap();
    for (compiler, file, std) in [
        ("cc", "main.c", "-std=c99"),
        ("c++", "main.cpp", "-std=c++17"),
    ] {
        let mut cmd = std::process::Command::new(compiler);
        cmd.current_dir(&dir)
            .args([std, "-Wall", "-Werror", "-c"])
            .arg(file);
        let o = cmd.output().unwrap_or_else(|e| panic!("{compiler}: {e}"));
        assert!(
            o.status.success(),
            "{compiler}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        for set in ["first_set_f64.c", "second_set_f64.c"] {
            let lang = if compiler == "cc" { "c" } else { "c++" };
            let o = std::process::Command::new(compiler)
                .current_dir(&dir)
                .args([std, "-Wall", "-Werror", "-x", lang, "-c", set, "-o"])
                .arg(format!("{set}.{compiler}.o"))
                .output()
                .unwrap();
            assert!(
                o.status.success(),
                "{compiler} {set}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    // a set's name is checked like every other name
    let bad = Declarations::new("class", Vec::new());
    assert!(export_c(&bad, Precision::F64).is_err());
}

/// `build::write_c_in` (and `write_c`, into `OUT_DIR`) writes a set's headers and sources.
#[test]
fn a_build_script_writes_c() {
    use kirchhoff_codegen::{Declarations, build};
    let dir = std::env::temp_dir().join(format!("kirchhoff-out-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let set = Declarations::new("mine", vec![Function::new::<Rotated>("rotate", "")]);
    let paths = build::write_c_in(&dir, &set, &[Precision::F32, Precision::F64]);
    let names: Vec<String> = paths
        .unwrap()
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        ["mine_f32.h", "mine_f32.c", "mine_f64.h", "mine_f64.c"]
    );
    let h = std::fs::read_to_string(dir.join("mine_f32.h")).unwrap();
    assert!(h.contains("void mine_f32_rotate("), "{h}");
    let _ = std::fs::remove_dir_all(&dir);
}

arguments! {
    /// Eight numbers.
    pub struct Eight {
        /// `x`.
        x: SVector<8>,
    }
}

/// `x₀ x₁ ⋯ x₇`: one output, eight columns.
struct Product;
impl Body for Product {
    type Args<S: Scalar> = Eight<S>;
    type Output<S: Scalar> = S;
    fn eval<S: Scalar>(a: &Eight<S>) -> S {
        a.x.iter().fold(S::one(), |p, x| p * *x)
    }
}

/// A gradient is read off backwards: one pass with symbolic seeds, transposed, takes the
/// prefix and suffix products (about 3n operations) where a pass per column repeats the chain
/// (about n² / 2); the result is the product of the other entries.
#[test]
fn a_gradient_is_read_off_backwards() {
    let t = Function::new::<Product>("product", "The product.")
        .jacobian(&["x"])
        .trace()
        .unwrap();
    let ops = t.ops().total();
    // the value (7 products) and the gradient (19 in all, where one pass per column repeats
    // the products)
    assert!(ops <= 3 * 8, "{ops} operations");
    let x = [1.5, -2.0, 0.25, 3.0, -1.0, 0.5, 2.0, 1.25];
    let roots: Vec<_> = t
        .outputs
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    let got = t.graph.evaluate(&roots, &x);
    let all: f64 = x.iter().product();
    assert_eq!(got[0], all);
    for j in 0..8 {
        let others: f64 = (0..8).filter(|&i| i != j).map(|i| x[i]).product();
        assert!(
            (got[1 + j] - others).abs() <= 4.0 * f64::EPSILON * others.abs(),
            "∂/∂x{j}: {} vs {others}",
            got[1 + j]
        );
    }
}

/// `sinc(x₀) x₀ x₁ ⋯ x₇`, `sinc` by its series near 0: the other side holds `1/x₀`.
struct SincProduct;
impl kirchhoff_codegen::RealBody for SincProduct {
    type Args<S: kirchhoff_codegen::Real> = Eight<S>;
    type Output<S: kirchhoff_codegen::Real> = S;
    fn eval<S: kirchhoff_codegen::Real>(a: &Eight<S>) -> S {
        let x0 = a.x[0];
        let [s] = S::branch(|| {
            if x0 * x0 < S::from_f64(1e-30) {
                [S::one() - x0 * x0 / S::from_i32(6)]
            } else {
                [x0.sin() / x0]
            }
        });
        a.x.iter().fold(s, |p, x| p * *x)
    }
}

/// Read off backwards through a branch, each side's terms stay on its side: at `x₀ = 0` the
/// gradient is finite and is the dual numbers', though the other side's `1/x₀` is infinite.
#[test]
fn a_gradient_read_off_backwards_keeps_each_side_of_a_branch() {
    let t = Function::real::<SincProduct>("sinc_product", "The product.")
        .finite()
        .jacobian(&["x"])
        .trace()
        .unwrap();
    let roots: Vec<_> = t
        .outputs
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    for x0 in [0.0, 0.5] {
        let x = [x0, -2.0, 0.25, 3.0, -1.0, 0.5, 2.0, 1.25];
        let got = t.graph.evaluate(&roots, &x);
        for j in 0..8 {
            let lifted: Vec<Dual<f64>> = x
                .iter()
                .enumerate()
                .map(|(i, v)| Dual::new(*v, if i == j { 1.0 } else { 0.0 }))
                .collect();
            let want = <SincProduct as kirchhoff_codegen::RealBody>::eval(
                &Eight::<Dual<f64>>::read(&lifted),
            )
            .du;
            assert!(
                (got[1 + j] - want).abs() <= 4.0 * f64::EPSILON * want.abs(),
                "∂/∂x{j} at x₀ = {x0}: {} vs {want}",
                got[1 + j]
            );
        }
    }
}
