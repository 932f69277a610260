//! Conversions to and from nalgebra's geometry types (`f64`, `f32`): `Rotation3`,
//! `UnitQuaternion`, `Isometry3`, `Matrix4` for SO(3)/SE(3); `Rotation2`, `UnitComplex`,
//! `Isometry2`, `Matrix3` for SO(2)/SE(2).
//!
//! Every conversion into this crate's types either cannot produce a non-rotation (unit
//! quaternions, isometries are renormalised exactly by [`SO3::from_quaternion`]) or is a
//! `TryFrom` that validates.

use crate::error::LieError;
use crate::scalar::Real;
use crate::se2::SE2;
use crate::se3::SE3;
use crate::so2::SO2;
use crate::so3::SO3;
use nalgebra::{
    Isometry2, Isometry3, Matrix3, Matrix4, RealField, Rotation2, Rotation3, Translation2,
    Translation3, UnitComplex, UnitQuaternion,
};

impl<S: Real + RealField> From<SO3<S>> for Rotation3<S> {
    fn from(r: SO3<S>) -> Self {
        Rotation3::from_matrix_unchecked(*r.matrix())
    }
}

impl<S: Real + RealField> TryFrom<Rotation3<S>> for SO3<S> {
    type Error = LieError;
    /// Validates orthonormality (nalgebra does not enforce it).
    fn try_from(r: Rotation3<S>) -> Result<Self, LieError> {
        SO3::from_matrix(r.into_inner())
    }
}

impl<S: Real + RealField> From<SO3<S>> for UnitQuaternion<S> {
    fn from(r: SO3<S>) -> Self {
        UnitQuaternion::new_unchecked(r.to_quaternion())
    }
}

impl<S: Real + RealField> TryFrom<UnitQuaternion<S>> for SO3<S> {
    type Error = LieError;
    /// Fails only on non-finite or zero quaternions; others are normalised.
    fn try_from(q: UnitQuaternion<S>) -> Result<Self, LieError> {
        SO3::from_quaternion(q.quaternion())
    }
}

impl<S: Real + RealField> From<SE3<S>> for Isometry3<S> {
    fn from(x: SE3<S>) -> Self {
        Isometry3::from_parts(Translation3::from(x.translation), x.rotation.into())
    }
}

impl<S: Real + RealField> TryFrom<Isometry3<S>> for SE3<S> {
    type Error = LieError;
    fn try_from(x: Isometry3<S>) -> Result<Self, LieError> {
        if !x.translation.vector.iter().all(|v| Real::is_finite(*v)) {
            return Err(LieError::NonFinite);
        }
        Ok(SE3::new(x.rotation.try_into()?, x.translation.vector))
    }
}

impl<S: Real + RealField> From<SE3<S>> for Matrix4<S> {
    fn from(x: SE3<S>) -> Self {
        x.to_homogeneous()
    }
}

impl<S: Real + RealField> TryFrom<Matrix4<S>> for SE3<S> {
    type Error = LieError;
    /// Validates the rotation block, the translation and the last row `(0, 0, 0, 1)`.
    fn try_from(m: Matrix4<S>) -> Result<Self, LieError> {
        if !m.iter().all(|v| Real::is_finite(*v)) {
            return Err(LieError::NonFinite);
        }
        let last = m.fixed_view::<1, 4>(3, 0);
        let (z, o) = (S::zero(), S::one());
        if last[0] != z || last[1] != z || last[2] != z || last[3] != o {
            return Err(LieError::NotHomogeneous);
        }
        let r = SO3::from_matrix(m.fixed_view::<3, 3>(0, 0).into_owned())?;
        Ok(SE3::new(r, m.fixed_view::<3, 1>(0, 3).into_owned()))
    }
}

impl<S: Real + RealField> From<SO2<S>> for UnitComplex<S> {
    fn from(r: SO2<S>) -> Self {
        UnitComplex::new_unchecked(nalgebra::Complex::new(r.re(), r.im()))
    }
}

impl<S: Real + RealField> TryFrom<UnitComplex<S>> for SO2<S> {
    type Error = LieError;
    /// Fails only on non-finite or zero complex numbers; others are normalised.
    fn try_from(z: UnitComplex<S>) -> Result<Self, LieError> {
        SO2::from_complex(z.re, z.im)
    }
}

impl<S: Real + RealField> From<SO2<S>> for Rotation2<S> {
    fn from(r: SO2<S>) -> Self {
        Rotation2::from_matrix_unchecked(r.matrix())
    }
}

impl<S: Real + RealField> TryFrom<Rotation2<S>> for SO2<S> {
    type Error = LieError;
    /// Validates orthonormality (nalgebra does not enforce it).
    fn try_from(r: Rotation2<S>) -> Result<Self, LieError> {
        SO2::from_matrix(r.into_inner())
    }
}

impl<S: Real + RealField> From<SE2<S>> for Isometry2<S> {
    fn from(x: SE2<S>) -> Self {
        Isometry2::from_parts(Translation2::from(x.translation), x.rotation.into())
    }
}

impl<S: Real + RealField> TryFrom<Isometry2<S>> for SE2<S> {
    type Error = LieError;
    fn try_from(x: Isometry2<S>) -> Result<Self, LieError> {
        if !x.translation.vector.iter().all(|v| Real::is_finite(*v)) {
            return Err(LieError::NonFinite);
        }
        Ok(SE2::new(x.rotation.try_into()?, x.translation.vector))
    }
}

impl<S: Real + RealField> From<SE2<S>> for Matrix3<S> {
    fn from(x: SE2<S>) -> Self {
        x.to_homogeneous()
    }
}

impl<S: Real + RealField> TryFrom<Matrix3<S>> for SE2<S> {
    type Error = LieError;
    /// Validates the rotation block, the translation and the last row `(0, 0, 1)`.
    fn try_from(m: Matrix3<S>) -> Result<Self, LieError> {
        if !m.iter().all(|v| Real::is_finite(*v)) {
            return Err(LieError::NonFinite);
        }
        let (z, o) = (S::zero(), S::one());
        if m[(2, 0)] != z || m[(2, 1)] != z || m[(2, 2)] != o {
            return Err(LieError::NotHomogeneous);
        }
        let r = SO2::from_matrix(m.fixed_view::<2, 2>(0, 0).into_owned())?;
        Ok(SE2::new(r, m.fixed_view::<2, 1>(0, 2).into_owned()))
    }
}
