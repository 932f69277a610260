//! exp and log against a reference matrix exponential; the coefficient functions at and across
//! their switch points.

use super::common::*;
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::series::{self, CANCELLATION_SWITCH};
use kirchhoff_lie::{LieGroup, Real, SE3, SO3, Twist};
use proptest::prelude::*;
use std::f64::consts::PI;

/// Taylor series of `f` given its coefficients' generator, summed to convergence in f64:
/// the definitions the closed forms are checked against.
fn series_ref(theta_sq: f64, coeff: impl Fn(u32) -> f64) -> f64 {
    let mut sum = 0.0;
    let mut pow = 1.0;
    for k in 0..80 {
        let term = coeff(k) * pow;
        sum += term;
        if term.abs() < 1e-30 * sum.abs() {
            break;
        }
        pow *= theta_sq;
    }
    sum
}

fn inv_fact(n: u32) -> f64 {
    (1..=n).fold(1.0, |a, k| a / k as f64)
}

fn sign(k: u32) -> f64 {
    if k.is_multiple_of(2) { 1.0 } else { -1.0 }
}

/// Each coefficient function against its series definition, relative error.
fn check_coefficients(t: f64, tol: f64) {
    let t2 = t * t;
    let cases: [(&str, f64, f64); 5] = [
        (
            "sinc",
            series::sinc(t2),
            series_ref(t2, |k| sign(k) * inv_fact(2 * k + 1)),
        ),
        (
            "(1-cos)/θ²",
            series::one_minus_cos_by_sq(t2),
            series_ref(t2, |k| sign(k) * inv_fact(2 * k + 2)),
        ),
        (
            "(θ-sin)/θ³",
            series::theta_minus_sin_by_cube(t2),
            series_ref(t2, |k| sign(k) * inv_fact(2 * k + 3)),
        ),
        (
            "(cos-1+θ²/2)/θ⁴",
            series::cos_taylor2_by_quartic(t2),
            series_ref(t2, |k| sign(k) * inv_fact(2 * k + 4)),
        ),
        (
            "(2θ-3sin+θcos)/2θ⁵",
            series::sin_taylor_by_quintic(t2),
            series_ref(t2, |k| sign(k) * (k as f64 + 1.0) * inv_fact(2 * k + 5)),
        ),
    ];
    for (name, got, want) in cases {
        let rel = (got - want).abs() / want.abs();
        assert!(
            rel <= tol,
            "{name} at θ = {t:e}: relative error {rel:e} > {tol:e}"
        );
    }
}

#[test]
fn eps_roots_are_the_stated_powers() {
    for n in 0..8 {
        let p = 1.0 / (n as f64 + 1.0);
        let (a, b) = (<f64 as Real>::EPS_ROOT[n], libm::pow(f64::EPSILON, p));
        assert!(
            (a - b).abs() <= 4.0 * f64::EPSILON * b,
            "f64 EPS_ROOT[{n}] = {a} != {b}"
        );
        let (a, b) = (
            <f32 as Real>::EPS_ROOT[n],
            libm::pow(f32::EPSILON as f64, p),
        );
        assert!(
            (a - b).abs() <= 4.0 * f64::EPSILON * b,
            "f32 EPS_ROOT[{n}] = {a} != {b}"
        );
    }
}

#[test]
fn coefficient_functions_across_switch_points() {
    // Both sides of every switch point, and a sweep from 1e-12 to 3.
    let switches = [<f64 as Real>::EPS_ROOT[5], CANCELLATION_SWITCH];
    for s in switches {
        for f in [1.0 - 1e-3, 1.0 - 1e-9, 1.0 + 1e-9, 1.0 + 1e-3] {
            // above the cancellation switch the closed forms lose up to ~5 bits: stated bound 4e-14
            check_coefficients(
                s * f,
                if s * f > CANCELLATION_SWITCH {
                    4e-14
                } else {
                    4e-16
                },
            );
        }
    }
    let mut t = 1e-12;
    while t < 3.0 {
        check_coefficients(
            t,
            if t > CANCELLATION_SWITCH {
                4e-14
            } else {
                4e-16
            },
        );
        t *= 1.7;
    }
}

