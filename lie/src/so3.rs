//! SO(3), the rotation group, stored as a rotation matrix.
//!
//! `exp(ω) = I + (sin θ/θ) ω^× + ((1 - cos θ)/θ²) ω^×²`, `θ = |ω|`; `log` goes through the unit
//! quaternion (largest-pivot conversion, `w ≥ 0` folded) and `θ = 2 atan2(|v|, w)`, accurate up to
//! and at `θ = π`. `Ad_R = R`, `ad_ω = ω^×`, `Ad*_R = Rᵀ`, `ad*_ω = -ω^×`.

use crate::algebra::{Momentum, Twist, skew};
use crate::error::LieError;
use crate::group::{LieGroup, LieJacobians, Renormalize};
use crate::scalar::{Real, Scalar};
use crate::series;
use nalgebra::{Matrix3, Quaternion, Vector3};

/// A rotation `R ∈ SO(3)`. Built only by constructors that guarantee (or check) `RᵀR = I`,
/// `det R = 1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SO3<S: Scalar> {
    m: Matrix3<S>,
}

/// The Hamilton product `a ⊗ b̄` of a quaternion and the conjugate of another (`b̄ = b⁻¹` for
/// unit `b`), over any scalar.
#[inline]
pub fn quaternion_mul_conj<S: Scalar>(a: &Quaternion<S>, b: &Quaternion<S>) -> Quaternion<S> {
    let (aw, ax, ay, az) = (a.coords[3], a.coords[0], a.coords[1], a.coords[2]);
    let (bw, bx, by, bz) = (b.coords[3], b.coords[0], b.coords[1], b.coords[2]);
    Quaternion::new(
        aw * bw + ax * bx + ay * by + az * bz,
        ax * bw - aw * bx - ay * bz + az * by,
        ay * bw - aw * by - az * bx + ax * bz,
        az * bw - aw * bz - ax * by + ay * bx,
    )
}

/// The Hamilton product `a ⊗ b` of two quaternions, over any scalar.
#[inline]
pub fn quaternion_mul<S: Scalar>(a: &Quaternion<S>, b: &Quaternion<S>) -> Quaternion<S> {
    let (aw, ax, ay, az) = (a.coords[3], a.coords[0], a.coords[1], a.coords[2]);
    let (bw, bx, by, bz) = (b.coords[3], b.coords[0], b.coords[1], b.coords[2]);
    Quaternion::new(
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )
}

/// `exp(ω)` as a unit quaternion: `(cos(θ/2), (sin(θ/2)/θ) ω)`, `θ = |ω|`, the rotation of
/// [`SO3::exp`] (up to rounding) without forming a matrix. `sin(θ/2)/θ = ½ sinc(θ²/4)` and
/// `cos(θ/2)` take their series below their switch points (so that the derivative at `ω = 0`
/// is finite: `cos √x` is smooth in `x`, `√x` is not), and from `θ = 1e100` the unit axis is
/// used as in [`SO3::exp`], so that every finite `ω` gives a unit quaternion.
pub fn quaternion_exp<S: Real>(w: &Vector3<S>) -> Quaternion<S> {
    let [qw, qx, qy, qz] = S::branch(|| {
        let t2 = w.dot(w);
        if series::is_large(t2) && w.iter().all(|x| x.is_finite()) {
            let (theta, axis) = series::large_angle(w);
            let h = theta * S::half();
            let s = h.sin();
            [h.cos(), axis[0] * s, axis[1] * s, axis[2] * s]
        } else {
            let h2 = t2 * S::ratio(1, 4);
            let k = series::sinc(h2) * S::half();
            [series::cos_of_sq(h2), w[0] * k, w[1] * k, w[2] * k]
        }
    });
    Quaternion::new(qw, qx, qy, qz)
}

