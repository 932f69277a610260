//! The coupled inertia `𝕀 = [[J, D], [Dᵀ, M]]` of a rigid body with added mass.
//!
//! `π = J ω + D v`, `p = Dᵀ ω + M v`; the kinetic energy is `h(P) = ½ Pᵀ 𝕀⁻¹ P`
//! (section `sec:dynamics_sub` of the paper).

use crate::validation::{
    MAX_CONDITION, ParameterError, asymmetry, finite, sorted_eigenvalues, symmetric_part,
};
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6, SMatrix};
use kirchhoff_lie::{Lanes, Momentum, Pack, Scalar, Twist};

/// A symmetric positive-definite inertia on an `N`-dimensional algebra, with its inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia<S: Scalar, const N: usize> {
    m: SMatrix<S, N, N>,
    inv: SMatrix<S, N, N>,
}

impl<const N: usize> Inertia<f64, N> {
    /// Validates `m` (finite, symmetric to `1e-12` relative, positive definite with a condition
    /// number at most [`MAX_CONDITION`], entries whose inverse is representable) and inverts it.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] when the matrix is not
    /// finite, not symmetric, not positive definite, or too ill-conditioned to invert.
    pub fn new(m: SMatrix<f64, N, N>) -> Result<Self, ParameterError> {
        finite("inertia", m.transpose().as_slice())?;
        let scale = m.abs().max();
        let s = asymmetry(&m);
        if s > 1e-12 * scale {
            return Err(ParameterError::InertiaNotSymmetric { asymmetry: s });
        }
        let m = symmetric_part(&m);
        let l = sorted_eigenvalues(&m, "inertia")?;
        let (lmin, lmax) = (l[0], l[N - 1]);
        if lmin <= 0.0 {
            return Err(ParameterError::InertiaNotPositiveDefinite {
                min_eigenvalue: lmin,
            });
        }
        if lmax > MAX_CONDITION * lmin {
            return Err(ParameterError::InertiaIllConditioned {
                min_eigenvalue: lmin,
                max_eigenvalue: lmax,
            });
        }
        let inv = m
            .cholesky()
            .ok_or(ParameterError::InertiaNotPositiveDefinite {
                min_eigenvalue: lmin,
            })?
            .inverse();
        let inv = symmetric_part(&inv);
        // the inverse must be finite and an inverse (not overflowed or flushed to zero); every
        // entry is compared, so that a NaN fails
        let residual = inv * m - SMatrix::<f64, N, N>::identity();
        if !residual.iter().all(|r| r.abs() <= 1e-8) {
            return Err(ParameterError::InertiaNotInvertible { scale });
        }
        Ok(Self { m, inv })
    }

    /// The inertia in another scalar type (exact for rationals, constants for symbolic scalars).
    pub fn cast<T: Scalar>(&self) -> Inertia<T, N> {
        Inertia {
            m: self.m.map(T::from_f64),
            inv: self.inv.map(T::from_f64),
        }
    }
}

impl Inertia<f64, 6> {
    /// `[[J, D], [Dᵀ, M]]` from its blocks, validated.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] when the assembled matrix
    /// is not finite, not symmetric, not positive definite, or too ill-conditioned to invert.
    pub fn from_blocks(
        j: Matrix3<f64>,
        d: Matrix3<f64>,
        m: Matrix3<f64>,
    ) -> Result<Self, ParameterError> {
        let mut i = Matrix6::zeros();
        i.fixed_view_mut::<3, 3>(0, 0).copy_from(&j);
        i.fixed_view_mut::<3, 3>(0, 3).copy_from(&d);
        i.fixed_view_mut::<3, 3>(3, 0).copy_from(&d.transpose());
        i.fixed_view_mut::<3, 3>(3, 3).copy_from(&m);
        Self::new(i)
    }
}

