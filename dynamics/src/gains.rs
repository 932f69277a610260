//! Controller gains, validated once at construction (the theorem of `sec:tracking_control`).
//!
//! * `K^R_p`: symmetric, eigenvalues with `λᵢ + λⱼ > 0` for `i ≠ j` (then the Hessian of
//!   `tr(K^R_p (I - R_E))` at `R_E = I`, which is `tr(K^R_p) I - K^R_p`, is positive definite);
//! * `K^R_d`, `K^x_p`, `K^x_d`: symmetric positive definite.

use crate::validation::{
    MAX_CONDITION, ParameterError, finite, finite_symmetric, sorted_eigenvalues,
};
use kirchhoff_lie::nalgebra::{Matrix2, Matrix3, SMatrix};
use kirchhoff_lie::{Lanes, Pack, Scalar};

/// Checks `K^R_p` (symmetric, `λᵢ + λⱼ > 0`, `i ≠ j`).
///
/// # Errors
///
/// [`ParameterError`] when the matrix is not
/// finite, not symmetric, or has two eigenvalues whose sum is not positive.
pub fn check_rotation_stiffness(k: &Matrix3<f64>) -> Result<(), ParameterError> {
    finite_symmetric(k, "K^R_p")?;
    let l = sorted_eigenvalues(k, "K^R_p")?;
    // the smallest pairwise sum is that of the two smallest eigenvalues; relative to the
    // largest, so that the check does not depend on the units
    if l[0] + l[1] <= l[2].abs() / MAX_CONDITION {
        return Err(ParameterError::RotationGainEigenvalues {
            lambda: (l[0], l[1]),
            max_eigenvalue: l[2],
        });
    }
    Ok(())
}

/// Checks a symmetric positive-definite gain (of any size).
///
/// # Errors
///
/// [`ParameterError`] when the matrix is not
/// finite, not symmetric or not positive definite.
pub fn check_positive_definite<const N: usize>(
    k: &SMatrix<f64, N, N>,
    gain: &'static str,
) -> Result<(), ParameterError> {
    finite_symmetric(k, gain)?;
    let l = sorted_eigenvalues(k, gain)?;
    if l[0] <= l[N - 1] / MAX_CONDITION {
        return Err(ParameterError::GainNotPositiveDefinite {
            gain,
            min_eigenvalue: l[0],
            max_eigenvalue: l[N - 1],
        });
    }
    Ok(())
}

/// The four gains of the SE(3) tracking controller (`eq:tau_input`, `eq:f_input`). In
/// scenario files each is a list of rows.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        deny_unknown_fields,
        bound = "S: serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct SE3Gains<S: Scalar> {
    /// `K^R_p`, attitude stiffness.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::rows"))]
    pub k_rp: Matrix3<S>,
    /// `K^R_d`, attitude damping.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::rows"))]
    pub k_rd: Matrix3<S>,
    /// `K^x_p`, position stiffness.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::rows"))]
    pub k_xp: Matrix3<S>,
    /// `K^x_d`, position damping.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::rows"))]
    pub k_xd: Matrix3<S>,
}

impl SE3Gains<f64> {
    /// Validated gains.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the gain when one
    /// is not finite, not symmetric, or not positive definite (the attitude stiffness: `λᵢ + λⱼ >
    /// 0`).
    pub fn new(
        k_rp: Matrix3<f64>,
        k_rd: Matrix3<f64>,
        k_xp: Matrix3<f64>,
        k_xd: Matrix3<f64>,
    ) -> Result<Self, ParameterError> {
        check_rotation_stiffness(&k_rp)?;
        check_positive_definite(&k_rd, "K^R_d")?;
        check_positive_definite(&k_xp, "K^x_p")?;
        check_positive_definite(&k_xd, "K^x_d")?;
        Ok(Self {
            k_rp,
            k_rd,
            k_xp,
            k_xd,
        })
    }

    /// The gains in another scalar type.
    pub fn cast<T: Scalar>(&self) -> SE3Gains<T> {
        SE3Gains {
            k_rp: self.k_rp.map(T::from_f64),
            k_rd: self.k_rd.map(T::from_f64),
            k_xp: self.k_xp.map(T::from_f64),
            k_xd: self.k_xd.map(T::from_f64),
        }
    }
}

/// The two gains of the SO(3) attitude tracker.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SO3Gains<S: Scalar> {
    /// `K^R_p`.
    pub k_rp: Matrix3<S>,
    /// `K^R_d`.
    pub k_rd: Matrix3<S>,
}

impl SO3Gains<f64> {
    /// Validated gains.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the gain when one
    /// is not finite, not symmetric, or not positive definite (the attitude stiffness: `λᵢ + λⱼ >
    /// 0`).
    pub fn new(k_rp: Matrix3<f64>, k_rd: Matrix3<f64>) -> Result<Self, ParameterError> {
        check_rotation_stiffness(&k_rp)?;
        check_positive_definite(&k_rd, "K^R_d")?;
        Ok(Self { k_rp, k_rd })
    }

