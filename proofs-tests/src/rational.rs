//! An exact rational scalar for the generic code: `Q` is a `Copy` handle into a thread-local
//! arena of arbitrary-precision rationals (`num_rational::BigRational`).
//!
//! Every operation is exact. Run a computation inside [`Q::scope`], which frees the values it
//! created when it returns (handles must not escape the scope).

use kirchhoff_lie::Scalar;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};
use std::cell::RefCell;
use std::fmt;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

thread_local! {
    static ARENA: RefCell<Vec<BigRational>> = const { RefCell::new(Vec::new()) };
}

/// An exact rational number (a handle; see the module documentation).
#[derive(Clone, Copy)]
pub struct Q(u32);

impl Q {
    fn push(v: BigRational) -> Q {
        ARENA.with(|a| {
            let mut a = a.borrow_mut();
            a.push(v);
            Q((a.len() - 1) as u32)
        })
    }
    /// The value.
    pub fn value(self) -> BigRational {
        ARENA.with(|a| a.borrow()[self.0 as usize].clone())
    }
    /// `n / d`.
    pub fn new(n: i64, d: i64) -> Q {
        Q::push(BigRational::new(BigInt::from(n), BigInt::from(d)))
    }
    /// Runs `f` and frees every value it created.
    pub fn scope<R>(f: impl FnOnce() -> R) -> R {
        let mark = ARENA.with(|a| a.borrow().len());
        let r = f();
        ARENA.with(|a| a.borrow_mut().truncate(mark));
        r
    }
    fn bin(self, o: Q, f: impl FnOnce(&BigRational, &BigRational) -> BigRational) -> Q {
        let v = ARENA.with(|a| {
            let a = a.borrow();
            f(&a[self.0 as usize], &a[o.0 as usize])
        });
        Q::push(v)
    }
    /// The value as an `f64` (num-rational's conversion: integer division, rounded once).
    pub fn to_f64(self) -> f64 {
        ARENA.with(|a| a.borrow()[self.0 as usize].to_f64().unwrap_or(f64::NAN))
    }
    /// Whether the value is exactly zero.
    pub fn is_exactly_zero(self) -> bool {
        ARENA.with(|a| a.borrow()[self.0 as usize].is_zero())
    }
}

impl fmt::Debug for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.value())
    }
}
impl PartialEq for Q {
    fn eq(&self, o: &Q) -> bool {
        ARENA.with(|a| {
            let a = a.borrow();
            a[self.0 as usize] == a[o.0 as usize]
        })
    }
}

impl Add for Q {
    type Output = Q;
    fn add(self, o: Q) -> Q {
        self.bin(o, |a, b| a + b)
    }
}
impl Sub for Q {
    type Output = Q;
    fn sub(self, o: Q) -> Q {
        self.bin(o, |a, b| a - b)
    }
}
impl Mul for Q {
    type Output = Q;
    fn mul(self, o: Q) -> Q {
        self.bin(o, |a, b| a * b)
    }
}
impl Div for Q {
    type Output = Q;
    fn div(self, o: Q) -> Q {
        self.bin(o, |a, b| a / b)
    }
}
impl Neg for Q {
    type Output = Q;
    fn neg(self) -> Q {
        Q::push(-self.value())
    }
}
macro_rules! assign {
    ($($tr:ident $f:ident $op:tt),*) => {$(
        impl $tr for Q {
            fn $f(&mut self, o: Q) {
                *self = *self $op o;
            }
        }
    )*};
}
assign!(AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /);

impl Zero for Q {
    fn zero() -> Q {
        Q::push(BigRational::zero())
    }
    fn is_zero(&self) -> bool {
        self.is_exactly_zero()
    }
}
impl One for Q {
    fn one() -> Q {
        Q::push(BigRational::one())
    }
}

impl Scalar for Q {
    fn from_i32(n: i32) -> Q {
        Q::new(n as i64, 1)
    }
    /// Exact: every finite `f64` is a dyadic rational.
    fn from_f64(x: f64) -> Q {
        Q::push(BigRational::from_float(x).expect("a finite f64"))
    }
}
