//! The traced scalar as an `f32`: the same graph nodes as [`Expr`], with `f32`'s switch points
//! and tolerances ([`Real::EPS_ROOT`]) and constants rounded and folded in `f32`, so that a body
//! over [`Real`] traced for the `f32` code computes exactly what the generic `f32` code
//! computes on each path (its `f64` trace switches where `f64` code does, which is elsewhere).

use crate::expr::{Expr, single_precision};
use kirchhoff_lie::{Real, Scalar};
use num_traits::{One, Zero};
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A symbolic `f32`: a handle into the thread's graph, as [`Expr`] is.
#[derive(Clone, Copy, Debug)]
pub struct Expr32(pub Expr);

impl PartialEq for Expr32 {
    fn eq(&self, o: &Self) -> bool {
        self.0 == o.0
    }
}

impl PartialOrd for Expr32 {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        self.0.partial_cmp(&o.0)
    }
    fn lt(&self, o: &Self) -> bool {
        self.0 < o.0
    }
    fn le(&self, o: &Self) -> bool {
        self.0 <= o.0
    }
    fn gt(&self, o: &Self) -> bool {
        self.0 > o.0
    }
    fn ge(&self, o: &Self) -> bool {
        self.0 >= o.0
    }
}

macro_rules! binary {
    ($($tr:ident $f:ident $atr:ident $af:ident),*) => {$(
        impl $tr for Expr32 {
            type Output = Expr32;
            fn $f(self, o: Expr32) -> Expr32 {
                single_precision(|| Expr32(self.0.$f(o.0)))
            }
        }
        impl $atr for Expr32 {
            fn $af(&mut self, o: Expr32) {
                *self = self.$f(o);
            }
        }
    )*};
}
binary!(
    Add add AddAssign add_assign,
    Sub sub SubAssign sub_assign,
    Mul mul MulAssign mul_assign,
    Div div DivAssign div_assign
);

impl Neg for Expr32 {
    type Output = Expr32;
    fn neg(self) -> Expr32 {
        single_precision(|| Expr32(-self.0))
    }
}

impl Zero for Expr32 {
    fn zero() -> Self {
        Expr32(Expr::constant(0.0))
    }
    fn is_zero(&self) -> bool {
        self.0.is_zero()
    }
}

impl One for Expr32 {
    fn one() -> Self {
        Expr32(Expr::constant(1.0))
    }
}

impl Scalar for Expr32 {
    fn from_i32(n: i32) -> Self {
        Expr32(Expr::constant(f64::from(n as f32)))
    }
    fn from_f64(x: f64) -> Self {
        Expr32(Expr::constant(f64::from(x as f32)))
    }
    fn ratio(num: i32, den: i32) -> Self {
        Expr32(Expr::constant(f64::from(num as f32 / den as f32)))
    }
    fn two() -> Self {
        Expr32(Expr::constant(2.0))
    }
    fn half() -> Self {
        Expr32(Expr::constant(0.5))
    }
}

impl Real for Expr32 {
    const EPSILON: f64 = <f32 as Real>::EPSILON;
    const EPS_ROOT: [f64; 8] = <f32 as Real>::EPS_ROOT;
    const ORTHONORMAL_TOL: f64 = <f32 as Real>::ORTHONORMAL_TOL;
    fn sqrt(self) -> Self {
        single_precision(|| Expr32(self.0.sqrt()))
    }
    fn sin(self) -> Self {
        single_precision(|| Expr32(self.0.sin()))
    }
    fn cos(self) -> Self {
        single_precision(|| Expr32(self.0.cos()))
    }
    fn atan2(self, x: Self) -> Self {
        single_precision(|| Expr32(self.0.atan2(x.0)))
    }
    fn abs(self) -> Self {
        single_precision(|| Expr32(self.0.abs()))
    }
    fn to_f64(self) -> f64 {
        self.0.to_f64()
    }
    fn is_finite(self) -> bool {
        self.0.is_finite()
    }
    fn branch<const N: usize>(f: impl Fn() -> [Self; N]) -> [Self; N] {
        Expr::branch(|| f().map(|x| x.0)).map(Expr32)
    }
}
