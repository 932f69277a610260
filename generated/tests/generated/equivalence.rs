//! Generated equals generic; Jacobians equal dual-number and finite-difference Jacobians.
#![allow(clippy::needless_range_loop)] // columns of a Jacobian are indexed by direction

use super::common::*;
use kirchhoff_dynamics::controller::SE3Tracker;
use kirchhoff_dynamics::model::LiePoisson;
use kirchhoff_dynamics::tracking_error::{Desired, equivariant_error};
use kirchhoff_generated_functions::perturb;
use kirchhoff_lie::nalgebra::Vector3;
use kirchhoff_lie::{LieGroup, SE3, SE3Cotangent, SO3, Scalar, Twist};
use proptest::prelude::*;

/// `(ω, R v, π̇, ṗ)` of the ideal closed loop, generic.
fn closed_loop<S: Scalar>(
    x: &SE3Cotangent<S>,
    d: &Desired<SE3<S>, 6>,
    t: &SE3Tracker<S>,
) -> Vec<S> {
    let w = t.control(x, d).wrench;
    let (u, pdot) = LiePoisson::<SE3<S>, 6>::new(t.inertia).lie_poisson(&x.p, &w);
    let (om, v) = u.split();
    om.iter()
        .copied()
        .chain(x.q.rotation.act(&v).iter().copied())
        .chain(pdot.0.iter().copied())
        .collect()
}

/// The state moved by `h` along coordinate `j` (rotation by `R exp(h e_j^×)`).
fn moved(x: &SE3Cotangent<f64>, j: usize, h: f64) -> SE3Cotangent<f64> {
    let mut y = *x;
    if j < 3 {
        let mut e = Vector3::zeros();
        e[j] = h;
        y.q.rotation = x.q.rotation.compose(&SO3::exp(&Twist(e)));
    } else if j < 6 {
        y.q.translation[j - 3] += h;
    } else {
        y.p.0[j - 6] += h;
    }
    y
}

