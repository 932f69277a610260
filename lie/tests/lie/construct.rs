//! Validating constructors, typed errors and conversions to and from nalgebra.

use super::common::*;
use kirchhoff_lie::nalgebra::{
    Isometry3, Matrix3, Matrix4, Quaternion, Rotation3, Translation3, UnitQuaternion, Vector3,
};
use kirchhoff_lie::{LieError, LieGroup, Real, SE3, SO3, Twist};
use proptest::prelude::*;
use std::f64::consts::PI;

#[test]
fn non_orthonormal_matrices_are_refused() {
    let mut m = Matrix3::identity();
    m[(0, 1)] = 1e-6;
    match SO3::from_matrix(m) {
        Err(LieError::NotOrthonormal {
            deviation,
            tolerance,
        }) => {
            assert!(deviation > tolerance);
            assert_eq!(tolerance, <f64 as Real>::ORTHONORMAL_TOL);
        }
        other => panic!("expected NotOrthonormal, got {other:?}"),
    }
    m[(0, 1)] = 1e-10;
    assert!(SO3::from_matrix(m).is_ok());
    assert_eq!(
        SO3::from_matrix(Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0))).unwrap_err(),
        LieError::NotRightHanded { determinant: -1.0 }
    );
    let mut n = Matrix3::identity();
    n[(2, 2)] = f64::NAN;
    assert_eq!(SO3::from_matrix(n).unwrap_err(), LieError::NonFinite);
    assert_eq!(
        SO3::from_matrix_normalized(n).unwrap_err(),
        LieError::NonFinite
    );
    assert!(matches!(
        SO3::from_matrix_normalized(-Matrix3::<f64>::identity()),
        Err(LieError::NotRightHanded { .. })
    ));
    assert_eq!(
        SO3::<f64>::from_quaternion(&Quaternion::new(0.0, 0.0, 0.0, 0.0)).unwrap_err(),
        LieError::ZeroQuaternion
    );
    assert_eq!(
        SO3::<f64>::from_quaternion(&Quaternion::new(f64::INFINITY, 0.0, 0.0, 0.0)).unwrap_err(),
        LieError::NonFinite
    );
    let mut h = Matrix4::identity();
    h[(3, 0)] = 1.0;
    assert_eq!(SE3::try_from(h).unwrap_err(), LieError::NotHomogeneous);
    // Errors print a message naming the problem.
    let msg = SO3::from_matrix(Matrix3::identity() * 2.0)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("not orthonormal"), "{msg}");
}

