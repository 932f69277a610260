//! Conversions to and from nalgebra's geometry types (`f64`, `f32`).
//!
//! Every conversion into this crate's types either cannot produce a non-rotation (unit
//! quaternions, isometries are renormalised exactly by [`SO3::from_quaternion`]) or is a
//! `TryFrom` that validates.

use crate::error::LieError;
use crate::scalar::Real;
use crate::se3::SE3;
use crate::so3::SO3;
use nalgebra::{Isometry3, Matrix4, RealField, Rotation3, Translation3, UnitQuaternion};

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
