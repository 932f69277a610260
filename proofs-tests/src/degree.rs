//! A degree-bounding scalar: runs the same generic code and bounds, for every value, the degree
//! of the numerator of the rational function of the sampled parameters that it is. This gives
//! the `D` of the Schwartz–Zippel bound used by the exact checks.
//!
//! A value is tracked as `N / Πₖ fₖ^{eₖ}`: a numerator degree bound and the exponents of the
//! "atomic" denominators `fₖ` created by divisions (each division by a value with numerator
//! degree `n` creates an atom of degree `n`). Sums take the least common multiple of the
//! denominators (exponentwise maximum), so a long sum over a shared denominator (the entries of
//! a Cayley rotation) does not inflate the bound. Every rule is an upper bound of the degree of
//! the true (unreduced) numerator.

use kirchhoff_lie::Scalar;
use num_traits::{One, Zero};
use std::cell::RefCell;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

const ATOMS: usize = 24;

thread_local! {
    static ATOM_DEGREES: RefCell<Vec<u32>> = const { RefCell::new(Vec::new()) };
}

/// Degree bounds of a rational function of the sampled parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Deg {
    /// Numerator degree bound.
    pub num: u32,
    den: [u8; ATOMS],
    /// The value is exactly zero (the constant 0, or a product with it).
    zero: bool,
}

fn den_degree(d: &[u8; ATOMS]) -> u32 {
    ATOM_DEGREES.with(|a| {
        let a = a.borrow();
        d.iter().zip(a.iter()).map(|(e, g)| *e as u32 * g).sum()
    })
}

impl Deg {
    /// A sampled parameter: degree 1.
    pub fn var() -> Deg {
        Deg {
            num: 1,
            den: [0; ATOMS],
            zero: false,
        }
    }
    /// Forgets the atoms of a previous computation.
    pub fn reset() {
        ATOM_DEGREES.with(|a| a.borrow_mut().clear());
    }
    /// Denominator degree bound.
    pub fn den(&self) -> u32 {
        den_degree(&self.den)
    }
    fn sum(self, o: Deg) -> Deg {
        if self.zero {
            return o;
        }
        if o.zero {
            return self;
        }
        let mut l = [0u8; ATOMS];
        for (k, v) in l.iter_mut().enumerate() {
            *v = self.den[k].max(o.den[k]);
        }
        let dl = den_degree(&l);
        let a = self.num.saturating_add(dl - self.den());
        let b = o.num.saturating_add(dl - o.den());
        Deg {
            num: a.max(b),
            den: l,
            zero: false,
        }
    }
}

impl Add for Deg {
    type Output = Deg;
    fn add(self, o: Deg) -> Deg {
        self.sum(o)
    }
}
impl Sub for Deg {
    type Output = Deg;
    fn sub(self, o: Deg) -> Deg {
        self.sum(o)
    }
}
impl Mul for Deg {
    type Output = Deg;
    fn mul(self, o: Deg) -> Deg {
        if self.zero || o.zero {
            return Deg::zero();
        }
        let mut d = self.den;
        for (k, v) in d.iter_mut().enumerate() {
            *v = v.saturating_add(o.den[k]);
        }
        Deg {
            num: self.num.saturating_add(o.num),
            den: d,
            zero: false,
        }
    }
}
impl Div for Deg {
    type Output = Deg;
    fn div(self, o: Deg) -> Deg {
        if self.zero {
            return self;
        }
        // a/b = (a_n b_d)/(a_d b_n): b's numerator becomes a new atom
        let num = self.num.saturating_add(o.den());
        let mut den = self.den;
        if o.num > 0 {
            let id = ATOM_DEGREES.with(|a| {
                let mut a = a.borrow_mut();
                a.push(o.num);
                a.len() - 1
            });
            assert!(id < ATOMS, "more than {ATOMS} divisions: enlarge ATOMS");
            den[id] = 1;
        }
        Deg {
            num,
            den,
            zero: false,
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
        Deg {
            zero: true,
            ..Deg::default()
        }
    }
    fn is_zero(&self) -> bool {
        self.zero
    }
}
impl One for Deg {
    fn one() -> Deg {
        Deg::default()
    }
}
impl Scalar for Deg {
    fn from_i32(n: i32) -> Deg {
        Deg {
            zero: n == 0,
            ..Deg::default()
        }
    }
    fn from_f64(x: f64) -> Deg {
        Deg {
            zero: x == 0.0,
            ..Deg::default()
        }
    }
}