/// `log(q)` of a unit quaternion `(w, v)` as a rotation vector of angle at most π:
/// `±2 atan2(|v|, |w|) v/|v|` with the sign of `w` (`q` and `-q` are one rotation), the series
/// of [`series::two_atan_by`] for small `|v|`; the inverse of [`quaternion_exp`] below π.
pub fn quaternion_log<S: Real>(q: &Quaternion<S>) -> Vector3<S> {
    let [x, y, z] = S::branch(|| {
        let (w, v) = (
            q.coords[3],
            Vector3::new(q.coords[0], q.coords[1], q.coords[2]),
        );
        let (w, v) = if w < S::zero() { (-w, -v) } else { (w, v) };
        let k = series::two_atan_by(v.dot(&v), w);
        [v[0] * k, v[1] * k, v[2] * k]
    });
    Vector3::new(x, y, z)
}

impl SO3<f64> {
    /// The rotation in another scalar type: each entry by `T::from_f64`, which is
    /// exactly for the scalars that hold every `f64` (dual numbers as constants, rationals,
    /// [`Lanes`](crate::Lanes) in every lane, symbolic constants), rounded for `f32`.
    pub fn cast<T: Scalar>(&self) -> SO3<T> {
        SO3 {
            m: self.m.map(T::from_f64),
        }
    }
}

impl<S: Scalar> SO3<S> {
    /// Wraps a matrix the caller knows to be a rotation (no check). Prefer
    /// [`from_matrix`](Self::from_matrix) for data.
    #[inline]
    pub fn from_matrix_unchecked(m: Matrix3<S>) -> Self {
        Self { m }
    }

    /// The rotation matrix.
    #[inline]
    pub fn matrix(&self) -> &Matrix3<S> {
        &self.m
    }

    /// The rotation of a unit quaternion `(w, x, y, z)`, assumed unit (no check, branch-free:
    /// this is the form traced by the code generator).
    #[inline]
    pub fn from_unit_quaternion_unchecked(q: &Quaternion<S>) -> Self {
        let (w, x, y, z) = (q.coords[3], q.coords[0], q.coords[1], q.coords[2]);
        let (x2, y2, z2) = (x + x, y + y, z + z);
        let (xx, yy, zz) = (x * x2, y * y2, z * z2);
        let (xy, xz, yz) = (x * y2, x * z2, y * z2);
        let (wx, wy, wz) = (w * x2, w * y2, w * z2);
        let one = S::one();
        let t = one - xx;
        Self::from_matrix_unchecked(Matrix3::new(
            one - (yy + zz),
            xy - wz,
            xz + wy,
            xy + wz,
            t - zz,
            yz - wx,
            xz - wy,
            yz + wx,
            t - yy,
        ))
    }

    /// `R(q) R(q_d)ᵀ = R(q ⊗ q_d⁻¹)` for unit quaternions: the Hamilton product (28 operations)
    /// and one conversion, instead of two conversions and a matrix product (91). This is how the
    /// code generator forms the error rotation `R_E = R R_dᵀ` (`eq:err_states`).
    #[inline]
    pub fn from_unit_quaternion_ratio_unchecked(q: &Quaternion<S>, q_d: &Quaternion<S>) -> Self {
        Self::from_unit_quaternion_unchecked(&quaternion_mul_conj(q, q_d))
    }

    /// `R = ((w² - |v|²) I + 2 v vᵀ + 2 w v^×) / |q|²` for any nonzero quaternion `q = (w, v)`:
    /// exactly orthogonal in exact arithmetic, for every `q ≠ 0` (no square root).
    #[inline]
    fn from_quaternion_scaled(q: &Quaternion<S>) -> Self {
        let (w, v) = (
            q.coords[3],
            Vector3::new(q.coords[0], q.coords[1], q.coords[2]),
        );
        let n2 = w * w + v.dot(&v);
        let m = Matrix3::identity() * (w * w - v.dot(&v))
            + (v * v.transpose()) * S::two()
            + skew(&v) * (S::two() * w);
        Self::from_matrix_unchecked(m / n2)
    }

    /// The Cayley transform `R = (I - a^×)⁻¹ (I + a^×) = I + 2 (a^× + a^×²)/(1 + |a|²)`:
    /// exactly orthogonal for every `a` in any field, so it gives exact rational rotations.
    /// It is the rotation by `2 atan |a|` about `a`.
    #[inline]
    pub fn cayley(a: &Vector3<S>) -> Self {
        let k = skew(a);
        let c = S::two() / (S::one() + a.dot(a));
        Self::from_matrix_unchecked(Matrix3::identity() + (k + k * k) * c)
    }