proptest! {
    /// Drifted matrices are projected back: orthonormal to round-off, and close to the original.
    #[test]
    fn normalising_constructor(r in any_so3::<f64>(), noise in vector::<9>(1e-4)) {
        let m = r.matrix() + Matrix3::from_row_slice(&noise);
        let n = SO3::from_matrix_normalized(m).unwrap();
        let e = n.matrix().transpose() * n.matrix() - Matrix3::identity();
        prop_assert!(e.abs().max() < 1e-15 * 8.0);
        prop_assert!((n.matrix() - r.matrix()).abs().max() < 1e-3);
        prop_assert!(SO3::from_matrix(*n.matrix()).is_ok());
    }

    /// Quaternion round trip (largest pivot), w ≥ 0, and agreement with nalgebra.
    #[test]
    fn quaternion_round_trip(r in any_so3::<f64>()) {
        let q = r.to_quaternion();
        prop_assert!(q.w >= 0.0);
        prop_assert!((q.norm() - 1.0).abs() < 1e-15 * 4.0);
        let back = SO3::from_quaternion(&q).unwrap();
        prop_assert!(max_diff(&mat(back.matrix()), &mat(r.matrix())) < 1e-15 * 8.0);
        let unit = SO3::from_unit_quaternion_unchecked(&q);
        prop_assert!(max_diff(&mat(unit.matrix()), &mat(r.matrix())) < 1e-15 * 8.0);
        let nq = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r.matrix()));
        prop_assert!((nq.quaternion().coords.dot(&q.coords).abs() - 1.0).abs() < 1e-14);
    }

    /// Cayley rotations are orthonormal and rotate by 2 atan |a|.
    #[test]
    fn cayley_transform(a in vector::<3>(3.0)) {
        let a = Vector3::from(a);
        let r = SO3::cayley(&a);
        prop_assert!(SO3::from_matrix(*r.matrix()).is_ok());
        prop_assert!((r.log().0.norm() - 2.0 * a.norm().atan()).abs() < 1e-14);
    }

    /// Conversions to and from nalgebra, and our products against nalgebra's.
    #[test]
    fn nalgebra_conversions(x in any_se3::<f64>(), y in any_se3::<f64>(), p in vector::<3>(3.0)) {
        let p = Vector3::from(p);
        let (ix, iy): (Isometry3<f64>, Isometry3<f64>) = (x.into(), y.into());
        let xy: Isometry3<f64> = x.compose(&y).into();
        prop_assert!(((ix * iy).to_homogeneous() - xy.to_homogeneous()).abs().max() < 1e-13);
        prop_assert!(((ix * kirchhoff_lie::nalgebra::Point3::from(p)).coords - x.act(&p)).abs().max() < 1e-13);
        let back = SE3::try_from(ix).unwrap();
        prop_assert!(max_diff(&back.coords(), &x.coords()) < 1e-14);
        let m: Matrix4<f64> = x.into();
        prop_assert!(max_diff(&SE3::try_from(m).unwrap().coords(), &x.coords()) == 0.0);
        let rot: Rotation3<f64> = x.rotation.into();
        prop_assert!(SO3::try_from(rot).unwrap() == x.rotation);
        let uq: UnitQuaternion<f64> = x.rotation.into();
        prop_assert!((uq.to_rotation_matrix().into_inner() - x.rotation.matrix()).abs().max() < 1e-14);
        let from_uq = SO3::try_from(uq).unwrap();
        prop_assert!(max_diff(&from_uq.coords(), &x.rotation.coords()) < 1e-14);
        // nalgebra's own exp/ln of unit quaternions agree with SO(3) exp/log
        let w = x.rotation.log();
        let nq = UnitQuaternion::from_scaled_axis(w.0);
        prop_assert!((nq.to_rotation_matrix().into_inner() - SO3::exp(&w).matrix()).abs().max() < 1e-14);
        let _ = Translation3::from(p);
        let _: Twist<f64, 3> = w;
    }
}

/// Any finite scale of a quaternion gives the same rotation: no overflow of `|q|²` above
/// 1.3e154 and no refusal of small quaternions (down to subnormal components).
#[test]
fn quaternions_of_every_scale() {
    let q = Quaternion::new(0.6, -0.3, 0.7, 0.25);
    let reference = SO3::from_quaternion(&q).unwrap();
    for scale in [
        1e-300, 1e-160, 1.5e-8, 1e-8, 1.0, 1e154, 1.3e154, 1e200, 1e307,
    ] {
        let r = SO3::from_quaternion(&(q * scale))
            .unwrap_or_else(|e| panic!("scale {scale:e} refused: {e}"));
        assert!(
            (r.matrix() - reference.matrix()).abs().max() < 1e-15 * 4.0,
            "scale {scale:e}: {}",
            r.matrix()
        );
    }
    // subnormal components carry few digits of the axis, but still give a rotation
    let r = SO3::from_quaternion(&(q * 1e-320)).unwrap();
    assert!(
        (r.matrix().transpose() * r.matrix() - Matrix3::identity())
            .abs()
            .max()
            < 1e-15 * 4.0
    );
    // the nalgebra conversion goes through the same constructor
    let iso = Isometry3::from_parts(
        Translation3::new(1.0, 2.0, 3.0),
        UnitQuaternion::new_unchecked(q * 1e200),
    );
    let x = SE3::try_from(iso).unwrap();
    assert!((x.rotation.matrix() - reference.matrix()).abs().max() < 1e-15 * 4.0);
    let r = SO3::from_quaternion(&Quaternion::new(f64::MAX, f64::MAX, 0.0, 0.0)).unwrap();
    assert!(r.matrix().iter().all(|x| x.is_finite()));
}