impl<S: Scalar, const N: usize> Inertia<S, N> {
    /// An inertia and its inverse given by the caller (no check): for symbolic tracing, where
    /// `𝕀⁻¹` is an input.
    pub fn from_parts_unchecked(m: SMatrix<S, N, N>, inv: SMatrix<S, N, N>) -> Self {
        Self { m, inv }
    }
    /// `𝕀`.
    #[inline]
    pub fn matrix(&self) -> &SMatrix<S, N, N> {
        &self.m
    }
    /// `𝕀⁻¹`.
    #[inline]
    pub fn inverse(&self) -> &SMatrix<S, N, N> {
        &self.inv
    }
    /// `U = 𝕀⁻¹ P`.
    #[inline]
    pub fn velocity(&self, p: &Momentum<S, N>) -> Twist<S, N> {
        Twist(self.inv * p.0)
    }
    /// `P = 𝕀 U`.
    #[inline]
    pub fn momentum(&self, u: &Twist<S, N>) -> Momentum<S, N> {
        Momentum(self.m * u.0)
    }
    /// The kinetic energy `h(P) = ½ Pᵀ 𝕀⁻¹ P`.
    #[inline]
    pub fn energy(&self, p: &Momentum<S, N>) -> S {
        p.pair(&self.velocity(p)) * S::half()
    }
}

/// Scenario-file forms of an inertia: on SE(3) its blocks `{ j, d, m }` (each a list of rows),
/// on three-dimensional groups (SE(2), SO(3)) the matrix `{ matrix }`. Reading one validates it
/// ([`Inertia::new`]).
#[cfg(feature = "serde")]
mod serde_forms {
    use super::Inertia;
    use kirchhoff_lie::nalgebra::Matrix3;
    use serde::de::Error as _;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    #[derive(Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Blocks {
        /// `J` (kg m²).
        #[serde(with = "crate::serde_matrix::rows")]
        j: Matrix3<f64>,
        /// `D` (kg m).
        #[serde(with = "crate::serde_matrix::rows")]
        d: Matrix3<f64>,
        /// `M` (kg).
        #[serde(with = "crate::serde_matrix::rows")]
        m: Matrix3<f64>,
    }

    impl Serialize for Inertia<f64, 6> {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            let m = self.matrix();
            Blocks {
                j: m.fixed_view::<3, 3>(0, 0).into_owned(),
                d: m.fixed_view::<3, 3>(0, 3).into_owned(),
                m: m.fixed_view::<3, 3>(3, 3).into_owned(),
            }
            .serialize(s)
        }
    }

    impl<'de> Deserialize<'de> for Inertia<f64, 6> {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            let b = Blocks::deserialize(d)?;
            Inertia::from_blocks(b.j, b.d, b.m).map_err(D::Error::custom)
        }
    }

    #[derive(Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Full {
        #[serde(with = "crate::serde_matrix::rows")]
        matrix: Matrix3<f64>,
    }

    impl Serialize for Inertia<f64, 3> {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            Full {
                matrix: *self.matrix(),
            }
            .serialize(s)
        }
    }

    impl<'de> Deserialize<'de> for Inertia<f64, 3> {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            Inertia::new(Full::deserialize(d)?.matrix).map_err(D::Error::custom)
        }
    }
}

impl<S, const N: usize, const L: usize> Pack<L> for Inertia<S, N>
where
    S: Scalar + Pack<L, Packed = Lanes<S, L>>,
{
    type Packed = Inertia<Lanes<S, L>, N>;
    /// `L` validated inertias side by side (each lane keeps its own `𝕀` and `𝕀⁻¹`).
    fn pack(values: &[Self; L]) -> Self::Packed {
        Inertia {
            m: Pack::pack(&values.map(|v| v.m)),
            inv: Pack::pack(&values.map(|v| v.inv)),
        }
    }
    fn unpack(packed: &Self::Packed, l: usize) -> Self {
        Inertia {
            m: Pack::unpack(&packed.m, l),
            inv: Pack::unpack(&packed.inv, l),
        }
    }
}