    /// The action on points, `R p`.
    #[inline]
    pub fn act(&self, p: &Vector3<S>) -> Vector3<S> {
        self.m * p
    }
}

/// The largest `|aᵢ|` (zero for none).
fn max_abs<'a, S: Real + 'a>(a: impl Iterator<Item = &'a S>) -> S {
    a.fold(S::zero(), |m, x| if x.abs() > m { x.abs() } else { m })
}

/// The cofactor matrix `det(A) A⁻ᵀ`, columns `a₁ × a₂`, `a₂ × a₀`, `a₀ × a₁`.
#[inline]
fn cofactor<S: Scalar>(r: &Matrix3<S>) -> Matrix3<S> {
    let c0 = r.column(1).cross(&r.column(2));
    let c1 = r.column(2).cross(&r.column(0));
    let c2 = r.column(0).cross(&r.column(1));
    Matrix3::from_columns(&[c0, c1, c2])
}

/// `det A = a₀ · (a₁ × a₂)` (columns), for any scalar.
#[inline]
pub(crate) fn det3<S: Scalar>(a: &Matrix3<S>) -> S {
    a.column(0).dot(&a.column(1).cross(&a.column(2)))
}

impl<S: Real> SO3<S> {
    /// A rotation from a matrix, checked: finite entries, `|RᵀR - I|ᵢⱼ ≤`
    /// [`Real::ORTHONORMAL_TOL`] and `det R > 0`. The matrix is stored as given.
    ///
    /// # Errors
    ///
    /// [`LieError::NonFinite`], [`LieError::NotOrthonormal`] beyond the scalar's tolerance, or
    /// [`LieError::NotRightHanded`] for a reflection.
    pub fn from_matrix(m: Matrix3<S>) -> Result<Self, LieError> {
        if !m.iter().all(|x| x.is_finite()) {
            return Err(LieError::NonFinite);
        }
        let e = m.transpose() * m - Matrix3::identity();
        let deviation = e.iter().fold(0.0_f64, |a, x| a.max(x.to_f64().abs()));
        if deviation > S::ORTHONORMAL_TOL {
            return Err(LieError::NotOrthonormal {
                deviation,
                tolerance: S::ORTHONORMAL_TOL,
            });
        }
        let det = det3(&m);
        if det <= S::zero() {
            return Err(LieError::NotRightHanded {
                determinant: det.to_f64(),
            });
        }
        Ok(Self::from_matrix_unchecked(m))
    }