/// The nearest rotation of badly scaled matrices is either a rotation or a typed error.
#[test]
fn normalising_badly_scaled_matrices() {
    let r = SO3::exp(&Twist(Vector3::new(0.4, -1.1, 2.2)));
    // uniform scales: the polar factor is R itself
    for scale in [1e-300, 1e-150, 1e-20, 1e19, 1e20, 1e150, 1e300] {
        let n = SO3::from_matrix_normalized(r.matrix() * scale)
            .unwrap_or_else(|e| panic!("scale {scale:e} refused: {e}"));
        assert!(
            (n.matrix() - r.matrix()).abs().max() < 1e-15 * 8.0,
            "scale {scale:e}"
        );
    }
    // moderately ill-conditioned: D R has polar factor R (D R = R (Rᵀ D R), Rᵀ D R ≻ 0)
    for d in [1e3, 1e6, 1e9] {
        let m = Matrix3::from_diagonal(&Vector3::new(d, 1.0, 1.0)) * r.matrix();
        let n = SO3::from_matrix_normalized(m).unwrap();
        assert!(
            (n.matrix() - r.matrix()).abs().max() < 1e-15 * d,
            "diag({d:e}, 1, 1) R"
        );
    }
    // past what f64 determines: refused, never a non-rotation
    for d in [1e20, 1e30] {
        for m in [
            Matrix3::from_diagonal(&Vector3::new(d, 1.0, 1.0)) * r.matrix(),
            Matrix3::from_diagonal(&Vector3::new(d, 1.0, 1.0)),
        ] {
            match SO3::from_matrix_normalized(m) {
                Err(LieError::IllConditioned { condition, limit }) => assert!(condition > limit),
                other => panic!("diag({d:e}, 1, 1): expected IllConditioned, got {other:?}"),
            }
        }
    }
    assert!(matches!(
        SO3::from_matrix_normalized(Matrix3::<f64>::zeros()),
        Err(LieError::NotRightHanded { .. })
    ));
}

