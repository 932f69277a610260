//! SO(2), planar rotations, stored as a unit complex number `z = cos θ + i sin θ`.
//!
//! ```text
//! hat(ω) = [[0, -ω], [ω, 0]]     Ad_R = 1     ad_ω = 0     Ad*_R = 1     ad*_ω = 0
//! exp(ω) = (cos ω, sin ω)        log(z) = atan2(sin θ, cos θ) ∈ (-π, π]
//! J_l = J_r = 1
//! ```
//!
//! The group is abelian, so `Ad` is the identity and the bracket vanishes; it is here so that
//! planar controllers (SE(2) ⋉ se(2)*, a heading loop on SO(2) ⋉ ℝ) use the same interface as
//! the 3D ones.
//!
//! ```
//! use kirchhoff_lie::{LieGroup, SO2, Twist};
//! use kirchhoff_lie::nalgebra::Vector1;
//! let r = SO2::exp(&Twist(Vector1::new(3.0)));
//! let s = SO2::exp(&Twist(Vector1::new(0.5)));
//! // angles add, and log wraps into (-π, π]
//! let w = r.compose(&s).log();
//! assert!((w.0[0] - (3.5 - 2.0 * std::f64::consts::PI)).abs() < 1e-15);
//! ```

use crate::algebra::{Momentum, Twist};
use crate::error::LieError;
use crate::group::{InvariantForm, JacobianDerivative, LieGroup, LieJacobians, Renormalize};
use crate::scalar::{Real, Scalar};
use nalgebra::{Matrix1, Matrix2, Vector2};

/// A planar rotation `R ∈ SO(2)`, stored as `(cos θ, sin θ)`. Built only by constructors that
/// guarantee (or check) `cos² θ + sin² θ = 1`: [`from_angle`](Self::from_angle) for every finite
/// angle (its domain; [`try_from_angle`](Self::try_from_angle) checks it), the others for every
/// input they accept.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SO2<S: Scalar> {
    re: S,
    im: S,
}

impl SO2<f64> {
    /// The rotation in another scalar type: each entry by `T::from_f64`, which is
    /// exactly for the scalars that hold every `f64` (dual numbers as constants, rationals,
    /// [`Lanes`](crate::Lanes) in every lane, symbolic constants), rounded for `f32`.
    pub fn cast<T: Scalar>(&self) -> SO2<T> {
        SO2 {
            re: T::from_f64(self.re),
            im: T::from_f64(self.im),
        }
    }
}

impl<S: Scalar> SO2<S> {
    /// Wraps `(cos θ, sin θ)` the caller knows to be a unit complex number (no check). Prefer
    /// [`from_complex`](Self::from_complex) for data.
    #[inline]
    pub fn from_complex_unchecked(re: S, im: S) -> Self {
        Self { re, im }
    }
    /// `cos θ`.
    #[inline]
    pub fn re(&self) -> S {
        self.re
    }
    /// `sin θ`.
    #[inline]
    pub fn im(&self) -> S {
        self.im
    }
    /// The rotation matrix `[[cos θ, -sin θ], [sin θ, cos θ]]`.
    #[inline]
    pub fn matrix(&self) -> Matrix2<S> {
        Matrix2::new(self.re, -self.im, self.im, self.re)
    }
    /// The action on points, `R p`.
    #[inline]
    pub fn act(&self, p: &Vector2<S>) -> Vector2<S> {
        Vector2::new(
            self.re * p[0] - self.im * p[1],
            self.im * p[0] + self.re * p[1],
        )
    }
    /// The inverse action, `Rᵀ p`.
    #[inline]
    pub fn act_inverse(&self, p: &Vector2<S>) -> Vector2<S> {
        Vector2::new(
            self.re * p[0] + self.im * p[1],
            -self.im * p[0] + self.re * p[1],
        )
    }
    /// One Newton step towards unit modulus, `z ← z (3 - |z|²)/2`: removes round-off drift
    /// quadratically (branch-free, no square root).
    #[inline]
    pub fn renormalized(&self) -> Self {
        let n2 = self.re * self.re + self.im * self.im;
        let f = (S::from_i32(3) - n2) * S::half();
        Self::from_complex_unchecked(self.re * f, self.im * f)
    }
}

