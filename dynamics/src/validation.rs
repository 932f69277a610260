//! Typed errors for model parameters, gains and simulation settings, checked once at
//! construction.

use core::fmt;

/// Why a parameter was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ParameterError {
    /// A parameter has a NaN or infinite entry.
    NonFinite {
        /// Which parameter (`"perturbation.rotation"`, `"K^R_d"`, ...).
        what: &'static str,
        /// The first offending entry (row-major for matrices), `None` for a number.
        index: Option<usize>,
        /// Its value.
        value: f64,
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
    /// The inertia is positive definite but so ill-conditioned (largest over smallest eigenvalue
    /// above [`MAX_CONDITION`]) that its inverse is not meaningful in f64.
    InertiaIllConditioned {
        /// Smallest eigenvalue.
        min_eigenvalue: f64,
        /// Largest eigenvalue.
        max_eigenvalue: f64,
    },
    /// The thrusters cannot produce every wrench direction: `B Bᵀ` of their allocation matrix
    /// `B` is singular, or ill-conditioned beyond [`MAX_CONDITION`].
    ThrustersRankDeficient {
        /// Smallest eigenvalue of `B Bᵀ`.
        min_eigenvalue: f64,
        /// Largest eigenvalue of `B Bᵀ`.
        max_eigenvalue: f64,
    },
    /// The inertia's entries are so large or small that its inverse is not representable
    /// (`𝕀⁻¹` overflows, underflows or fails `|𝕀⁻¹𝕀 - I| ≤ 1e-8`).
    InertiaNotInvertible {
        /// The largest `|𝕀ᵢⱼ|`.
        scale: f64,
    },
    /// A gain matrix is not symmetric.
    GainNotSymmetric {
        /// Which gain (`"K^R_d"`, ...).
        gain: &'static str,
        /// Largest `|Kᵢⱼ - Kⱼᵢ|`.
        asymmetry: f64,
    },
    /// A gain that must be positive definite is not, or is so ill-conditioned (largest over
    /// smallest eigenvalue above [`MAX_CONDITION`]) that it is not numerically.
    GainNotPositiveDefinite {
        /// Which gain.
        gain: &'static str,
        /// Smallest eigenvalue.
        min_eigenvalue: f64,
        /// Largest eigenvalue.
        max_eigenvalue: f64,
    },
    /// `K^R_p` violates `λᵢ + λⱼ > 0` for `i ≠ j` (the Hessian of `tr(K^R_p (I - R_E))` at the
    /// identity is then not positive definite), or meets it only within [`MAX_CONDITION`] of its
    /// largest eigenvalue.
    RotationGainEigenvalues {
        /// The two smallest eigenvalues, whose sum is not positive.
        lambda: (f64, f64),
        /// The largest eigenvalue.
        max_eigenvalue: f64,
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
    /// A combination of parameters that has no effect or no meaning.
    Inconsistent {
        /// Which parameter.
        what: &'static str,
        /// Why, and what to do instead.
        reason: &'static str,
    },
}

/// The largest ratio of the largest to the smallest eigenvalue accepted for an inertia or a
/// positive-definite gain (`1e12`: the inverse then keeps about four significant digits in f64).
pub const MAX_CONDITION: f64 = 1e12;

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { what, index, value } => match index {
                Some(i) => write!(f, "{what}[{i}] = {value} is not finite"),
                None => write!(f, "{what} = {value} is not finite"),
            },
            Self::InertiaNotSymmetric { asymmetry } => {
                write!(f, "inertia is not symmetric (max |I - Iᵀ| = {asymmetry:e})")
            }
            Self::InertiaNotPositiveDefinite { min_eigenvalue } => write!(
                f,
                "inertia is not positive definite (smallest eigenvalue {min_eigenvalue:.4e})"
            ),
            Self::InertiaIllConditioned {
                min_eigenvalue,
                max_eigenvalue,
            } => write!(
                f,
                "inertia is too ill-conditioned: eigenvalues from {min_eigenvalue:.4e} to \
                 {max_eigenvalue:.4e} (ratio {:.3e}, at most {MAX_CONDITION:e})",
                max_eigenvalue / min_eigenvalue
            ),
            Self::ThrustersRankDeficient {
                min_eigenvalue,
                max_eigenvalue,
            } => write!(
                f,
                "the thrusters cannot produce every wrench direction: B Bᵀ of their allocation \
                 matrix has eigenvalues from {min_eigenvalue:e} to {max_eigenvalue:e} (a \
                 direction they cannot push or turn in; move or turn a thruster)"
            ),
            Self::InertiaNotInvertible { scale } => write!(
                f,
                "inertia entries of magnitude {scale:e} have no accurate inverse in f64 \
                 (choose other units)"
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
                max_eigenvalue,
            } => {
                if *min_eigenvalue > 0.0 {
                    write!(
                        f,
                        "gain {gain} is too ill-conditioned to be positive definite in f64: \
                         eigenvalues from {min_eigenvalue:.4e} to {max_eigenvalue:.4e} (ratio {:.3e}, \
                         at most {MAX_CONDITION:e})",
                        max_eigenvalue / min_eigenvalue
                    )
                } else {
                    write!(
                        f,
                        "gain {gain} must be positive definite (smallest eigenvalue \
                         {min_eigenvalue:.4e})"
                    )
                }
            }
            Self::RotationGainEigenvalues {
                lambda,
                max_eigenvalue,
            } => write!(
                f,
                "gain K^R_p must satisfy λᵢ + λⱼ > 0 for i ≠ j (by more than {:e} of its \
                 largest eigenvalue {max_eigenvalue:.4e}); its two smallest eigenvalues are \
                 {:.4e} and {:.4e} (sum {:.3e})",
                1.0 / MAX_CONDITION,
                lambda.0,
                lambda.1,
                lambda.0 + lambda.1
            ),
            Self::OutOfRange {
                what,
                value,
                requirement,
            } => {
                write!(
                    f,
                    "{what} = {} is invalid: it must be {requirement}",
                    Number(*value)
                )
            }
            Self::Inconsistent { what, reason } => write!(f, "{what}: {reason}"),
        }
    }
}

