//! The generated benchmark functions (Rust, with the rewrites exact for finite values) return
//! the generic code's values on both sides of every switch point they pass through (the log's
//! series and half-turn fold, the exp's series) and at random points, equal as numbers (the
//! sign of a zero aside), and so do their Jacobians, against the dual numbers on each side: equal
//! as numbers where the generator differentiates forward, as the dual numbers do, and within a
//! few ulps of the Jacobian's largest entry where it reads the Jacobian off backwards (reverse
//! mode, which sums the same terms in another order: the camera's two rows of 21 columns).

#[path = "../src/functions.rs"]
mod functions;

use functions::{ImuIntegration, QuatInterpolation, RollingShutterCamera};
use kirchhoff_codegen::kirchhoff_lie::nalgebra::{Quaternion, Vector3};
use kirchhoff_codegen::kirchhoff_lie::{Dual, Real, quaternion_exp, quaternion_mul};
use kirchhoff_codegen::{Arguments, Output, PerturbArguments, RealBody};
use kirchhoff_codegen_benchmarks::f64 as g;

/// The body's value and its Jacobian by dual numbers (rows in a rotation output's tangent),
/// at stored entries: the generic code the generated functions must agree with.
fn generic<B: RealBody>(x: &[f64], wrt: &[usize]) -> (Vec<f64>, Vec<f64>)
where
    B::Args<f64>: Arguments<f64>,
    B::Args<Dual<f64>>: PerturbArguments<f64>,
    B::Output<f64>: Output<f64>,
    B::Output<Dual<f64>>: Output<Dual<f64>>,
{
    let mut value = Vec::new();
    B::eval(&B::Args::<f64>::read(x)).entries(&mut value);
    let lifted: Vec<Dual<f64>> = x.iter().map(|v| Dual::constant(*v)).collect();
    let info = B::Args::<f64>::info();
    let mut columns = Vec::new();
    for &k in wrt {
        for j in 0..info.fields[k].dof {
            let mut e = Vec::new();
            B::eval(&B::Args::<Dual<f64>>::read(&lifted).perturb(k, j)).entries(&mut e);
            let (re, du): (Vec<f64>, Vec<f64>) = e.iter().map(|d| (d.re, d.du)).unzip();
            let mut rows = Vec::new();
            <B::Output<f64> as Output<f64>>::rows(&re, &du, &mut rows);
            columns.push(rows);
        }
    }
    let n = columns[0].len();
    let jac = (0..n)
        .flat_map(|r| columns.iter().map(move |c| c[r]))
        .collect();
    (value, jac)
}

/// Equal as numbers, entry by entry (`-0 == 0`; NaN where both are).
fn same(what: &str, at: &str, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len());
    for (k, (a, b)) in got.iter().zip(want).enumerate() {
        assert!(
            a == b || (a.is_nan() && b.is_nan()),
            "{what} entry {k} at {at}: {a:e} vs {b:e}"
        );
    }
}

/// Within `8 ε` of the largest entry of `want`, entry by entry.
fn close(what: &str, at: &str, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len());
    let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (k, (a, b)) in got.iter().zip(want).enumerate() {
        assert!(
            (a - b).abs() <= 8.0 * f64::EPSILON * scale,
            "{what} entry {k} at {at}: {a:e} vs {b:e} (scale {scale:e})"
        );
    }
}

fn q(v: [f64; 4]) -> [f64; 4] {
    let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    v.map(|x| x / n)
}

fn rotate(a: [f64; 4], w: Vector3<f64>) -> [f64; 4] {
    let r = quaternion_mul(
        &Quaternion::new(a[3], a[0], a[1], a[2]),
        &quaternion_exp(&w),
    );
    [r.coords[0], r.coords[1], r.coords[2], r.coords[3]]
}