#[test]
fn one_minus_cos_never_vanishes() {
    // The naive (1 - cos θ)/θ² is exactly 0 in f64 for 1e-10 < θ < 1.5e-8, in f32 up to 3e-4.
    for t in [1e-10, 1e-9, 1e-8, 1.4e-8] {
        let v: f64 = series::one_minus_cos_by_sq(t * t);
        assert!((v - 0.5).abs() < 1e-15);
    }
    for t in [1e-6f32, 1e-4, 2.9e-4] {
        let v: f32 = series::one_minus_cos_by_sq(t * t);
        assert!((v - 0.5).abs() < 1e-6);
    }
}

#[test]
fn inverse_jacobian_coefficient_against_cot() {
    // (1 - (θ/2)cot(θ/2))/θ² against the cot formula (itself accurate to ~12ε/θ² relative) on
    // both sides of the switch and up to π, and against its leading Taylor terms (Bernoulli
    // numbers written out) below.
    let cot_form = |t: f64| (1.0 - (t / 2.0) / (t / 2.0).tan()) / (t * t);
    let s = CANCELLATION_SWITCH;
    for t in [
        0.5,
        s * (1.0 - 1e-3),
        s * (1.0 - 1e-9),
        s * (1.0 + 1e-9),
        s * (1.0 + 1e-3),
        1.5,
        2.0,
        3.0,
        PI,
    ] {
        let got: f64 = series::inv_jacobian_coeff(t * t);
        let bound = 16.0 * f64::EPSILON / (t * t) + 4.0 * f64::EPSILON;
        assert!((got - cot_form(t)).abs() <= bound * got, "θ = {t}");
    }
    let taylor = |t2: f64| 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2 * t2 * t2 / 1209600.0;
    for t in [1e-12, 1e-6, 1e-3, 1e-2] {
        let got: f64 = series::inv_jacobian_coeff(t * t);
        assert!(
            (got - taylor(t * t)).abs() <= 2.0 * f64::EPSILON * got,
            "θ = {t}"
        );
    }
}

#[test]
fn inverse_jacobian_coefficient_derivatives_against_mpmath() {
    // (θ, c'(θ²), c''(θ²)) for c = (1 - (θ/2)cot(θ/2))/θ², by mpmath at 80 digits (numerical
    // differentiation of the closed form), rounded to f64: both sides of the switch at π, the
    // series' range, and the closed form's up to 1e5.
    let table: [(f64, f64, f64); 11] = [
        (1e-08, 0.001388888888888889, 6.613756613756614e-05),
        (0.001, 0.0013888889550264575, 6.613757109788385e-05),
        (0.5, 0.0014055796055409077, 6.739346978361557e-05),
        (1.0, 0.0014575928456183325, 7.135938927175873e-05),
        (2.0, 0.0016992357303663318, 9.078316894333242e-05),
        (3.0, 0.0022696748489168823, 0.00014261166235483532),
        (
            PI * (1.0 - 1e-9),
            0.002399165697539401,
            0.00015545127352968404,
        ),
        (
            PI * (1.0 + 1e-9),
            0.0023991657036763715,
            0.00015545127414709942,
        ),
        (4.0, 0.0037548567178351173, 0.0003105936369473412),
        (10.0, 0.0011854283723617927, 2.8247061538655783e-06),
        (100000.0, 1.250400069071999e-11, -1.1197399531275067e-18),
    ];
    for (t, d1, d2) in table {
        // from π the closed forms carry the conditioning of cot(θ/2) at the rounded θ² (about
        // θ ε relative at 1e5), below it the series is exact to round-off
        let tol = 8.0 * f64::EPSILON * t.max(1.0);
        let g1: f64 = series::inv_jacobian_coeff_derivative(t * t);
        let g2: f64 = series::inv_jacobian_coeff_second_derivative(t * t);
        assert!(
            (g1 - d1).abs() <= tol * d1.abs(),
            "c' at θ = {t}: {g1} against {d1}"
        );
        assert!(
            (g2 - d2).abs() <= tol * d2.abs(),
            "c'' at θ = {t}: {g2} against {d2}"
        );
    }
}

