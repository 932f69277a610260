//! Forward-mode dual numbers `a + b ε`, `ε² = 0`.
//!
//! `Dual<S>` is a [`Scalar`] for every scalar `S` (so `Dual<Rational>` differentiates exactly) and
//! a [`Real`] for every real `S`. Running generic code over `Dual` gives directional derivatives:
//! the reference against which every hand-derived Jacobian and time derivative is tested.

use crate::scalar::{Real, Scalar};
use core::cmp::Ordering;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};
use num_traits::{One, Zero};

/// A dual number `re + du ε` with `ε² = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Dual<S> {
    /// The value.
    pub re: S,
    /// The derivative part.
    pub du: S,
}

impl<S: Scalar> Dual<S> {
    /// `re + du ε`.
    #[inline]
    pub fn new(re: S, du: S) -> Self {
        Self { re, du }
    }
    /// A constant (zero derivative).
    #[inline]
    pub fn constant(re: S) -> Self {
        Self { re, du: S::zero() }
    }
    /// The variable being differentiated along (unit derivative).
    #[inline]
    pub fn variable(re: S) -> Self {
        Self { re, du: S::one() }
    }
}

impl<S: Scalar> Add for Dual<S> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.du + o.du)
    }
}
impl<S: Scalar> Sub for Dual<S> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.du - o.du)
    }
}
impl<S: Scalar> Mul for Dual<S> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::new(self.re * o.re, self.re * o.du + self.du * o.re)
    }
}
impl<S: Scalar> Div for Dual<S> {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        // the real part is the quotient itself (the plain code's bits); the reciprocal is
        // shared by every direction's dual part
        let q = self.re / o.re;
        let inv = S::one() / o.re;
        Self::new(q, (self.du - q * o.du) * inv)
    }
}
impl<S: Scalar> Neg for Dual<S> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.re, -self.du)
    }
}
macro_rules! assign_ops {
    ($($tr:ident $f:ident $op:tt),*) => {$(
        impl<S: Scalar> $tr for Dual<S> {
            #[inline]
            fn $f(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    )*};
}
assign_ops!(AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /);

impl<S: Scalar> Zero for Dual<S> {
    #[inline]
    fn zero() -> Self {
        Self::constant(S::zero())
    }
    #[inline]
    fn is_zero(&self) -> bool {
        self.re.is_zero() && self.du.is_zero()
    }
}
impl<S: Scalar> One for Dual<S> {
    #[inline]
    fn one() -> Self {
        Self::constant(S::one())
    }
}

impl<S: Scalar> Scalar for Dual<S> {
    #[inline]
    fn from_i32(n: i32) -> Self {
        Self::constant(S::from_i32(n))
    }
    #[inline]
    fn from_f64(x: f64) -> Self {
        Self::constant(S::from_f64(x))
    }
}

impl<S: Real> PartialOrd for Dual<S> {
    /// Orders by the real part, so that branches are taken as for `S`.
    #[inline]
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        self.re.partial_cmp(&o.re)
    }
}

impl<S: Real> Real for Dual<S> {
    const EPSILON: f64 = S::EPSILON;
    const EPS_ROOT: [f64; 8] = S::EPS_ROOT;
    const ORTHONORMAL_TOL: f64 = S::ORTHONORMAL_TOL;
    #[inline]
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        Self::new(r, self.du / (r + r))
    }
    #[inline]
    fn sin(self) -> Self {
        Self::new(self.re.sin(), self.du * self.re.cos())
    }
    #[inline]
    fn cos(self) -> Self {
        Self::new(self.re.cos(), -self.du * self.re.sin())
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        let d = x.re * x.re + self.re * self.re;
        Self::new(self.re.atan2(x.re), (x.re * self.du - self.re * x.du) / d)
    }
    #[inline]
    fn abs(self) -> Self {
        if self.re < S::zero() { -self } else { self }
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self.re.to_f64()
    }
    #[inline]
    /// Whether the real part is finite: like every decision on a dual number, this one is
    /// the real part's, so that the dual parts follow the branch the value takes (and a
    /// traced Jacobian's branches are its value's).
    fn is_finite(self) -> bool {
        self.re.is_finite()
    }
    /// The real and the dual parts, each branched by `S` (the branches are decided by the
    /// real parts, so both take the same sides).
    #[inline]
    fn branch<const N: usize>(f: impl Fn() -> [Self; N]) -> [Self; N] {
        let re = S::branch(|| f().map(|d| d.re));
        let du = S::branch(|| f().map(|d| d.du));
        core::array::from_fn(|i| Self::new(re[i], du[i]))
    }
}
