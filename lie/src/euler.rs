//! Euler angles: a rotation as three rotations about coordinate axes, in any of the twelve
//! sequences, about the fixed frame's axes (extrinsic) or the turning body's (intrinsic).
//!
//! The conventions are scipy's `Rotation.from_euler`/`as_euler`: a sequence is written as three
//! axes, lower case for extrinsic (`"xyz"`: about fixed `x`, then fixed `y`, then fixed `z`) and
//! upper case for intrinsic (`"ZYX"`: yaw about `z`, pitch about the new `y`, roll about the
//! newest `x`, the marine convention of Fossen's `R_zyx(φ, θ, ψ)` with the angles listed in
//! the sequence's order). An intrinsic sequence equals the extrinsic one of its axes reversed,
//! `"ZYX"(a, b, c) = "xyz"(c, b, a)`.
//!
//! [`SO3::to_euler`] uses the quaternion form of Bernardes and Viollet (2022, "Quaternion to
//! Euler angles conversion: a direct, general and computationally efficient method"): every
//! angle comes from an `atan2`, so no `asin` of a rounded argument loses the middle angle near
//! its limits. At gimbal lock (the middle angle within `1e-7` of `0` or `π` for the symmetric
//! sequences, of `±π/2` for the others) only the sum or the difference of the outer angles is
//! defined; the third angle is then set to zero, as scipy does, and the result says so.
//!
//! ```
//! use kirchhoff_lie::{EulerSequence, LieGroup, SO3};
//! let zyx: EulerSequence = "ZYX".parse()?;
//! let r = SO3::from_euler(zyx, [0.3_f64, -0.2, 0.1]); // yaw, pitch, roll
//! let expected = SO3::rot_z(0.3).compose(&SO3::rot_y(-0.2)).compose(&SO3::rot_x(0.1));
//! assert!((r.matrix() - expected.matrix()).abs().max() < 1e-15);
//! let (angles, locked) = r.to_euler(zyx);
//! assert!(!locked && (angles[0] - 0.3).abs() < 1e-15 && (angles[2] - 0.1).abs() < 1e-15);
//! # Ok::<(), kirchhoff_lie::EulerSequenceError>(())
//! ```

use crate::scalar::Real;
use crate::so3::{SO3, quaternion_mul};
use core::fmt;
use core::str::FromStr;
use nalgebra::Quaternion;

/// Three coordinate axes (`0 = x`, `1 = y`, `2 = z`), no axis twice in a row, and whether
/// each rotation is about the turning body's axes (intrinsic) or the fixed frame's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerSequence {
    axes: [usize; 3],
    intrinsic: bool,
}

/// Why a text or a list of axes is not an Euler sequence.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EulerSequenceError(&'static str);

impl fmt::Display for EulerSequenceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0)
    }
}

impl core::error::Error for EulerSequenceError {}

impl EulerSequence {
    /// The sequence of `axes` (each `0`, `1` or `2`), about the body's axes when `intrinsic`.
    ///
    /// # Errors
    ///
    /// When an axis is not `0`, `1` or `2`, or follows itself.
    pub fn new(axes: [usize; 3], intrinsic: bool) -> Result<Self, EulerSequenceError> {
        if axes.iter().any(|&a| a > 2) {
            return Err(EulerSequenceError("an axis is 0, 1 or 2 (x, y or z)"));
        }
        if axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(EulerSequenceError("an axis may not follow itself"));
        }
        Ok(Self { axes, intrinsic })
    }

    /// The axes, in the order the angles are given.
    pub fn axes(&self) -> [usize; 3] {
        self.axes
    }

    /// Whether the rotations are about the turning body's axes.
    pub fn intrinsic(&self) -> bool {
        self.intrinsic
    }

    /// The extrinsic sequence of the same rotations: the axes reversed, for angles reversed.
    fn extrinsic_axes(&self) -> [usize; 3] {
        let [a, b, c] = self.axes;
        if self.intrinsic { [c, b, a] } else { [a, b, c] }
    }
}