proptest! {
    /// exp agrees with the reference matrix exponential of the hat matrix within 1e-14.
    #[test]
    fn so3_exp_matches_expm(w in rotation_vector(angle::<f64>())) {
        let u = Twist(Vector3::from(w));
        let want = expm(&SO3::hat(&u));
        let got = *SO3::exp(&u).matrix();
        let t = u.0.norm();
        // the reference itself accumulates ~eps·θ² through squaring above 2π
        let tol = 1e-14 * (1.0 + (t / PI).powi(2));
        prop_assert!(max_diff(&mat(&got), &mat(&want)) < tol, "θ = {t}");
    }

    /// log agrees with the rotation vector that built the reference matrix, for angles up to π−1e-9.
    #[test]
    fn so3_log_matches_expm(w in rotation_vector(angle_injective::<f64>())) {
        let u = Twist(Vector3::from(w));
        let r = SO3::from_matrix(expm(&SO3::hat(&u))).unwrap();
        prop_assert!(max_diff(&vecf(&r.log().0), &w) < 1e-14 * (1.0 + u.0.norm()), "θ = {}", u.0.norm());
    }

    #[test]
    fn se3_exp_log_match_expm(u in se3_twist(angle_injective::<f64>())) {
        let u = twist::<f64, 6>(&u);
        let want = expm(&SE3::hat(&u));
        let got = SE3::exp(&u).to_homogeneous();
        prop_assert!(max_diff(&mat(&got), &mat(&want)) < 1e-14 * (1.0 + max_abs(&mat(&want))));
        let x = SE3::try_from(want).unwrap();
        prop_assert!(max_diff(&vecf(&x.log().0), &vecf(&u.0)) < 1e-14 * (1.0 + max_abs(&vecf(&u.0))));
    }

    /// At exactly π about an oblique axis: exp(log R) = R, and the angle is π.
    #[test]
    fn log_at_exactly_pi(a in unit_vector()) {
        // R = 2 a aᵀ - I is the rotation by exactly π about a.
        let r = SO3::from_matrix(a * a.transpose() * 2.0 - Matrix3::identity()).unwrap();
        let w = r.log();
        prop_assert!((w.0.norm() - PI).abs() < 1e-15 * 4.0);
        prop_assert!(max_diff(&mat(SO3::exp(&w).matrix()), &mat(r.matrix())) < 1e-15 * 4.0);
        // the axis is ±a
        prop_assert!((w.0.normalize().dot(&a).abs() - 1.0).abs() < 1e-15 * 4.0);
    }

    /// Compositions whose quaternion product has w < 0: log still returns angles in [0, π] and
    /// exp(log) recovers the product.
    #[test]
    fn compositions_with_negative_w(a in unit_vector(), d in vector::<3>(0.3), t in 1.7..3.1f64, s in 1.7..3.1f64) {
        // nearly parallel axes and t + s > π: the product of the w ≥ 0 quaternions has w < 0
        let b = (a + Vector3::from(d)).normalize();
        let (x, y) = (SO3::exp(&Twist(a * t)), SO3::exp(&Twist(b * s)));
        let (qx, qy) = (x.to_quaternion(), y.to_quaternion());
        let qxy = qx * qy;
        prop_assume!(qxy.w < -1e-3);
        let xy = x.compose(&y);
        let w = xy.log();
        prop_assert!(w.0.norm() <= PI + 1e-15);
        prop_assert!(max_diff(&mat(SO3::exp(&w).matrix()), &mat(xy.matrix())) < 1e-14);
        prop_assert!(xy.to_quaternion().w >= 0.0);
    }
}

