//! What the fields of the argument structs promise beyond finiteness, as checks a caller runs
//! on the values it passes (the Python package runs them on every call): the attitude
//! quaternions are unit, the inverse inertia and the gain matrices symmetric positive
//! definite, `K^R_p`'s diagonal has positive pairwise sums, the planar scalar gains are
//! positive. Each check is the library's own (`kirchhoff_dynamics::gains`), so a value the
//! library's constructors refuse is refused here too.
//!
//! ```
//! use kirchhoff_generated_functions::promises::{Promise, promise};
//! assert_eq!(promise("TrackingArgs", "q"), Promise::UnitQuaternion);
//! assert!(Promise::UnitQuaternion.check(&[0.0, 0.0, 0.0, 1.0]).is_ok());
//! assert!(Promise::UnitQuaternion.check(&[0.0, 0.0, 0.0, 3.0]).is_err());
//! assert!(Promise::PositiveDefinite.check(&[1.0, 0.0, 0.0, -1.0]).is_err());
//! ```

use kirchhoff_dynamics::gains::{check_positive_definite, check_rotation_stiffness};
use kirchhoff_lie::nalgebra::{Matrix3, SMatrix};

/// How far from 1 a quaternion's norm may be (relative): a few ulps of rounding in a
/// quaternion computed elsewhere pass, a quaternion that was never normalised does not.
pub const UNIT_TOLERANCE: f64 = 1e-6;

/// What a field's value must satisfy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Promise {
    /// Nothing beyond finiteness.
    Any,
    /// A quaternion `[x, y, z, w]` of norm 1 within [`UNIT_TOLERANCE`].
    UnitQuaternion,
    /// A symmetric positive definite matrix (row-major, square), not numerically singular.
    PositiveDefinite,
    /// The diagonal `(k₁, k₂, k₃)` of `K^R_p`: `kᵢ + kⱼ > 0` for `i ≠ j`.
    RotationStiffnessDiagonal,
    /// A positive number.
    Positive,
}

/// The promise of field `field` of argument struct `args` (by their names in the
/// declarations).
pub fn promise(args: &str, field: &str) -> Promise {
    match (args, field) {
        ("TrackingArgs" | "LyapunovArgs", "q" | "q_d") => Promise::UnitQuaternion,
        ("TrackingArgs" | "LyapunovArgs", "k_rp") => Promise::RotationStiffnessDiagonal,
        ("PlanarArgs", "k_rp" | "k_rd") => Promise::Positive,
        ("TrackingArgs" | "LyapunovArgs" | "PlanarArgs", "i_inv" | "k_rd" | "k_xp" | "k_xd") => {
            Promise::PositiveDefinite
        }
        _ => Promise::Any,
    }
}

impl Promise {
    /// Checks the stored entries of one value.
    ///
    /// # Errors
    ///
    /// Why the value breaks the promise.
    pub fn check(self, entries: &[f64]) -> Result<(), String> {
        match self {
            Promise::Any => Ok(()),
            Promise::UnitQuaternion => {
                let n = entries.iter().map(|v| v * v).sum::<f64>().sqrt();
                if (n - 1.0).abs() <= UNIT_TOLERANCE {
                    Ok(())
                } else {
                    Err(format!(
                        "is not a unit quaternion (its norm is {n:e}, more than {UNIT_TOLERANCE:e} \
                         from 1); normalise it, or pass normalize=True"
                    ))
                }
            }
            Promise::PositiveDefinite => match entries.len() {
                4 => check_positive_definite(&SMatrix::<f64, 2, 2>::from_row_slice(entries), "it"),
                9 => check_positive_definite(&SMatrix::<f64, 3, 3>::from_row_slice(entries), "it"),
                36 => check_positive_definite(&SMatrix::<f64, 6, 6>::from_row_slice(entries), "it"),
                n => return Err(format!("has {n} entries, not a square matrix's")),
            }
            .map_err(|e| format!("is not symmetric positive definite: {e}")),
            Promise::RotationStiffnessDiagonal => match entries {
                [a, b, c] => check_rotation_stiffness(&Matrix3::from_diagonal(
                    &kirchhoff_lie::nalgebra::Vector3::new(*a, *b, *c),
                ))
                .map_err(|e| format!("is not a rotation stiffness: {e}")),
                _ => Err("is not the diagonal of K^R_p".into()),
            },
            Promise::Positive => match entries {
                [v] if *v > 0.0 => Ok(()),
                _ => Err(format!("must be positive, got {entries:?}")),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kirchhoff_codegen::Arguments;

    /// The promises are the ones the fields' documentation states, field by field.
    #[test]
    fn the_promises_are_the_documented_ones() {
        for info in [
            <crate::TrackingArgs<f64> as Arguments<f64>>::info(),
            <crate::LyapunovArgs<f64> as Arguments<f64>>::info(),
            <crate::planar::PlanarArgs<f64> as Arguments<f64>>::info(),
        ] {
            for f in &info.fields {
                let documented = if f.kind == "QuatRotation" {
                    Promise::UnitQuaternion
                } else if f.doc.contains("positive definite") {
                    Promise::PositiveDefinite
                } else if f.doc.contains("kᵢ + kⱼ > 0") {
                    Promise::RotationStiffnessDiagonal
                } else if f.doc.contains("(positive)") {
                    Promise::Positive
                } else {
                    Promise::Any
                };
                assert_eq!(
                    promise(info.name, f.name),
                    documented,
                    "{}.{}: {}",
                    info.name,
                    f.name,
                    f.doc
                );
            }
        }
    }
}