impl core::error::Error for ParameterError {}

/// A parameter's value as given, in the fewest digits that read back to it: plainly from `1e-4`
/// to `1e16`, in scientific notation outside (`1e-300`, not 300 digits).
///
/// ```
/// use kirchhoff_dynamics::validation::Number;
/// assert_eq!(Number(1e-300).to_string(), "1e-300");
/// assert_eq!(Number(0.1).to_string(), "0.1");
/// assert_eq!(Number(65.0).to_string(), "65");
/// assert_eq!(Number(f64::NAN).to_string(), "NaN");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Number(pub f64);

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || (1e-4..1e16).contains(&v.abs()) {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

/// Checks that a parameter is positive and finite; returns it. The checks of this module are
/// the ones the library's own parameter types use, for a user's types to refuse the same way.
///
/// ```
/// use kirchhoff_dynamics::validation::{ParameterError, finite, positive};
/// assert_eq!(positive("rate", 100.0), Ok(100.0));
/// assert!(matches!(positive("rate", 0.0), Err(ParameterError::OutOfRange { what: "rate", .. })));
/// assert!(matches!(
///     finite("position", &[0.0, f64::NAN]),
///     Err(ParameterError::NonFinite { index: Some(1), .. })
/// ));
/// ```
///
/// # Errors
///
/// [`ParameterError`] when `value` is not finite
/// and positive.
pub fn positive(what: &'static str, value: f64) -> Result<f64, ParameterError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ParameterError::OutOfRange {
            what,
            value,
            requirement: "positive and finite",
        })
    }
}

/// Checks that a parameter is non-negative and finite; returns it.
///
/// # Errors
///
/// [`ParameterError`] when `value` is not finite
/// and at least zero.
pub fn non_negative(what: &'static str, value: f64) -> Result<f64, ParameterError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ParameterError::OutOfRange {
            what,
            value,
            requirement: "non-negative and finite",
        })
    }
}

/// Checks that every entry is finite, naming the first that is not (by index when there are
/// several).
///
/// # Errors
///
/// [`ParameterError`] naming the first value that
/// is NaN or infinite.
pub fn finite(what: &'static str, values: &[f64]) -> Result<(), ParameterError> {
    match values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        Some((i, &value)) => Err(ParameterError::NonFinite {
            what,
            index: (values.len() > 1).then_some(i),
            value,
        }),
        None => Ok(()),
    }
}

/// Largest `|Aᵢⱼ - Aⱼᵢ|`.
pub(crate) fn asymmetry<const N: usize>(a: &nalgebra::SMatrix<f64, N, N>) -> f64 {
    // halves first, so that entries near f64::MAX do not overflow
    (a * 0.5 - a.transpose() * 0.5).abs().max() * 2.0
}