/// Values of every magnitude from subnormal to `f64::MAX`, either sign, and non-finite ones.
fn extreme() -> impl Strategy<Value = f64> {
    prop_oneof![
        (-320.0..308.0f64, any::<bool>()).prop_map(|(e, neg)| {
            let v = 10f64.powf(e);
            if neg { -v } else { v }
        }),
        -2.0..2.0f64,
        Just(0.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(f64::MAX),
        Just(f64::MIN_POSITIVE),
    ]
}

fn is_rotation(r: &SO3<f64>) -> bool {
    let m = r.matrix();
    m.iter().all(|x| x.is_finite())
        && (m.transpose() * m - Matrix3::identity()).abs().max() <= <f64 as Real>::ORTHONORMAL_TOL
        && m.determinant() > 0.0
}

proptest! {
    /// Every checked constructor, fed extreme and non-finite values: no panic, and `Ok` only with
    /// a rotation.
    #[test]
    fn checked_constructors_never_return_a_non_rotation(
        q in proptest::array::uniform4(extreme()),
        m in proptest::array::uniform9(extreme()),
        r in any_so3::<f64>(),
        scales in proptest::array::uniform3(extreme()),
        t in proptest::array::uniform3(extreme()),
    ) {
        if let Ok(r) = SO3::from_quaternion(&Quaternion::new(q[0], q[1], q[2], q[3])) {
            prop_assert!(is_rotation(&r), "from_quaternion({q:?}) = {}", r.matrix());
        }
        let m = Matrix3::from_row_slice(&m);
        for m in [m, Matrix3::from_diagonal(&Vector3::from(scales)) * r.matrix()] {
            if let Ok(r) = SO3::from_matrix(m) {
                prop_assert!(is_rotation(&r));
            }
            if let Ok(n) = SO3::from_matrix_normalized(m) {
                prop_assert!(is_rotation(&n), "from_matrix_normalized({m}) = {}", n.matrix());
            }
        }
        let iso = Isometry3::from_parts(
            Translation3::new(t[0], t[1], t[2]),
            UnitQuaternion::new_unchecked(Quaternion::new(q[0], q[1], q[2], q[3])),
        );
        if let Ok(x) = SE3::try_from(iso) {
            prop_assert!(is_rotation(&x.rotation) && x.translation.iter().all(|v| v.is_finite()));
        }
        let mut h = Matrix4::identity();
        h.fixed_view_mut::<3, 3>(0, 0).copy_from(&m);
        h.fixed_view_mut::<3, 1>(0, 3).copy_from(&Vector3::from(t));
        if let Ok(x) = SE3::try_from(h) {
            prop_assert!(is_rotation(&x.rotation));
        }
    }
}

/// SO(2) and SE(2): checked constructors and nalgebra conversions.
#[test]
fn planar_constructors_and_conversions() {
    use kirchhoff_lie::nalgebra::{Complex, Isometry2, Matrix2, Rotation2, UnitComplex, Vector2};
    use kirchhoff_lie::{SE2, SO2};
    let r = SO2::from_angle(2.5f64);
    for scale in [1e-300, 1e-8, 1.0, 1e200, 1e307] {
        let s = SO2::from_complex(r.re() * scale, r.im() * scale).unwrap();
        assert!((s.angle() - 2.5).abs() < 1e-15 * 4.0, "scale {scale:e}");
    }
    assert_eq!(SO2::from_complex(0.0f64, 0.0), Err(LieError::ZeroComplex));
    assert_eq!(SO2::from_complex(f64::NAN, 1.0), Err(LieError::NonFinite));
    assert!(matches!(
        SO2::from_matrix(Matrix2::new(1.0, 0.0, 0.0, -1.0)),
        Err(LieError::NotRightHanded { .. })
    ));
    assert!(matches!(
        SO2::from_matrix(Matrix2::new(1.0, 1e-6, 0.0, 1.0)),
        Err(LieError::NotOrthonormal { .. })
    ));
    assert_eq!(SO2::from_matrix(r.matrix()).unwrap(), r);
    // log at ±π is ±π (atan2's branch), and exp(log) is the rotation either way
    let half_turn = SO2::from_complex(-1.0f64, 0.0).unwrap();
    assert_eq!(half_turn.log().0[0], PI);
    let below = SO2::from_complex(-1.0f64, -0.0).unwrap();
    assert_eq!(below.log().0[0].abs(), PI);
    // nalgebra round trips
    let uc: UnitComplex<f64> = r.into();
    assert!((uc.angle() - 2.5).abs() < 1e-15);
    assert_eq!(SO2::try_from(uc).unwrap(), r);
    let rot: Rotation2<f64> = r.into();
    assert_eq!(SO2::try_from(rot).unwrap(), r);
    let unnormalised = UnitComplex::new_unchecked(Complex::new(3e200, 4e200));
    assert!((SO2::try_from(unnormalised).unwrap().re() - 0.6).abs() < 1e-15);
    let x = SE2::new(r, Vector2::new(1.0, -2.0));
    let iso: Isometry2<f64> = x.into();
    let p = Vector2::new(0.3, 0.7);
    assert!(
        ((iso * kirchhoff_lie::nalgebra::Point2::from(p)).coords - x.act(&p))
            .abs()
            .max()
            < 1e-15
    );
    assert_eq!(SE2::try_from(iso).unwrap(), x);
    let h: Matrix3<f64> = x.into();
    assert_eq!(SE2::try_from(h).unwrap(), x);
    let mut bad = h;
    bad[(2, 0)] = 1.0;
    assert_eq!(SE2::try_from(bad), Err(LieError::NotHomogeneous));
    let y = SE2::new(SO2::from_angle(-0.4), Vector2::new(0.5, 0.25));
    let xy: Isometry2<f64> = x.compose(&y).into();
    let (ix, iy): (Isometry2<f64>, Isometry2<f64>) = (x.into(), y.into());
    assert!(
        ((ix * iy).to_homogeneous() - xy.to_homogeneous())
            .abs()
            .max()
            < 1e-15
    );
}
