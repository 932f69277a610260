//! Typed errors for model parameters, gains and simulation settings, checked once at
//! construction.

use core::fmt;

/// Why a parameter was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ParameterError {
    /// A parameter has a NaN or infinite entry.
    NonFinite {
        /// Which parameter.
        what: &'static str,
    },
    /// The inertia `[[J, D], [Dᵀ, M]]` is not symmetric.
    InertiaNotSymmetric {
        /// Largest `|Iᵢⱼ - Iⱼᵢ|`.
        asymmetry: f64,
    },
    /// The inertia is not positive definite.
    InertiaNotPositiveDefinite {
        /// Smallest eigenvalue.
        min_eigenvalue: f64,
    },
    /// A gain matrix is not symmetric.
    GainNotSymmetric {
        /// Which gain (`"K^R_d"`, ...).
        gain: &'static str,
        /// Largest `|Kᵢⱼ - Kⱼᵢ|`.
        asymmetry: f64,
    },
    /// A gain that must be positive definite is not.
    GainNotPositiveDefinite {
        /// Which gain.
        gain: &'static str,
        /// Smallest eigenvalue.
        min_eigenvalue: f64,
    },
    /// `K^R_p` violates `λᵢ + λⱼ > 0` for `i ≠ j` (the Hessian of `tr(K^R_p (I - R_E))` at the
    /// identity is then not positive definite).
    RotationGainEigenvalues {
        /// The two smallest eigenvalues, whose sum is not positive.
        lambda: (f64, f64),
    },
    /// A setting is out of range (a step that is not positive, ...).
    OutOfRange {
        /// Which setting.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The condition it must satisfy.
        requirement: &'static str,
    },
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { what } => write!(f, "{what} has a non-finite entry"),
            Self::InertiaNotSymmetric { asymmetry } => {
                write!(f, "inertia is not symmetric (max |I - Iᵀ| = {asymmetry:e})")
            }
            Self::InertiaNotPositiveDefinite { min_eigenvalue } => write!(
                f,
                "inertia is not positive definite (smallest eigenvalue {min_eigenvalue:e})"
            ),
            Self::GainNotSymmetric { gain, asymmetry } => {
                write!(
                    f,
                    "gain {gain} is not symmetric (max |K - Kᵀ| = {asymmetry:e})"
                )
            }
            Self::GainNotPositiveDefinite {
                gain,
                min_eigenvalue,
            } => write!(
                f,
                "gain {gain} must be positive definite (smallest eigenvalue {min_eigenvalue:e})"
            ),
            Self::RotationGainEigenvalues { lambda } => write!(
                f,
                "gain K^R_p must satisfy λᵢ + λⱼ > 0 for i ≠ j; its two smallest eigenvalues are \
                 {} and {} (sum {})",
                lambda.0,
                lambda.1,
                lambda.0 + lambda.1
            ),
            Self::OutOfRange {
                what,
                value,
                requirement,
            } => {
                write!(f, "{what} = {value} is invalid: it must be {requirement}")
            }
        }
    }
}

impl std::error::Error for ParameterError {}

/// Largest `|Aᵢⱼ - Aⱼᵢ|`.
pub(crate) fn asymmetry<const N: usize>(a: &nalgebra::SMatrix<f64, N, N>) -> f64 {
    (a - a.transpose()).abs().max()
}

/// Eigenvalues of a symmetric matrix, ascending.
pub(crate) fn sorted_eigenvalues<const N: usize>(a: &nalgebra::SMatrix<f64, N, N>) -> [f64; N] {
    let e = nalgebra::DMatrix::from_iterator(N, N, a.iter().copied()).symmetric_eigenvalues();
    let mut v = [0.0; N];
    for (i, x) in e.iter().enumerate() {
        v[i] = *x;
    }
    v.sort_by(f64::total_cmp);
    v
}

/// Checks that a parameter is finite and symmetric.
pub(crate) fn finite_symmetric<const N: usize>(
    a: &nalgebra::SMatrix<f64, N, N>,
    what: &'static str,
) -> Result<(), ParameterError> {
    if !a.iter().all(|x| x.is_finite()) {
        return Err(ParameterError::NonFinite { what });
    }
    let s = asymmetry(a);
    if s > 1e-12 * (1.0 + a.abs().max()) {
        return Err(ParameterError::GainNotSymmetric {
            gain: what,
            asymmetry: s,
        });
    }
    Ok(())
}