proptest! {
    #[test]
    fn control_law_equals_generic(x in state(), d in desired(), t in tracker()) {
        let a = Args::new(&x, &d, &t);
        let generated = a.control_law();
        let generic = t.control(&x, &d).wrench;
        close(&generated, generic.0.as_slice(), 1e-13).map_err(TestCaseError::fail)?;
    }

    /// `q` and `-q` are the same rotation: flipping the sign of either quaternion (an estimator
    /// may deliver `w < 0`; the random rotations here come with `w ≥ 0`) changes no bit of any
    /// generated function, since `R` and `R_E` are quadratic in the quaternions and negation is
    /// exact.
    #[test]
    fn every_function_is_the_same_for_either_sign_of_each_quaternion(x in state(), d in desired(), t in tracker(), flip in 1usize..4) {
        let a = Args::new(&x, &d, &t);
        let b = a.with(|g| {
            if flip & 1 == 1 {
                g.q = g.q.map(|c| -c);
            }
            if flip & 2 == 2 {
                g.q_d = g.q_d.map(|c| -c);
            }
        });
        use kirchhoff_generated::f64 as g;
        prop_assert_eq!(a.control_law(), b.control_law());
        let all = |a: &Args| (
            a.control_law_jacobian(),
            g::lyapunov_gradient(&a.lyapunov()),
            g::lyapunov(&a.lyapunov()),
            g::closed_loop_jacobian(&a.tracking()),
            g::closed_loop(&a.tracking()),
        );
        prop_assert_eq!(all(&a), all(&b));
    }

    #[test]
    fn jacobians_equal_dual_numbers_and_finite_differences(x in state(), d in desired(), t in tracker()) {
        let a = Args::new(&x, &d, &t);
        let (u, jac) = a.control_law_jacobian();
        // the value here is recomposed from the Jacobian (u is affine in x, π, p); it, the
        // generated u and the generic one are each within the bounds of
        // `control_law_is_within_ulps_of_the_exact_value` (64, 32 and 64 ulps of the scale) of
        // the exact u. Two forms are not compared with each other: their errors add.
        let exact = a.exact_control_law();
        let generic = t.control(&x, &d).wrench;
        for (what, value, bound) in [
            ("recomposed u", &u[..], 64.0),
            ("generated u", &a.control_law()[..], 32.0),
            ("generic u", generic.0.as_slice(), 64.0),
        ] {
            let e = ulps_of_scale(value, &exact, f64::EPSILON);
            prop_assert!(e <= bound, "{what}: {e:.1} ulps of the exact u");
        }
        let (dd, dt) = (d.cast(), t.cast());
        let h = 1e-3;
        for j in 0..12 {
            let w = dt.control(&perturb(&x, j), &dd).wrench;
            let col: Vec<f64> = (0..6).map(|r| jac[r][j]).collect();
            let dual: Vec<f64> = w.0.iter().map(|v| v.du).collect();
            close(&col, &dual, 1e-12).map_err(|e| TestCaseError::fail(format!("column {j} vs dual: {e}")))?;
            let fd = derivative(|s| t.control(&moved(&x, j, s), &d).wrench.0.as_slice().to_vec(), h);
            close(&col, &fd, 1e-6).map_err(|e| TestCaseError::fail(format!("column {j} vs finite differences: {e}")))?;
        }
    }

    #[test]
    fn lyapunov_and_gradient(x in state(), d in desired(), t in tracker()) {
        let a = Args::new(&x, &d, &t);
        let l = kirchhoff_generated::f64::lyapunov(&a.lyapunov());
        let generic = t.lyapunov(&equivariant_error(&x, &d, &t.inertia));
        prop_assert!((l - generic).abs() <= 1e-13 * (1.0 + generic.abs()));
        let (l2, grad) = kirchhoff_generated::f64::lyapunov_gradient(&a.lyapunov());
        // the value next to the gradient may come from the other (tested-equal) form
        prop_assert!((l2 - generic).abs() <= 1e-13 * (1.0 + generic.abs()));
        let (dd, dt) = (d.cast(), t.cast());
        let dual: Vec<f64> = (0..12).map(|j| dt.lyapunov(&equivariant_error(&perturb(&x, j), &dd, &dt.inertia)).du).collect();
        close(&grad, &dual, 1e-12).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn closed_loop_and_jacobian(x in state(), d in desired(), t in tracker()) {
        let a = Args::new(&x, &d, &t);
        let (f, jac) = kirchhoff_generated::f64::closed_loop_jacobian(&a.tracking());
        let f1 = kirchhoff_generated::f64::closed_loop(&a.tracking());
        // each form against the exact vector field (the generic code over ℚ), in ulps of its
        // scale; worst seen in 3,000 random cases: 26 (the value beside the Jacobian), 61 (the
        // closed loop alone), 12 (the generic code)
        let exact: Vec<f64> = kirchhoff_proofs::rational::Q::scope(|| {
            use kirchhoff_proofs::rational::Q;
            let xq = kirchhoff_lie::Cotangent::new(x.q.cast::<Q>(), x.p.cast::<Q>());
            closed_loop(&xq, &d.cast::<Q>(), &t.cast::<Q>()).iter().map(|v| v.to_f64()).collect()
        });
        for (what, value, bound) in [
            ("closed_loop_jacobian's value", &f[..], 64.0),
            ("closed_loop", &f1[..], 128.0),
            ("generic closed loop", &closed_loop(&x, &d, &t)[..], 32.0),
        ] {
            let e = ulps_of_scale(value, &exact, f64::EPSILON);
            prop_assert!(e <= bound, "{what}: {e:.1} ulps of the exact vector field");
        }
        let (dd, dt) = (d.cast(), t.cast());
        for j in 0..12 {
            let col: Vec<f64> = (0..12).map(|r| jac[r][j]).collect();
            let dual: Vec<f64> = closed_loop(&perturb(&x, j), &dd, &dt).iter().map(|v| v.du).collect();
            close(&col, &dual, 1e-12).map_err(|e| TestCaseError::fail(format!("column {j}: {e}")))?;
        }
    }

    /// The f32 variant agrees with f64 to a tolerance of 2e-5 relative to the wrench scale
    /// (a few hundred f32 ulps) at random states: rounding the arguments to f32 included.
    #[test]
    fn f32_matches_f64(x in state(), d in desired(), t in tracker()) {
        let a = Args::new(&x, &d, &t);
        let (u64, u32) = (a.control_law(), a.control_law_f32());
        let scale = 1.0 + u64.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for k in 0..6 {
            prop_assert!((u32[k] as f64 - u64[k]).abs() <= 2e-5 * scale, "component {k}: {} vs {}", u32[k], u64[k]);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(
        std::env::var("KIRCHHOFF_ULPS_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(48),
    ))]

    /// Accuracy, measured against `u` computed exactly over the rationals from the same
    /// arguments (`Args::exact_control_law`), in units of `ε max|u|`. Bounds asserted, with the
    /// worst seen in 20,400 random cases: generated f64 `u` 32 (seen 15); the value of
    /// `control_law_jacobian` 64 (seen 34); generic `Tracker::control` 64 (seen 33); generated
    /// f32 `u` 48 f32 ulps of the exact `u` of the f32-rounded arguments (seen 18 in 8,000). The
    /// generated `u` is no less accurate than the generic code it is traced from. Re-measured in
    /// 1,200 cases once the emitted code computed the traced graph exactly (right operands
    /// parenthesised): 11, 21, 21 and 11. `KIRCHHOFF_ULPS_CASES=N` runs `N` cases,
    /// `KIRCHHOFF_PRINT_ULPS=1` prints each case's four numbers.
    #[test]
    fn control_law_is_within_ulps_of_the_exact_value(x in state(), d in desired(), t in tracker()) {
        let a = Args::new(&x, &d, &t);
        let exact = a.exact_control_law();
        let generated = ulps_of_scale(&a.control_law(), &exact, f64::EPSILON);
        prop_assert!(generated <= 32.0, "generated u: {generated:.1} ulps");
        let (u, _) = a.control_law_jacobian();
        let recomposed = ulps_of_scale(&u, &exact, f64::EPSILON);
        prop_assert!(recomposed <= 64.0, "value of control_law_jacobian: {recomposed:.1} ulps");
        let generic = ulps_of_scale(t.control(&x, &d).wrench.0.as_slice(), &exact, f64::EPSILON);
        prop_assert!(generic <= 64.0, "generic u: {generic:.1} ulps");
        let u32 = a.control_law_f32().map(f64::from);
        let single = ulps_of_scale(&u32, &a.rounded_to_f32().exact_control_law(), f64::from(f32::EPSILON));
        prop_assert!(single <= 48.0, "generated f32 u: {single:.1} f32 ulps");
        if std::env::var_os("KIRCHHOFF_PRINT_ULPS").is_some() {
            println!("ULPS {generated} {recomposed} {generic} {single}");
        }
    }
}