/// `exp` of rotation vectors longer than π, up to 1e5 rad: within `8 |ω| ε` of a reference built
/// by squaring `exp(ω/2^m)` (`|ω|/2^m ≤ 1`, an exact scaling). The bound grows with `|ω|`
/// because rounding `ω` itself moves the rotation by about `|ω| ε`; it is below 1e-14 up to about
/// 5 rad and 1.8e-10 at 1e5 rad.
#[test]
fn so3_exp_of_long_rotation_vectors() {
    let mut rng = 0x2545F4914F6CDD1Du64;
    let mut unit = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut worst = 0.0f64;
    for k in 0..400 {
        let theta = PI * 10f64.powf(k as f64 / 400.0 * (1e5f64 / PI).log10());
        let a = Vector3::new(unit(), unit(), unit()).normalize();
        let w = a * theta;
        let m = theta.log2().ceil().max(0.0) as i32;
        let mut reference = *SO3::exp(&Twist(w / 2f64.powi(m))).matrix();
        for _ in 0..m {
            reference = reference * reference;
        }
        let got = *SO3::exp(&Twist(w)).matrix();
        let err = (got - reference).abs().max();
        let bound = 8.0 * w.norm() * f64::EPSILON;
        worst = worst.max(err / (w.norm() * f64::EPSILON));
        assert!(err <= bound, "θ = {theta:e}: error {err:e} > {bound:e}");
    }
    eprintln!("exp at |ω| in [π, 1e5]: worst error {worst:.2} |ω| ε");
}

/// Angles across exp's large-angle switch (`θ = 1e100`) and beyond the overflow of `θ²`
/// (`1.3e154`) and `θ³` (`5.6e102`), up to the largest finite `f64`.
const LARGE: [f64; 10] = [
    1e5,
    1e100 * (1.0 - 4.0 * f64::EPSILON),
    1e100,
    1e100 * (1.0 + 4.0 * f64::EPSILON),
    5.7e102,
    1e150,
    1.35e154,
    1e200,
    1e300,
    f64::MAX,
];

/// An oblique unit axis.
fn oblique() -> Vector3<f64> {
    Vector3::new(0.48, -0.6, 0.64)
}

/// `exp(θ u)` is a rotation about `u` by `θ` (reduced mod 2π by the correctly rounded `sin`
/// and `cos`) for every finite `θ`. About a coordinate axis, where `|ω| = θ` exactly, it is
/// checked entry by entry against Rodrigues' formula; about an oblique axis (where the f64
/// vector `θ u` has a norm an ulp of `θ` away, which is many radians) as a rotation that keeps
/// the axis.
#[test]
fn so3_exp_is_a_rotation_at_every_finite_angle() {
    for theta in LARGE {
        let r = SO3::exp(&Twist(Vector3::new(0.0, 0.0, theta)));
        let (s, c) = (theta.sin(), theta.cos());
        let expect = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
        let err = (r.matrix() - expect).abs().max();
        assert!(err < 4.0 * f64::EPSILON, "θ = {theta:e}: {err:e}");
        let u = oblique();
        let m = *SO3::exp(&Twist(u * theta)).matrix();
        assert!(m.iter().all(|x| x.is_finite()), "θ = {theta:e}: {m}");
        let deviation = (m.transpose() * m - Matrix3::identity()).abs().max();
        assert!(
            deviation < 1e-14,
            "θ = {theta:e}: |RᵀR - I| = {deviation:e}"
        );
        assert!(
            (m * u - u).abs().max() < 1e-14,
            "θ = {theta:e}: the axis moved"
        );
    }
}

/// A rotation vector whose norm exceeds the largest f64 (each component finite) still gives a
/// rotation about its axis: the angle saturates, the axis is exact.
#[test]
fn so3_exp_is_a_rotation_where_the_norm_overflows() {
    for w in [
        Vector3::new(f64::MAX, f64::MAX, 0.0),
        Vector3::new(f64::MAX, -f64::MAX, f64::MAX),
        Vector3::new(-f64::MAX, 1.0, 0.0),
    ] {
        let m = *SO3::exp(&Twist(w)).matrix();
        assert!(m.iter().all(|x| x.is_finite()), "{w}: {m}");
        let deviation = (m.transpose() * m - Matrix3::identity()).abs().max();
        assert!(deviation < 1e-14, "{w}: |RᵀR - I| = {deviation:e}");
        let axis = w / f64::MAX;
        let axis = axis / axis.norm();
        assert!((m * axis - axis).abs().max() < 1e-14, "{w}: the axis moved");
        assert!(m.determinant() > 0.0);
    }
}