/// Eigenvalues of a symmetric matrix, ascending; refused as [`ParameterError::OutOfRange`]
/// when its entries are so large that they overflow in the computation.
pub(crate) fn sorted_eigenvalues<const N: usize>(
    a: &nalgebra::SMatrix<f64, N, N>,
    what: &'static str,
) -> Result<[f64; N], ParameterError> {
    let mut v = symmetric_eigenvalues(a);
    if !v.iter().all(|x| x.is_finite()) {
        return Err(ParameterError::OutOfRange {
            what,
            value: a.abs().max(),
            requirement: "made of entries small enough that its eigenvalues are finite in f64",
        });
    }
    v.sort_unstable_by(f64::total_cmp);
    Ok(v)
}

/// The eigenvalues of the symmetric part of `A` (unordered), by cyclic Jacobi rotations on
/// `A / max|Aᵢⱼ|` (no allocation, any `N`; Jacobi is accurate to a few ulps of the largest
/// eigenvalue and converges quadratically: sweeps stop when the off-diagonal part is below
/// `ε²` of the norm, at most 64). A non-finite entry gives NaN.
pub fn symmetric_eigenvalues<const N: usize>(a: &nalgebra::SMatrix<f64, N, N>) -> [f64; N] {
    if !a.iter().all(|x| x.is_finite()) {
        return [f64::NAN; N];
    }
    let scale = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if scale == 0.0 {
        return [0.0; N];
    }
    let mut m = symmetric_part(&(a / scale));
    let norm2: f64 = m.iter().map(|x| x * x).sum();
    for _ in 0..64 {
        let mut off = 0.0;
        for p in 0..N {
            for q in p + 1..N {
                off += m[(p, q)] * m[(p, q)];
            }
        }
        if off <= f64::EPSILON * f64::EPSILON * norm2 {
            break;
        }
        for p in 0..N {
            for q in p + 1..N {
                let apq = m[(p, q)];
                if apq == 0.0 {
                    continue;
                }
                // the rotation that zeroes m[p][q]: t = tan φ, the smaller root of
                // t² + 2θt - 1 = 0 (θ = (a_qq - a_pp) / 2a_pq), without overflow for large θ
                let theta = (m[(q, q)] - m[(p, p)]) / (2.0 * apq);
                let t = if theta.abs() > 1e150 {
                    0.5 / theta
                } else {
                    theta.signum() / (theta.abs() + libm::sqrt(theta * theta + 1.0))
                };
                let c = 1.0 / libm::sqrt(t * t + 1.0);
                let s = t * c;
                for k in 0..N {
                    let (mkp, mkq) = (m[(k, p)], m[(k, q)]);
                    m[(k, p)] = c * mkp - s * mkq;
                    m[(k, q)] = s * mkp + c * mkq;
                }
                for k in 0..N {
                    let (mpk, mqk) = (m[(p, k)], m[(q, k)]);
                    m[(p, k)] = c * mpk - s * mqk;
                    m[(q, k)] = s * mpk + c * mqk;
                }
            }
        }
    }
    core::array::from_fn(|i| m[(i, i)] * scale)
}

/// `(A + Aᵀ)/2` without overflow.
pub(crate) fn symmetric_part<const N: usize>(
    a: &nalgebra::SMatrix<f64, N, N>,
) -> nalgebra::SMatrix<f64, N, N> {
    a * 0.5 + a.transpose() * 0.5
}

/// Checks that a parameter is finite and symmetric.
pub(crate) fn finite_symmetric<const N: usize>(
    a: &nalgebra::SMatrix<f64, N, N>,
    what: &'static str,
) -> Result<(), ParameterError> {
    // nalgebra stores column-major; report row-major indices
    finite(what, a.transpose().as_slice())?;
    let s = asymmetry(a);
    if s > 1e-12 * a.abs().max() {
        return Err(ParameterError::GainNotSymmetric {
            gain: what,
            asymmetry: s,
        });
    }
    Ok(())
}

/// A current acts on a vehicle only through its damping (in an ideal fluid a uniform current
/// exerts no force): refuses a nonzero `current` when every damping coefficient is zero.
///
/// # Errors
///
/// [`ParameterError`] when the current is not zero
/// and every damping coefficient is.
pub fn current_needs_damping<'a>(
    damping: impl IntoIterator<Item = &'a f64>,
    current: &[f64],
) -> Result<(), ParameterError> {
    let damped = damping.into_iter().any(|c| *c != 0.0);
    if !damped && current.iter().any(|c| *c != 0.0) {
        return Err(ParameterError::Inconsistent {
            what: "model_terms.current",
            reason: "a current acts on the vehicle only through the damping (in an ideal fluid a \
                     uniform current exerts no force); set linear_damping or quadratic_damping \
                     as well (for example --wu-damping)",
        });
    }
    Ok(())
}
