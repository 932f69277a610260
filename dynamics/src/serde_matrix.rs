//! Serde forms of nalgebra matrices and vectors for scenario files: matrices as rows
//! (`[[a, b, c], [d, e, f], …]`, row-major as written by hand), vectors as flat lists.
//! Used with `#[serde(with = "…")]` on the library's own types, so that a parameter set has
//! one schema.

use kirchhoff_lie::nalgebra::{SMatrix, SVector, Scalar};
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A matrix as a list of rows.
pub mod rows {
    use super::*;

    /// Serialises `m` row by row.
    ///
    /// # Errors
    ///
    /// The serializer's error.
    pub fn serialize<T, S, const R: usize, const C: usize>(
        m: &SMatrix<T, R, C>,
        s: S,
    ) -> Result<S::Ok, S::Error>
    where
        T: Scalar + Copy + Serialize,
        S: Serializer,
    {
        let rows: Vec<Vec<T>> = (0..R)
            .map(|i| (0..C).map(|j| m[(i, j)]).collect())
            .collect();
        rows.serialize(s)
    }

    /// Reads `R` rows of `C` numbers.
    ///
    /// # Errors
    ///
    /// The deserializer's error, also when the rows are not all of the matrix's shape.
    pub fn deserialize<'de, T, D, const R: usize, const C: usize>(
        d: D,
    ) -> Result<SMatrix<T, R, C>, D::Error>
    where
        T: Scalar + Copy + Deserialize<'de>,
        D: Deserializer<'de>,
    {
        let rows = Vec::<Vec<T>>::deserialize(d)?;
        if rows.len() != R || rows.iter().any(|r| r.len() != C) {
            return Err(D::Error::custom(format!(
                "expected {R} rows of {C} numbers, got {} rows of {:?}",
                rows.len(),
                rows.iter().map(Vec::len).collect::<Vec<_>>()
            )));
        }
        Ok(SMatrix::from_fn(|i, j| rows[i][j]))
    }
}

/// A vector as a flat list.
pub mod list {
    use super::*;

    /// Serialises `v` as a list.
    ///
    /// # Errors
    ///
    /// The serializer's error.
    pub fn serialize<T, S, const N: usize>(v: &SVector<T, N>, s: S) -> Result<S::Ok, S::Error>
    where
        T: Scalar + Copy + Serialize,
        S: Serializer,
    {
        v.iter().copied().collect::<Vec<T>>().serialize(s)
    }

    /// Reads `N` numbers.
    ///
    /// # Errors
    ///
    /// The deserializer's error, also when the rows are not all of the matrix's shape.
    pub fn deserialize<'de, T, D, const N: usize>(d: D) -> Result<SVector<T, N>, D::Error>
    where
        T: Scalar + Copy + Deserialize<'de>,
        D: Deserializer<'de>,
    {
        let v = Vec::<T>::deserialize(d)?;
        if v.len() != N {
            return Err(D::Error::custom(format!(
                "expected {N} numbers, got {}",
                v.len()
            )));
        }
        Ok(SVector::from_fn(|i, _| v[i]))
    }
}