    /// The nearest rotation to a matrix (its orthogonal polar factor), by Higham's scaled Newton
    /// iteration `X ← (γX + γ⁻¹X⁻ᵀ)/2`, `γ = (‖X⁻¹‖_F/‖X‖_F)^½`, on the matrix divided by its
    /// largest entry (the polar factor is invariant under positive scaling, so any finite scale
    /// works). For a matrix that drifted from a rotation this takes two or three iterations.
    ///
    /// Refuses non-finite input, `det ≤ 0` ([`LieError::NotRightHanded`]), a matrix whose
    /// condition number `‖X‖_F‖X⁻¹‖_F` exceeds `1/(1024 ε)` ([`LieError::IllConditioned`]: its
    /// polar factor is not determined in this precision), and, should the iteration not
    /// converge, a result that fails [`from_matrix`](Self::from_matrix)'s check: it never
    /// returns a matrix that is not a rotation.
    ///
    /// ```
    /// use kirchhoff_lie::{LieGroup, SO3, Twist};
    /// use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
    /// let r = SO3::exp(&Twist(Vector3::new(0.3, -1.2, 2.0)));
    /// // a drifted, badly scaled copy
    /// let m = (r.matrix() + Matrix3::repeat(1e-9)) * 1e150;
    /// let n = SO3::from_matrix_normalized(m).unwrap();
    /// assert!((n.matrix() - r.matrix()).abs().max() < 1e-8);
    /// ```
    ///
    /// # Errors
    ///
    /// [`LieError::NonFinite`], [`LieError::NotRightHanded`] (`det ≤ 0`) or
    /// [`LieError::IllConditioned`] when the nearest rotation cannot be determined in this
    /// precision.
    pub fn from_matrix_normalized(m: Matrix3<S>) -> Result<Self, LieError> {
        if !m.iter().all(|x| x.is_finite()) {
            return Err(LieError::NonFinite);
        }
        let scale = max_abs(m.iter());
        if scale == S::zero() {
            return Err(LieError::NotRightHanded { determinant: 0.0 });
        }
        let mut x = m / scale;
        let frobenius = |a: &Matrix3<S>| a.iter().fold(S::zero(), |s, v| s + *v * *v).sqrt();
        let limit = 1.0 / (1024.0 * S::EPSILON);
        for k in 0..100 {
            let det = det3(&x);
            if !det.is_finite() || det <= S::zero() {
                return Err(LieError::NotRightHanded {
                    determinant: det.to_f64(),
                });
            }
            let inv_t = cofactor(&x) / det;
            let (nx, ni) = (frobenius(&x), frobenius(&inv_t));
            if k == 0 && (nx * ni).to_f64() > limit {
                return Err(LieError::IllConditioned {
                    condition: (nx * ni).to_f64(),
                    limit,
                });
            }
            // scaled while far from orthogonal, plain Newton (quadratic) near it
            let gamma = (ni / nx).sqrt();
            let far = (gamma.to_f64() - 1.0).abs() > 1e-2;
            let next = if far {
                (x * gamma + inv_t / gamma) * S::half()
            } else {
                (x + inv_t) * S::half()
            };
            let step = max_abs((next - x).iter()).to_f64();
            x = next;
            if !far && step <= 4.0 * S::EPSILON {
                break;
            }
        }
        // the result must pass the same check as data given as a rotation
        Self::from_matrix(x)
    }

    /// The rotation of a quaternion `(w, x, y, z)`, normalised: any nonzero finite quaternion,
    /// however large or small its norm (it is divided by its largest component first, so `|q|²`
    /// neither overflows nor underflows).
    ///
    /// ```
    /// use kirchhoff_lie::SO3;
    /// use kirchhoff_lie::nalgebra::Quaternion;
    /// let q = Quaternion::new(1.0, 2.0, -0.5, 0.25);
    /// let r = SO3::from_quaternion(&(q * 1e200)).unwrap();
    /// let s = SO3::from_quaternion(&(q * 1e-200)).unwrap();
    /// assert!((r.matrix() - s.matrix()).abs().max() < 1e-15);
    /// ```
    ///
    /// # Errors
    ///
    /// [`LieError::NonFinite`] for a NaN or infinite entry, [`LieError::ZeroQuaternion`] for zero.
    pub fn from_quaternion(q: &Quaternion<S>) -> Result<Self, LieError> {
        if !q.coords.iter().all(|x| x.is_finite()) {
            return Err(LieError::NonFinite);
        }
        let scale = max_abs(q.coords.iter());
        if scale == S::zero() {
            return Err(LieError::ZeroQuaternion);
        }
        Ok(Self::from_quaternion_scaled(&Quaternion::from(
            q.coords / scale,
        )))
    }