impl<S: Real> SO2<S> {
    /// The rotation by `angle` (rad), for a finite angle (any size: the sine and cosine are
    /// reduced exactly). A NaN or infinite angle has no rotation and gives a NaN element; where
    /// the angle comes from outside, [`try_from_angle`](Self::try_from_angle) refuses it.
    #[inline]
    pub fn from_angle(angle: S) -> Self {
        Self::from_complex_unchecked(angle.cos(), angle.sin())
    }
    /// The rotation by `angle` (rad), checked: [`LieError::NonFinite`] for a NaN or infinite
    /// angle.
    ///
    /// ```
    /// use kirchhoff_lie::{LieError, SO2};
    /// let r = SO2::try_from_angle(1e300_f64).unwrap(); // any finite angle, reduced exactly
    /// assert!((r.re().hypot(r.im()) - 1.0).abs() < 1e-15);
    /// assert_eq!(SO2::try_from_angle(f64::INFINITY), Err(LieError::NonFinite));
    /// assert_eq!(SO2::try_from_angle(f64::NAN), Err(LieError::NonFinite));
    /// ```
    ///
    /// # Errors
    ///
    /// [`LieError::NonFinite`] when the angle is NaN or infinite.
    pub fn try_from_angle(angle: S) -> Result<Self, LieError> {
        if !angle.is_finite() {
            return Err(LieError::NonFinite);
        }
        Ok(Self::from_angle(angle))
    }
    /// The angle `θ ∈ (-π, π]`: a half turn is `π`, whatever the sign of its zero imaginary
    /// part (`atan2(-0, -1) = -π`, which is outside the range, is mapped to `π`). A rotation
    /// just below the negative real axis (a negative imaginary part, however small) has an
    /// angle just above `-π`, which can round to `-π` itself.
    ///
    /// ```
    /// use kirchhoff_lie::{LieGroup, SO2};
    /// let half = SO2::from_complex(-1.0, 0.0).unwrap(); // a half turn exactly
    /// assert_eq!(half.inverse().angle(), std::f64::consts::PI); // (-1, -0): still π
    /// // just below the negative real axis the angle is near -π, however it rounds
    /// assert!(SO2::from_complex(-1.0_f64, -1e-300).unwrap().angle() < 0.0);
    /// assert!(SO2::from_complex(-1.0_f32, -1e-20).unwrap().angle() < 0.0);
    /// ```
    #[inline]
    pub fn angle(&self) -> S {
        let [angle] = S::branch(|| {
            let a = self.im.atan2(self.re);
            // only `im = -0` is the angle π itself: a negative `im` however small is an angle
            // above -π, which `atan2` may round to -π
            [
                if self.im == S::zero() && a <= -S::from_f64(core::f64::consts::PI) {
                    a + S::from_f64(2.0 * core::f64::consts::PI)
                } else {
                    a
                },
            ]
        });
        angle
    }
    /// The rotation of any nonzero finite complex number `re + i im`, normalised (divided by
    /// its larger component first, so that `|z|²` neither overflows nor underflows).
    ///
    /// ```
    /// use kirchhoff_lie::SO2;
    /// let r = SO2::from_complex(3e200_f64, 4e200).unwrap();
    /// assert!((r.re() - 0.6).abs() < 1e-15 && (r.im() - 0.8).abs() < 1e-15);
    /// assert!(SO2::from_complex(0.0_f64, 0.0).is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// [`LieError::NonFinite`] for a NaN or infinite part, [`LieError::ZeroComplex`] for zero.
    pub fn from_complex(re: S, im: S) -> Result<Self, LieError> {
        if !(re.is_finite() && im.is_finite()) {
            return Err(LieError::NonFinite);
        }
        let scale = if re.abs() > im.abs() {
            re.abs()
        } else {
            im.abs()
        };
        if scale == S::zero() {
            return Err(LieError::ZeroComplex);
        }
        let (a, b) = (re / scale, im / scale);
        let n = (a * a + b * b).sqrt();
        Ok(Self::from_complex_unchecked(a / n, b / n))
    }
    /// A rotation from a matrix, checked: finite entries, `|RᵀR - I|ᵢⱼ ≤`
    /// [`Real::ORTHONORMAL_TOL`] and `det R > 0`. Stored as the first column.
    ///
    /// # Errors
    ///
    /// [`LieError::NonFinite`], [`LieError::NotOrthonormal`] beyond the scalar's tolerance, or
    /// [`LieError::NotRightHanded`] for a reflection.
    pub fn from_matrix(m: Matrix2<S>) -> Result<Self, LieError> {
        if !m.iter().all(|x| x.is_finite()) {
            return Err(LieError::NonFinite);
        }
        let e = m.transpose() * m - Matrix2::identity();
        let deviation = e.iter().fold(0.0_f64, |a, x| a.max(x.to_f64().abs()));
        if deviation > S::ORTHONORMAL_TOL {
            return Err(LieError::NotOrthonormal {
                deviation,
                tolerance: S::ORTHONORMAL_TOL,
            });
        }
        let det = m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)];
        if det <= S::zero() {
            return Err(LieError::NotRightHanded {
                determinant: det.to_f64(),
            });
        }
        Ok(Self::from_complex_unchecked(m[(0, 0)], m[(1, 0)]))
    }
}