/// SE(3): the translation `J_l(ω) v` at large angles tends to the component of `v` along the
/// axis, `x = (u·v) u + O(|v|/θ)`; checked to that bound, and on both sides of the switch to
/// round-off of each other.
#[test]
fn se3_exp_translation_at_every_finite_angle() {
    let u = oblique();
    let v = Vector3::new(3.0, -1.0, 2.0);
    for theta in LARGE {
        let g = SE3::exp(&Twist::join(u * theta, v));
        let x = g.translation;
        assert!(x.iter().all(|c| c.is_finite()), "θ = {theta:e}: {x}");
        let along = u * u.dot(&v);
        let bound = 1e-14 * v.norm() + 2.0 * v.norm() / theta;
        assert!(
            (x - along).norm() <= bound,
            "θ = {theta:e}: x = {x} against {along} (bound {bound:e})"
        );
    }
    // both sides of the switch agree to round-off
    let below = SE3::exp(&Twist::join(u * (1e100 * (1.0 - 4.0 * f64::EPSILON)), v));
    let above = SE3::exp(&Twist::join(u * 1e100, v));
    assert!((below.translation - above.translation).norm() < 1e-13);
    // a translation so large that ω^×² v overflows at a moderate angle: still exact
    let big = Vector3::new(1e300, -1e300, 0.0);
    let g = SE3::exp(&Twist::join(Vector3::new(0.0, 0.0, 1e5), big));
    assert!(
        g.translation.iter().all(|c| c.is_finite()),
        "{}",
        g.translation
    );
    let (s, c) = (1e5f64.sin(), 1e5f64.cos());
    // about z: x = V v with V = (sin θ/θ) I + ((1 - cos θ)/θ) J in the plane
    let expect = Vector3::new(
        (s * big[0] - (1.0 - c) * big[1]) / 1e5,
        ((1.0 - c) * big[0] + s * big[1]) / 1e5,
        0.0,
    );
    // to round-off of |v| (the norm of v itself overflows: compare entries)
    assert!(
        (g.translation - expect).amax() < 1e-15 * big.amax(),
        "{} against {expect}",
        g.translation
    );
}

/// SE(2) and SO(2): a finite angle of any size gives a unit rotation and a bounded `V(ω) v`;
/// a non-finite angle is refused by the checked constructor.
#[test]
fn planar_exp_at_every_finite_angle() {
    use kirchhoff_lie::{LieError, SE2, SO2};
    for theta in LARGE.iter().flat_map(|t| [*t, -*t]) {
        let g = SE2::exp(&Twist(Vector3::new(theta, 3.0, -4.0)));
        let (re, im) = (g.rotation.re(), g.rotation.im());
        assert_eq!((re, im), (theta.cos(), theta.sin()), "θ = {theta:e}");
        let x = g.translation;
        assert!(x.iter().all(|c| c.is_finite()), "θ = {theta:e}: {x}");
        assert!(
            x.norm() <= 2.0 * 5.0 / theta.abs() + 1e-14 * 5.0,
            "θ = {theta:e}: {x}"
        );
        let r = SO2::try_from_angle(theta).unwrap();
        assert!((r.re().hypot(r.im()) - 1.0).abs() < 1e-15);
    }
    for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
        assert_eq!(SO2::try_from_angle(bad), Err(LieError::NonFinite));
    }
}

