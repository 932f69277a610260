//! A degree-bounding scalar: runs the same generic code and bounds, for every value, the degrees
//! of the numerator and denominator of the rational function of the sampled parameters that it
//! is. This gives the `D` of the Schwartz–Zippel bound used by the exact checks.

use kirchhoff_lie::Scalar;
use num_traits::{One, Zero};
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// Upper bounds on the degrees of numerator and denominator (as polynomials in the sampled
/// parameters, the fraction not reduced).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Deg {
    /// Numerator degree bound.
    pub num: u32,
    /// Denominator degree bound.
    pub den: u32,
}

impl Deg {
    /// A sampled parameter: degree 1.
    pub fn var() -> Deg {
        Deg { num: 1, den: 0 }
    }
}

impl Add for Deg {
    type Output = Deg;
    fn add(self, o: Deg) -> Deg {
        Deg {
            num: (self.num + o.den).max(o.num + self.den),
            den: self.den + o.den,
        }
    }
}
impl Sub for Deg {
    type Output = Deg;
    /// The same bound as for a sum.
    fn sub(self, o: Deg) -> Deg {
        Deg {
            num: (self.num + o.den).max(o.num + self.den),
            den: self.den + o.den,
        }
    }
}
impl Mul for Deg {
    type Output = Deg;
    fn mul(self, o: Deg) -> Deg {
        Deg {
            num: self.num + o.num,
            den: self.den + o.den,
        }
    }
}
impl Div for Deg {
    type Output = Deg;
    fn div(self, o: Deg) -> Deg {
        Deg {
            num: self.num + o.den,
            den: self.den + o.num,
        }
    }
}
impl Neg for Deg {
    type Output = Deg;
    fn neg(self) -> Deg {
        self
    }
}
macro_rules! assign {
    ($($tr:ident $f:ident $op:tt),*) => {$(
        impl $tr for Deg {
            fn $f(&mut self, o: Deg) {
                *self = *self $op o;
            }
        }
    )*};
}
assign!(AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /);

impl Zero for Deg {
    fn zero() -> Deg {
        Deg::default()
    }
    fn is_zero(&self) -> bool {
        // never treated as an exact zero: bounds stay valid on every branch-free path
        false
    }
}
impl One for Deg {
    fn one() -> Deg {
        Deg::default()
    }
}
impl Scalar for Deg {
    fn from_i32(_: i32) -> Deg {
        Deg::default()
    }
    fn from_f64(_: f64) -> Deg {
        Deg::default()
    }
}
