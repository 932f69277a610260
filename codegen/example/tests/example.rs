//! The generated attitude law equals its body run as generic Rust, and its Jacobian the body
//! over dual numbers at `R exp(ε e_j)` (the library's exponential).
#![allow(clippy::needless_range_loop)] // Jacobian columns are indexed by direction

#[path = "../src/attitude.rs"]
mod attitude;

use attitude::{AttitudeArgs, AttitudeLaw};
use kirchhoff_codegen::{Body, StoreArguments};
use kirchhoff_lie::nalgebra::Vector3;
use kirchhoff_lie::{Dual, LieGroup, SO3, Twist};

#[test]
fn generated_attitude_law_equals_its_body() {
    let a = AttitudeArgs {
        r: SO3::exp(&Twist(Vector3::new(0.3, -1.2, 2.0))),
        omega: Vector3::new(0.1, 0.2, -0.3),
        r_d: SO3::exp(&Twist(Vector3::new(-0.5, 0.4, 0.1))),
        k: Vector3::new(4.0, 5.0, 6.0),
        k_w: 1.5,
    };
    // README: call
    use kirchhoff_codegen_example::f64::{attitude_law, attitude_law_jacobian};
    let args = kirchhoff_codegen_example::f64::AttitudeArgs {
        r: a.r.to_quaternion().coords.into(),
        omega: a.omega.into(),
        r_d: a.r_d.to_quaternion().coords.into(),
        k: a.k.into(),
        k_w: a.k_w,
    };
    let tau = attitude_law(&args);
    let (tau2, jacobian) = attitude_law_jacobian(&args);
    // README: end
    let traced = kirchhoff_codegen::trace_all(&attitude::functions()).unwrap();
    assert_eq!(
        traced[1].outputs[1].0,
        kirchhoff_codegen::Shape::Matrix(3, 6)
    );
    assert_eq!(args.to_storage().to_vec(), a.storage());
    let want = AttitudeLaw::eval(&a);
    for i in 0..3 {
        assert!((tau[i] - want[i]).abs() < 1e-14 && (tau2[i] - want[i]).abs() < 1e-14);
    }
    let c = Dual::constant;
    for j in 0..6 {
        let mut d = AttitudeArgs {
            r: SO3::from_matrix_unchecked(a.r.matrix().map(c)),
            omega: a.omega.map(c),
            r_d: SO3::from_matrix_unchecked(a.r_d.matrix().map(c)),
            k: a.k.map(c),
            k_w: c(a.k_w),
        };
        if j < 3 {
            let e =
                Twist::<Dual<f64>, 3>::from_fn(
                    |i| if i == j { Dual::new(0.0, 1.0) } else { c(0.0) },
                );
            d.r = d.r.compose(&SO3::exp(&e));
        } else {
            d.omega[j - 3].du = 1.0;
        }
        let col = AttitudeLaw::eval(&d);
        for i in 0..3 {
            assert!((jacobian[i][j] - col[i].du).abs() < 1e-13, "({i}, {j})");
        }
    }
}

/// The build script wrote the C header and source too, named after the set.
#[test]
fn the_build_script_writes_the_c_files() {
    let h = include_str!(concat!(env!("OUT_DIR"), "/attitude_f32.h"));
    assert!(h.contains("#ifndef ATTITUDE_F32_H"), "{h}");
    assert!(h.contains("void attitude_f32_attitude_law("), "{h}");
    assert!(
        h.contains("Declared in `kirchhoff-codegen-example, src/attitude.rs`"),
        "{h}"
    );
    let c = include_str!(concat!(env!("OUT_DIR"), "/attitude_f32.c"));
    assert!(c.contains("#include \"attitude_f32.h\""), "{c}");
}