/// `log` of a half turn (`(-1, ±0)` exactly; the inverse of one has `-0`) is `π`, in `(-π, π]`,
/// in SO(2) and SE(2), f64 and f32; a rotation just short of a half turn, on either side, keeps
/// its sign: f64's `±π` are inside `(-π, π]` (and `atan2` may round a negative angle just above
/// `-π` to `-π` itself, which must not flip it to `+π`).
#[test]
fn a_half_turn_logs_to_plus_pi() {
    use kirchhoff_lie::nalgebra::Vector2;
    use kirchhoff_lie::{SE2, SO2};
    use std::f32::consts::PI as PI32;
    let half = SO2::from_complex(-1.0, 0.0).unwrap();
    for r in [half, half.inverse(), SO2::from_complex(-1.0, -0.0).unwrap()] {
        assert_eq!(r.angle(), PI, "{r:?}");
        assert_eq!(r.log().0[0], PI, "{r:?}");
        assert_eq!(SE2::new(r, Vector2::new(1.0, 2.0)).log().0[0], PI, "{r:?}");
    }
    assert_eq!(SO2::from_complex(-1.0f32, -0.0).unwrap().angle(), PI32);
    // f64's π is 1.2e-16 short of π: ±π are rotations inside (-π, π], their logs ±π
    for (r, angle) in [
        (SO2::from_angle(PI), PI),
        (SO2::from_angle(-PI), -PI),
        (SO2::from_angle(PI).inverse(), -PI),
    ] {
        assert_eq!(r.log().0[0], angle, "{r:?}");
    }
    // just below the negative real axis: the angle is near -π however atan2 rounds it
    assert!(SO2::from_complex(-1.0, -1e-300).unwrap().angle() < 0.0);
    assert!(SO2::from_complex(-1.0f32, -1e-20).unwrap().angle() < 0.0);
}

/// The checked inverse Jacobians refuse a rotation angle within rounding of `2πk`, `k ≠ 0`,
/// where `J` is singular, in every group that has such angles and in both precisions, and
/// return the closed form elsewhere (bit for bit).
#[test]
fn inverse_jacobians_are_refused_where_j_is_singular() {
    use kirchhoff_lie::nalgebra::{Vector3, Vector6};
    use kirchhoff_lie::{LieError, LieJacobians, SE2, SE3, SO3, Twist};
    let tau = core::f64::consts::TAU;
    for k in 1..=3u64 {
        let t = tau * k as f64;
        for theta in [
            t,
            f64::from_bits(t.to_bits() + 3),
            f64::from_bits(t.to_bits() - 3),
        ] {
            let refused = |e: Result<_, LieError>| matches!(e, Err(LieError::SingularJacobian { turns, .. }) if turns == k);
            let w = Twist(Vector3::new(0.0, theta, 0.0));
            assert!(refused(SO3::try_left_jacobian_inverse(&w).map(|_| ())));
            assert!(refused(SO3::try_right_jacobian_inverse(&w).map(|_| ())));
            let u = Twist(Vector6::new(theta, 0.0, 0.0, 1.0, 2.0, 3.0));
            assert!(refused(SE3::try_left_jacobian_inverse(&u).map(|_| ())));
            let p = Twist(Vector3::new(-theta, 1.0, 0.0));
            assert!(refused(SE2::try_right_jacobian_inverse(&p).map(|_| ())));
            let w32 = Twist(Vector3::new(0.0, theta as f32, 0.0));
            assert!(refused(SO3::try_left_jacobian_inverse(&w32).map(|_| ())));
        }
        // a millionth of a radian away it is given, and is the closed form
        let w = Twist(Vector3::new(0.0, t - 1e-6, 0.0));
        assert_eq!(
            SO3::try_left_jacobian_inverse(&w).unwrap(),
            SO3::left_jacobian_inverse(&w)
        );
    }
    // at zero J = I
    assert!(SO3::try_left_jacobian_inverse(&Twist(Vector3::<f64>::zeros())).is_ok());
}

/// The rotation matrix of a unit quaternion `(w, x, y, z)`, written out (the reference for the
/// quaternion forms).
fn quaternion_matrix(q: &kirchhoff_lie::nalgebra::Quaternion<f64>) -> Matrix3<f64> {
    let (w, x, y, z) = (q.coords[3], q.coords[0], q.coords[1], q.coords[2]);
    Matrix3::new(
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    )
}