    /// The gains in another scalar type.
    pub fn cast<T: Scalar>(&self) -> SO3Gains<T> {
        SO3Gains {
            k_rp: self.k_rp.map(T::from_f64),
            k_rd: self.k_rd.map(T::from_f64),
        }
    }
}

/// Checks a positive scalar gain.
fn check_positive(k: f64, gain: &'static str) -> Result<(), ParameterError> {
    finite(gain, &[k])?;
    if k <= 0.0 {
        return Err(ParameterError::GainNotPositiveDefinite {
            gain,
            min_eigenvalue: k,
            max_eigenvalue: k,
        });
    }
    Ok(())
}

/// The four gains of the planar (SE(2)) tracker: heading stiffness and damping (scalars),
/// position stiffness and damping (2x2, symmetric positive definite).
///
/// The potential is `Φ(R_E, x_E) = k^R_p (1 - cos ψ_E) + ½ x_Eᵀ K^x_p x_E` with the
/// left-trivialised gradient `∇Φ = (k^R_p sin ψ_E, R_Eᵀ K^x_p x_E)` (`d/dt Φ = ⟨∇Φ, U_E⟩` when
/// `ψ̇_E = ω_E`, `ẋ_E = R_E v_E`), the planar case of SE(3)'s; the damping is
/// `K_d = diag(k^R_d, K^x_d)`. `1 - cos ψ` is evaluated as `½((1 - cos ψ)² + sin² ψ)`, a sum of
/// squares that does not cancel near `ψ = 0` (the planar `¼ tr(K (I-R)ᵀ(I-R))`).
///
/// ```
/// use kirchhoff_dynamics::gains::SE2Gains;
/// use kirchhoff_lie::nalgebra::Matrix2;
/// let g = SE2Gains::new(30.0, 10.0, Matrix2::identity() * 4.0, Matrix2::identity() * 8.0).unwrap();
/// assert!(SE2Gains::new(-1.0, 10.0, g.k_xp, g.k_xd).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        deny_unknown_fields,
        bound = "S: serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct SE2Gains<S: Scalar> {
    /// `k^R_p`, heading stiffness (N m).
    pub k_rp: S,
    /// `k^R_d`, heading damping (N m s).
    pub k_rd: S,
    /// `K^x_p`, position stiffness (N/m).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::rows"))]
    pub k_xp: Matrix2<S>,
    /// `K^x_d`, position damping (N s/m).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::rows"))]
    pub k_xd: Matrix2<S>,
}

impl SE2Gains<f64> {
    /// Validated gains.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the gain when one
    /// is not finite, not symmetric, or not positive definite (the attitude stiffness: `λᵢ + λⱼ >
    /// 0`).
    pub fn new(
        k_rp: f64,
        k_rd: f64,
        k_xp: Matrix2<f64>,
        k_xd: Matrix2<f64>,
    ) -> Result<Self, ParameterError> {
        check_positive(k_rp, "k^R_p")?;
        check_positive(k_rd, "k^R_d")?;
        check_positive_definite(&k_xp, "K^x_p")?;
        check_positive_definite(&k_xd, "K^x_d")?;
        Ok(Self {
            k_rp,
            k_rd,
            k_xp,
            k_xd,
        })
    }

    /// The gains in another scalar type.
    pub fn cast<T: Scalar>(&self) -> SE2Gains<T> {
        SE2Gains {
            k_rp: T::from_f64(self.k_rp),
            k_rd: T::from_f64(self.k_rd),
            k_xp: self.k_xp.map(T::from_f64),
            k_xd: self.k_xd.map(T::from_f64),
        }
    }
}

/// Validated gains side by side in [`Lanes`] (each lane its own gains).
macro_rules! pack_gains {
    ($($name:ident { $($field:ident),* }),*) => {$(
        impl<S, const L: usize> Pack<L> for $name<S>
        where
            S: Scalar + Pack<L, Packed = Lanes<S, L>>,
        {
            type Packed = $name<Lanes<S, L>>;
            fn pack(values: &[Self; L]) -> Self::Packed {
                $name { $($field: Pack::pack(&values.map(|v| v.$field))),* }
            }
            fn unpack(packed: &Self::Packed, l: usize) -> Self {
                $name { $($field: Pack::unpack(&packed.$field, l)),* }
            }
        }
    )*};
}
pack_gains!(
    SE3Gains {
        k_rp,
        k_rd,
        k_xp,
        k_xd
    },
    SO3Gains { k_rp, k_rd },
    SE2Gains {
        k_rp,
        k_rd,
        k_xp,
        k_xd
    }
);