/// Rotation angles on both sides of the switch points of `quaternion_log` (`|v|/w` at
/// `EPS_ROOT[3]`: the angle `2 EPS_ROOT[3]`) and of `quaternion_exp` (`θ/2` at `EPS_ROOT[5]` and
/// `EPS_ROOT[7]`), at 0, near and at π, and spread.
fn angles() -> Vec<f64> {
    let r = <f64 as Real>::EPS_ROOT;
    let mut v = vec![0.0, 1e-12, 1e-6, 0.3, 1.0, 2.5, std::f64::consts::PI - 1e-6];
    for s in [2.0 * r[3], 2.0 * r[5], 2.0 * r[7]] {
        v.extend([s * (1.0 - 1e-9), s, s * (1.0 + 1e-9)]);
    }
    v
}

#[test]
fn quat_interpolation_is_the_generic_code_on_every_path() {
    // the declarations the build script generated from
    let names: Vec<String> = functions::functions()
        .iter()
        .map(|f| f.name().into())
        .collect();
    assert_eq!(
        names,
        [
            "quat_interpolation",
            "imu_integration",
            "rolling_shutter_camera"
        ]
    );
    let axis = Vector3::new(0.6, -0.48, 0.64);
    let q0 = q([0.1, 0.2, -0.3, 0.9]);
    let mut n = 0;
    for &angle in &angles() {
        let q1 = rotate(q0, axis * angle);
        // α = 0, 1, and the α that puts α·angle on each exp switch's sides
        let mut alphas = vec![0.0, 0.3, 1.0];
        for &t in &angles() {
            if angle > 0.0 && t < angle {
                alphas.push(t / angle);
            }
        }
        for alpha in alphas {
            let x: Vec<f64> = [&q0[..], &q1[..], &[alpha]].concat();
            let (value, jac) = generic::<QuatInterpolation>(&x, &[0, 1]);
            let (v, d) =
                g::quat_interpolation(&g::QuatArgs::from_storage(&x.clone().try_into().unwrap()));
            let at = format!("angle {angle:e}, alpha {alpha}");
            same("value", &at, &v, &value);
            same("jacobian", &at, d.as_flattened(), &jac);
            n += 1;
        }
    }
    assert!(n > 100);
}

#[test]
fn imu_integration_is_the_generic_code_on_every_path() {
    let axis = Vector3::new(-0.2, 0.9, 0.3).normalize();
    let bias = [0.01, -0.02, 0.005];
    for &angle in &angles() {
        let dt = 0.005;
        let w = axis * (angle / dt) + Vector3::from(bias);
        let x: Vec<f64> = [
            &q([0.3, -0.1, 0.2, 0.9])[..],
            &[0.5, -0.2, 0.1, 0.3, 0.2, -0.1],
            &bias,
            &[0.02, -0.01, 0.03],
            w.as_slice(),
            &[0.4, -0.3, 9.8],
            &[dt],
        ]
        .concat();
        let (value, jac) = generic::<ImuIntegration>(&x, &[0, 1, 2, 3, 4, 5, 6]);
        let (v, d) = g::imu_integration(&g::ImuArgs::from_storage(&x.clone().try_into().unwrap()));
        let at = format!("angle {angle:e}");
        same("value", &at, &v, &value);
        same("jacobian", &at, d.as_flattened(), &jac);
    }
}

#[test]
fn rolling_shutter_camera_is_the_generic_code_on_every_path() {
    let axis = Vector3::new(0.6, -0.48, 0.64);
    for &angle in &angles() {
        let t = 0.01;
        let w = axis * (angle / t);
        let x: Vec<f64> = [
            &q([0.1, 0.2, -0.3, 0.9])[..],
            &[1.0, 2.0, 0.5],
            &q([-0.2, 0.5, 0.1, 0.8]),
            &[0.05, 0.0, 0.02],
            w.as_slice(),
            &[1.0, 0.5, 0.0],
            &[3.0, 1.0, 8.0],
            &[t],
            &[420.0, 410.0, 320.0, 240.0, 0.05, 0.01, 0.001, 0.001, -0.001],
        ]
        .concat();
        let (value, jac) = generic::<RollingShutterCamera>(&x, &[0, 1, 2, 3, 4, 5, 6]);
        let (v, d) =
            g::rolling_shutter_camera(&g::CameraArgs::from_storage(&x.clone().try_into().unwrap()));
        let at = format!("angle {angle:e}");
        same("value", &at, &v, &value);
        close("jacobian", &at, d.as_flattened(), &jac);
    }
}