    /// The unit quaternion `(w, x, y, z)` with `w ≥ 0`, by the largest-pivot (Shepperd) method:
    /// the pivot is the largest of `1 + tr R, 1 + 2Rᵢᵢ - tr R`, so no division by a small number.
    pub fn to_quaternion(&self) -> Quaternion<S> {
        let c: [S; 4] = S::branch(|| {
            let q = {
                let m = &self.m;
                let (m00, m11, m22) = (m[(0, 0)], m[(1, 1)], m[(2, 2)]);
                let tr = m00 + m11 + m22;
                let quarter = S::ratio(1, 4);
                let q = if tr >= m00 && tr >= m11 && tr >= m22 {
                    let s = (S::one() + tr).sqrt() * S::two(); // s = 4w
                    Quaternion::new(
                        quarter * s,
                        (m[(2, 1)] - m[(1, 2)]) / s,
                        (m[(0, 2)] - m[(2, 0)]) / s,
                        (m[(1, 0)] - m[(0, 1)]) / s,
                    )
                } else if m00 >= m11 && m00 >= m22 {
                    let s = (S::one() + m00 - m11 - m22).sqrt() * S::two(); // s = 4x
                    Quaternion::new(
                        (m[(2, 1)] - m[(1, 2)]) / s,
                        quarter * s,
                        (m[(0, 1)] + m[(1, 0)]) / s,
                        (m[(0, 2)] + m[(2, 0)]) / s,
                    )
                } else if m11 >= m22 {
                    let s = (S::one() + m11 - m00 - m22).sqrt() * S::two(); // s = 4y
                    Quaternion::new(
                        (m[(0, 2)] - m[(2, 0)]) / s,
                        (m[(0, 1)] + m[(1, 0)]) / s,
                        quarter * s,
                        (m[(1, 2)] + m[(2, 1)]) / s,
                    )
                } else {
                    let s = (S::one() + m22 - m00 - m11).sqrt() * S::two(); // s = 4z
                    Quaternion::new(
                        (m[(1, 0)] - m[(0, 1)]) / s,
                        (m[(0, 2)] + m[(2, 0)]) / s,
                        (m[(1, 2)] + m[(2, 1)]) / s,
                        quarter * s,
                    )
                };
                let n = q.coords.dot(&q.coords).sqrt();
                if q.coords[3] < S::zero() {
                    Quaternion::from(-q.coords / n)
                } else {
                    Quaternion::from(q.coords / n)
                }
            };
            [q.coords[0], q.coords[1], q.coords[2], q.coords[3]]
        });
        Quaternion::from(nalgebra::Vector4::new(c[0], c[1], c[2], c[3]))
    }

    /// The rotation by `angle` about the `x` axis.
    pub fn rot_x(angle: S) -> Self {
        let (c, s, o, z) = (angle.cos(), angle.sin(), S::one(), S::zero());
        Self::from_matrix_unchecked(Matrix3::new(o, z, z, z, c, -s, z, s, c))
    }
    /// The rotation by `angle` about the `y` axis.
    pub fn rot_y(angle: S) -> Self {
        let (c, s, o, z) = (angle.cos(), angle.sin(), S::one(), S::zero());
        Self::from_matrix_unchecked(Matrix3::new(c, z, s, z, o, z, -s, z, c))
    }
    /// The rotation by `angle` about the `z` axis.
    pub fn rot_z(angle: S) -> Self {
        let (c, s, o, z) = (angle.cos(), angle.sin(), S::one(), S::zero());
        Self::from_matrix_unchecked(Matrix3::new(c, -s, z, s, c, z, z, z, o))
    }

    /// `exp(ω^×)` as the pair of coefficients `(sin θ/θ, (1 - cos θ)/θ²)`.
    #[inline]
    fn exp_coefficients(theta_sq: S) -> (S, S) {
        (
            series::sinc(theta_sq),
            series::one_minus_cos_by_sq(theta_sq),
        )
    }
}

impl<S: Scalar> LieGroup<3> for SO3<S> {
    type Scalar = S;
    type Algebra = Matrix3<S>;

    #[inline]
    fn identity() -> Self {
        Self::from_matrix_unchecked(Matrix3::identity())
    }
    #[inline]
    fn compose(&self, other: &Self) -> Self {
        Self::from_matrix_unchecked(self.m * other.m)
    }
    #[inline]
    fn inverse(&self) -> Self {
        Self::from_matrix_unchecked(self.m.transpose())
    }
    #[inline]
    fn hat(u: &Twist<S, 3>) -> Matrix3<S> {
        skew(&u.0)
    }
    #[inline]
    fn vee(a: &Matrix3<S>) -> Twist<S, 3> {
        Twist(crate::algebra::unskew(a))
    }
    #[inline]
    fn adjoint_matrix(&self) -> Matrix3<S> {
        self.m
    }
    #[inline]
    fn adjoint(&self, u: &Twist<S, 3>) -> Twist<S, 3> {
        Twist(self.m * u.0)
    }
    #[inline]
    fn coadjoint(&self, p: &Momentum<S, 3>) -> Momentum<S, 3> {
        Momentum(self.m.tr_mul(&p.0))
    }
    #[inline]
    fn ad_matrix(u: &Twist<S, 3>) -> Matrix3<S> {
        skew(&u.0)
    }
    #[inline]
    fn bracket(u: &Twist<S, 3>, v: &Twist<S, 3>) -> Twist<S, 3> {
        Twist(u.0.cross(&v.0))
    }
    #[inline]
    fn coad(u: &Twist<S, 3>, p: &Momentum<S, 3>) -> Momentum<S, 3> {
        Momentum(p.0.cross(&u.0))
    }