impl<S: Scalar> LieGroup<1> for SO2<S> {
    type Scalar = S;
    type Algebra = Matrix2<S>;

    #[inline]
    fn identity() -> Self {
        Self::from_complex_unchecked(S::one(), S::zero())
    }
    #[inline]
    fn compose(&self, o: &Self) -> Self {
        Self::from_complex_unchecked(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    #[inline]
    fn inverse(&self) -> Self {
        Self::from_complex_unchecked(self.re, -self.im)
    }
    #[inline]
    fn hat(u: &Twist<S, 1>) -> Matrix2<S> {
        let w = u.0[0];
        Matrix2::new(S::zero(), -w, w, S::zero())
    }
    #[inline]
    fn vee(a: &Matrix2<S>) -> Twist<S, 1> {
        Twist::from_fn(|_| a[(1, 0)])
    }
    #[inline]
    fn adjoint_matrix(&self) -> Matrix1<S> {
        Matrix1::identity()
    }
    #[inline]
    fn adjoint(&self, u: &Twist<S, 1>) -> Twist<S, 1> {
        *u
    }
    #[inline]
    fn coadjoint(&self, p: &Momentum<S, 1>) -> Momentum<S, 1> {
        *p
    }
    #[inline]
    fn ad_matrix(_: &Twist<S, 1>) -> Matrix1<S> {
        Matrix1::zeros()
    }
    #[inline]
    fn bracket(_: &Twist<S, 1>, _: &Twist<S, 1>) -> Twist<S, 1> {
        Twist::zero()
    }
    #[inline]
    fn coad(_: &Twist<S, 1>, _: &Momentum<S, 1>) -> Momentum<S, 1> {
        Momentum::zero()
    }
    fn exp(u: &Twist<S, 1>) -> Self
    where
        S: Real,
    {
        Self::from_angle(u.0[0])
    }
    /// `atan2(sin θ, cos θ) ∈ (-π, π]`: exact at `±π` and accurate at every angle.
    fn log(&self) -> Twist<S, 1>
    where
        S: Real,
    {
        Twist::from_fn(|_| self.angle())
    }
}

impl<S: Scalar> LieJacobians<1> for SO2<S> {
    /// `J_l = 1` (the group is abelian).
    fn left_jacobian(_: &Twist<S, 1>) -> Matrix1<S>
    where
        S: Real,
    {
        Matrix1::identity()
    }
    /// `J_l⁻¹ = 1`.
    fn left_jacobian_inverse(_: &Twist<S, 1>) -> Matrix1<S>
    where
        S: Real,
    {
        Matrix1::identity()
    }
}

/// `DJ_l = 0`: `J_l` is constant.
impl<S: Scalar> JacobianDerivative<1> for SO2<S> {
    fn left_jacobian_derivative(_: &Twist<S, 1>, _: &Twist<S, 1>) -> Matrix1<S>
    where
        S: Real,
    {
        Matrix1::zeros()
    }
    /// `K = 1` (`ad = 0`).
    fn invariant_form() -> Option<InvariantForm<S, 1>> {
        Some(InvariantForm::involution(Matrix1::identity()))
    }
}

/// The projection the integrators apply after each step ([`Renormalize`]).
impl<S: Scalar> Renormalize for SO2<S> {
    fn renormalized(&self) -> Self {
        self.renormalized()
    }
}