impl FromStr for EulerSequence {
    type Err = EulerSequenceError;
    /// Three of `xyz` (extrinsic) or three of `XYZ` (intrinsic), as scipy writes them.
    fn from_str(s: &str) -> Result<Self, EulerSequenceError> {
        let b = s.as_bytes();
        if b.len() != 3 {
            return Err(EulerSequenceError(
                "a sequence is three axes from 'xyz' or 'XYZ'",
            ));
        }
        let intrinsic = b.iter().all(u8::is_ascii_uppercase);
        if !intrinsic && !b.iter().all(u8::is_ascii_lowercase) {
            return Err(EulerSequenceError(
                "the axes are all from 'xyz' (extrinsic) or all from 'XYZ' (intrinsic)",
            ));
        }
        let mut axes = [0; 3];
        for (a, c) in axes.iter_mut().zip(b) {
            *a = match c.to_ascii_lowercase() {
                b'x' => 0,
                b'y' => 1,
                b'z' => 2,
                _ => return Err(EulerSequenceError("an axis is one of x, y and z")),
            };
        }
        Self::new(axes, intrinsic)
    }
}

/// The unit quaternion of a rotation by `angle` about coordinate axis `axis`.
fn about<S: Real>(axis: usize, angle: S) -> Quaternion<S> {
    let h = angle * S::half();
    let mut v = [S::zero(), S::zero(), S::zero()];
    v[axis] = h.sin();
    Quaternion::new(h.cos(), v[0], v[1], v[2])
}