    /// `exp(ω^×) = I + (sin θ/θ) ω^× + ((1 - cos θ)/θ²) ω^×²`; from `θ = 1e100`
    /// ([`series::LARGE_ANGLE_SQ`]) as `I + sin θ u^× + (1 - cos θ) u^×²` with the unit axis `u`,
    /// so that every finite `ω` gives a rotation (`θ²` overflows from `θ ≈ 1.3e154`).
    fn exp(u: &Twist<S, 3>) -> Self
    where
        S: Real,
    {
        let w = &u.0;
        let m: [S; 9] = S::branch(|| {
            let t2 = w.dot(w);
            let m = if series::is_large(t2) && w.iter().all(|x| x.is_finite()) {
                let (theta, axis) = series::large_angle(w);
                let (sin, versine) = series::sin_versine(theta);
                let k = skew(&axis);
                Matrix3::identity() + k * sin + k * k * versine
            } else {
                let (a, b) = Self::exp_coefficients(t2);
                let k = skew(w);
                Matrix3::identity() + k * a + k * k * b
            };
            core::array::from_fn(|i| m[i])
        });
        Self::from_matrix_unchecked(Matrix3::from_column_slice(&m))
    }

    fn log(&self) -> Twist<S, 3>
    where
        S: Real,
    {
        let q = self.to_quaternion();
        let v = Vector3::new(q.coords[0], q.coords[1], q.coords[2]);
        Twist(v * series::two_atan_by(v.dot(&v), q.coords[3]))
    }
}

impl<S: Scalar> LieJacobians<3> for SO3<S> {
    fn rotation_angle(u: &Twist<S, 3>) -> Option<S>
    where
        S: Real,
    {
        Some(u.0.dot(&u.0).sqrt())
    }

    /// `J_l(ω) = I + ((1 - cos θ)/θ²) ω^× + ((θ - sin θ)/θ³) ω^×²`.
    fn left_jacobian(u: &Twist<S, 3>) -> Matrix3<S>
    where
        S: Real,
    {
        let t2 = u.0.dot(&u.0);
        let k = skew(&u.0);
        Matrix3::identity()
            + k * series::one_minus_cos_by_sq(t2)
            + k * k * series::theta_minus_sin_by_cube(t2)
    }
    /// `J_l(ω)⁻¹ = I - ½ ω^× + ((1 - (θ/2) cot(θ/2))/θ²) ω^×²`.
    fn left_jacobian_inverse(u: &Twist<S, 3>) -> Matrix3<S>
    where
        S: Real,
    {
        let t2 = u.0.dot(&u.0);
        let k = skew(&u.0);
        Matrix3::identity() - k * S::half() + k * k * series::inv_jacobian_coeff(t2)
    }
}

impl<S: Scalar> SO3<S> {
    /// One Newton step of the polar decomposition, `R ← (R + R⁻ᵀ)/2` with `R⁻ᵀ = cof(R)/det R`:
    /// removes round-off drift quadratically (a matrix `δ` from orthonormal becomes `O(δ²)`).
    /// Branch-free; for a rotation that drifted by many ulps, use
    /// [`from_matrix_normalized`](Self::from_matrix_normalized).
    #[inline]
    pub fn renormalized(&self) -> Self {
        let r = &self.m;
        let inv_t = cofactor(r) / det3(r);
        Self::from_matrix_unchecked((r + inv_t) * S::half())
    }
}

/// The projection the integrators apply after each step ([`Renormalize`]).
impl<S: Scalar> Renormalize for SO3<S> {
    fn renormalized(&self) -> Self {
        self.renormalized()
    }
}
