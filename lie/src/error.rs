//! Typed errors of the validating constructors.

use core::fmt;

/// Why a value was refused as a group element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LieError {
    /// An entry (of a matrix, quaternion or complex number, or an angle) is NaN or infinite.
    NonFinite,
    /// `RᵀR - I` has an entry of magnitude `deviation`, above `tolerance`.
    NotOrthonormal {
        /// Largest `|(RᵀR - I)ᵢⱼ|`.
        deviation: f64,
        /// The accepted bound ([`Real::ORTHONORMAL_TOL`](crate::Real::ORTHONORMAL_TOL)).
        tolerance: f64,
    },
    /// `det R ≤ 0`: a reflection or a singular matrix, not a rotation.
    NotRightHanded {
        /// The determinant.
        determinant: f64,
    },
    /// The quaternion is zero.
    ZeroQuaternion,
    /// The complex number (of an SO(2) element) is zero.
    ZeroComplex,
    /// The matrix is too ill-conditioned for its nearest rotation to be determined in this
    /// precision.
    IllConditioned {
        /// `‖X‖_F ‖X⁻¹‖_F`.
        condition: f64,
        /// The largest accepted, `1/(1024 ε)`.
        limit: f64,
    },
    /// The last row of a homogeneous 4x4 matrix is not `(0, 0, 0, 1)`.
    NotHomogeneous,
    /// `J(u)` has no inverse here: the rotation angle is within rounding of `2πk`, `k ≠ 0`
    /// (SO(3), SE(3), SE(2)), where `J` is singular.
    SingularJacobian {
        /// The rotation angle `|ω|`.
        angle: f64,
        /// `k`, the number of whole turns it is within rounding of.
        turns: u64,
    },
}

impl fmt::Display for LieError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite => write!(f, "an entry (or the angle) is NaN or infinite"),
            Self::NotOrthonormal {
                deviation,
                tolerance,
            } => write!(
                f,
                "matrix is not orthonormal: max |RᵀR - I| = {deviation:e} > tolerance {tolerance:e}"
            ),
            Self::NotRightHanded { determinant } => {
                write!(
                    f,
                    "matrix is not a rotation: det = {determinant} (must be > 0)"
                )
            }
            Self::ZeroQuaternion => write!(f, "quaternion is zero"),
            Self::ZeroComplex => write!(f, "complex number is zero"),
            Self::IllConditioned { condition, limit } => write!(
                f,
                "matrix is too ill-conditioned for a nearest rotation: condition number \
                 {condition:e} > {limit:e}"
            ),
            Self::SingularJacobian { angle, turns } => write!(
                f,
                "the Jacobian of exp is singular here: the rotation angle {angle:e} is within \
                 rounding of {turns} whole turn(s) (2π·{turns}), where it has no inverse; an \
                 inverse computed there would change completely with the last bit of the input"
            ),
            Self::NotHomogeneous => {
                write!(
                    f,
                    "last row of a homogeneous transform must be (0, 0, 0, 1)"
                )
            }
        }
    }
}

impl core::error::Error for LieError {}