/// `quaternion_exp` is `SO3::exp`'s rotation and a unit quaternion, on both sides of its
/// switch point, at π and 2π, and for long vectors; `quaternion_log` inverts it up to π and
/// folds `-q` onto `q`.
#[test]
fn quaternion_exp_and_log_are_the_groups() {
    use kirchhoff_lie::{quaternion_exp, quaternion_log, quaternion_mul, quaternion_mul_conj};
    let switch = f64::EPS_ROOT[5] * 2.0; // θ²/4 = EPS_ROOT[5]²
    let mut angles = vec![
        0.0,
        1e-300,
        1e-12,
        1e-6,
        0.5,
        2.0,
        PI - 1e-9,
        PI,
        2.0 * PI,
        40.0,
    ];
    for f in [1.0 - 1e-12, 1.0, 1.0 + 1e-12] {
        angles.push(switch * f);
    }
    for axis in [Vector3::x(), oblique(), -Vector3::z()] {
        for &t in &angles {
            let w = axis * t;
            let q = quaternion_exp(&w);
            let norm = q.coords.norm();
            assert!(
                (norm - 1.0).abs() <= 4.0 * f64::EPSILON,
                "|q| = {norm} at {t}"
            );
            let r = *SO3::exp(&Twist(w)).matrix();
            let d = (quaternion_matrix(&q) - r).abs().max();
            assert!(
                d <= 8.0 * f64::EPSILON * t.max(1.0),
                "exp at θ = {t}: {d:e}"
            );
            if t < PI - 1e-10 {
                let back = quaternion_log(&q);
                let e = (back - w).norm();
                assert!(
                    e <= 4.0 * f64::EPSILON * t.max(1e-300),
                    "log at θ = {t}: {e:e}"
                );
                // -q is the same rotation
                let neg = kirchhoff_lie::nalgebra::Quaternion::from(-q.coords);
                assert_eq!(quaternion_log(&neg), back);
            }
        }
    }
    // the product: q₁ ⊗ q₂ is R₁ R₂, and a ⊗ b̄ agrees with the conjugate multiplied in
    let (a, b) = (
        quaternion_exp(&(oblique() * 0.7)),
        quaternion_exp(&Vector3::new(0.3, -1.1, 0.2)),
    );
    let ab = quaternion_mul(&a, &b);
    let d = (quaternion_matrix(&ab) - quaternion_matrix(&a) * quaternion_matrix(&b))
        .abs()
        .max();
    assert!(d <= 8.0 * f64::EPSILON, "{d:e}");
    let conj = kirchhoff_lie::nalgebra::Quaternion::new(
        b.coords[3],
        -b.coords[0],
        -b.coords[1],
        -b.coords[2],
    );
    assert_eq!(quaternion_mul_conj(&a, &b), quaternion_mul(&a, &conj));
    // a long vector: a unit quaternion, the rotation of its unit axis
    let q = quaternion_exp(&Vector3::<f64>::new(1e160, -3e159, 2e159));
    assert!((q.coords.norm() - 1.0).abs() <= 4.0 * f64::EPSILON);
}

/// `cos_of_sq` is `cos √x` on both sides of its switch point, and `quaternion_exp`'s
/// derivative at `ω = 0` (through dual numbers) is finite: `(0, e_j / 2)`.
#[test]
fn cos_of_sq_and_the_derivative_of_quaternion_exp_at_zero() {
    use kirchhoff_lie::{Dual, quaternion_exp};
    let s = f64::EPS_ROOT[7];
    for x in [
        0.0,
        1e-12,
        s * s * (1.0 - 1e-9),
        s * s,
        s * s * (1.0 + 1e-9),
        0.5,
        4.0,
    ] {
        let (a, b) = (series::cos_of_sq(x), x.sqrt().cos());
        assert!((a - b).abs() <= f64::EPSILON, "{x}: {a} {b}");
    }
    for j in 0..3 {
        let mut w = Vector3::<Dual<f64>>::zeros();
        w[j] = Dual::variable(0.0);
        let q = quaternion_exp(&w);
        let d: Vec<f64> = q.coords.iter().map(|c| c.du).collect();
        let mut want = [0.0; 4];
        want[j] = 0.5;
        assert_eq!(d, want, "direction {j}");
    }
}