impl<S: Real> SO3<S> {
    /// The rotation of Euler `angles` in the sequence `seq` (radians, in the sequence's
    /// order): intrinsic `R = R_a(α) R_b(β) R_c(γ)`, extrinsic `R = R_c(γ) R_b(β) R_a(α)` for
    /// axes `a, b, c`. Formed as a product of the three axis quaternions, normalised once.
    pub fn from_euler(seq: EulerSequence, angles: [S; 3]) -> Self {
        let [a, b, c] = seq.axes;
        let (qa, qb, qc) = (
            about(a, angles[0]),
            about(b, angles[1]),
            about(c, angles[2]),
        );
        let q = if seq.intrinsic {
            quaternion_mul(&quaternion_mul(&qa, &qb), &qc)
        } else {
            quaternion_mul(&quaternion_mul(&qc, &qb), &qa)
        };
        let c = &q.coords;
        let inv = S::one() / (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]).sqrt();
        Self::from_unit_quaternion_unchecked(&Quaternion::new(
            c[3] * inv,
            c[0] * inv,
            c[1] * inv,
            c[2] * inv,
        ))
    }

    /// The Euler angles of the rotation in the sequence `seq`, and whether it is at gimbal
    /// lock (then the third angle is zero and the first carries the whole of the sum or
    /// difference). The first and third angles are in `[-π, π]`; the middle one in
    /// `[-π/2, π/2]` for three distinct axes, in `[0, π]` when the first axis is repeated.
    pub fn to_euler(&self, seq: EulerSequence) -> ([S; 3], bool) {
        let pi = S::from_f64(core::f64::consts::PI);
        let [i, j, k0] = seq.extrinsic_axes();
        let symmetric = i == k0;
        let k = if symmetric { 3 - i - j } else { k0 };
        // +1 for an even permutation of (x, y, z), −1 for an odd one
        let sign = S::from_i32(
            ((i as i32 - j as i32) * (j as i32 - k as i32) * (k as i32 - i as i32)) / 2,
        );
        let q = self.to_quaternion();
        let (w, v) = (q.coords[3], [q.coords[0], q.coords[1], q.coords[2]]);
        let (qi, qj, qk) = (v[i], v[j], sign * v[k]);
        let (a, b, c, d) = if symmetric {
            (w, qi, qj, qk)
        } else {
            (w - qj, qi + qk, qj + w, qk - qi)
        };
        let middle = S::two() * (c * c + d * d).sqrt().atan2((a * a + b * b).sqrt());
        let half_sum = b.atan2(a);
        let half_diff = d.atan2(c);
        let eps = S::from_f64(1e-7);
        let at_zero = middle.abs() <= eps;
        let at_pi = (middle - pi).abs() <= eps;
        let locked = at_zero || at_pi;
        let (mut first, mut third) = (half_sum - half_diff, half_sum + half_diff);
        if locked {
            // the angle that is left: the sum at zero, the difference at π (which the
            // extrinsic first angle turns the other way)
            let lone = if at_zero {
                S::two() * half_sum
            } else if seq.intrinsic {
                S::two() * half_diff
            } else {
                -(S::two() * half_diff)
            };
            // the third intrinsic angle is the first extrinsic one
            if seq.intrinsic {
                first = S::zero();
                third = lone;
            } else {
                first = lone;
                third = S::zero();
            }
        }
        let mut middle = middle;
        if !symmetric {
            third *= sign;
            middle -= pi * S::half();
        }
        let wrap = |x: S| {
            if x > pi {
                x - S::two() * pi
            } else if x < -pi {
                x + S::two() * pi
            } else {
                x
            }
        };
        let (first, third) = (wrap(first), wrap(third));
        let out = if seq.intrinsic {
            [third, middle, first]
        } else {
            [first, middle, third]
        };
        (out, locked)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::group::LieGroup;

    const SEQUENCES: [&str; 24] = [
        "xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz", "XYZ",
        "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
    ];

    fn axis(a: usize, t: f64) -> SO3<f64> {
        [SO3::rot_x, SO3::rot_y, SO3::rot_z][a](t)
    }

    #[test]
    fn from_euler_is_the_product_of_the_axis_rotations_in_both_readings() {
        let t = [0.7, -0.4, 2.1];
        for text in SEQUENCES {
            let seq: EulerSequence = text.parse().unwrap();
            let upper = seq.intrinsic();
            let [a, b, c] = seq.axes();
            let (ra, rb, rc) = (axis(a, t[0]), axis(b, t[1]), axis(c, t[2]));
            let expected = if upper {
                ra.compose(&rb).compose(&rc)
            } else {
                rc.compose(&rb).compose(&ra)
            };
            let got = SO3::from_euler(seq, t);
            assert!(
                (got.matrix() - expected.matrix()).abs().max() < 4e-16,
                "{text}"
            );
        }
    }

    #[test]
    fn to_euler_inverts_from_euler_away_from_gimbal_lock_and_flags_it_at_lock() {
        for text in SEQUENCES {
            let seq: EulerSequence = text.parse().unwrap();
            let symmetric = seq.axes()[0] == seq.axes()[2];
            let mid = if symmetric { 1.1 } else { -0.6 };
            let t = [2.5, mid, -1.3];
            let (back, locked) = SO3::from_euler(seq, t).to_euler(seq);
            assert!(!locked, "{text}");
            for (x, y) in back.iter().zip(t) {
                assert!((x - y).abs() < 1e-14, "{text}: {back:?} against {t:?}");
            }
            // at the lock, the rotation is still reproduced, with the third angle zero
            let lock = if symmetric {
                0.0
            } else {
                core::f64::consts::FRAC_PI_2
            };
            let r = SO3::from_euler(seq, [0.4, lock, 0.3]);
            let (angles, locked) = r.to_euler(seq);
            assert!(locked && angles[2] == 0.0, "{text}: {angles:?}");
            let again = SO3::from_euler(seq, angles);
            // (the lock is exact here, so the lone angle carries the whole rotation, to rounding)
            assert!((again.matrix() - r.matrix()).abs().max() < 1e-14, "{text}");
        }
    }

    #[test]
    fn a_malformed_sequence_is_refused() {
        for bad in ["xy", "xyzx", "xYz", "xxy", "xyy", "abc", "XXY"] {
            assert!(bad.parse::<EulerSequence>().is_err(), "{bad}");
        }
        assert!(EulerSequence::new([0, 3, 1], false).is_err());
    }
}
