//! [`Lanes`]: `L` independent values side by side, a [`Scalar`] whose every operation is one
//! element-wise operation (structure of arrays).
//!
//! Generic code that needs only [`Scalar`] (compose, inverse, Ad, ad, their duals, the action on
//! points, matrix products, the tracking law) runs over `Lanes<f64, L>` on `L` states at once:
//! lane `l` of every result is, bit for bit, what the same code computes over `f64` from lane `l`
//! of the inputs (each lane sees the same IEEE operations in the same order), and the compiler
//! can vectorise every operation without shuffles. [`Pack`] moves values of the library's types
//! in and out of lanes.
//!
//! `Lanes` is not a [`Real`](crate::Real): a comparison of `L` values has no single answer, so
//! code that branches (exp, log and their series switches) runs lane by lane.
//!
//! ```
//! use kirchhoff_lie::lanes::{Lanes, Pack};
//! use kirchhoff_lie::{LieGroup, SE3, SO3};
//! use kirchhoff_lie::nalgebra::Vector3;
//!
//! let a = [
//!     SE3::new(SO3::rot_x(0.3), Vector3::new(1.0, 2.0, 3.0)),
//!     SE3::new(SO3::rot_z(-2.0), Vector3::new(0.5, 0.0, -1.0)),
//! ];
//! let b = [SE3::new(SO3::rot_y(1.0), Vector3::zeros()), SE3::identity()];
//! // both products at once: SE3<Lanes<f64, 2>>
//! let ab = SE3::pack(&a).compose(&SE3::pack(&b));
//! for l in 0..2 {
//!     assert_eq!(SE3::unpack(&ab, l), a[l].compose(&b[l])); // bit for bit
//! }
//! ```

use crate::algebra::{Momentum, Twist};
use crate::cotangent::Cotangent;
use crate::group::LieGroup;
use crate::scalar::Scalar;
use crate::se2::SE2;
use crate::se3::SE3;
use crate::so2::SO2;
use crate::so3::SO3;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};
use nalgebra::SMatrix;
use num_traits::{One, Zero};

/// `L` independent values of `T` side by side; every operation acts lane by lane (`==` holds
/// when every lane is equal, as for arrays).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes<T, const L: usize>(pub [T; L]);

impl<T: Scalar, const L: usize> Lanes<T, L> {
    /// The same value in every lane.
    #[inline(always)]
    pub fn splat(x: T) -> Self {
        Self([x; L])
    }
    /// Lane `l` is `f(l)`.
    #[inline(always)]
    pub fn from_fn(f: impl FnMut(usize) -> T) -> Self {
        Self(core::array::from_fn(f))
    }
    /// Lane `l`. Panics unless `l < L`, as indexing an array does.
    #[inline(always)]
    pub fn lane(&self, l: usize) -> T {
        self.0[l]
    }
}

macro_rules! binary {
    ($op:ident, $f:ident, $opa:ident, $fa:ident) => {
        impl<T: Scalar, const L: usize> $op for Lanes<T, L> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                Self(core::array::from_fn(|l| $op::$f(self.0[l], o.0[l])))
            }
        }
        impl<T: Scalar, const L: usize> $opa for Lanes<T, L> {
            #[inline(always)]
            fn $fa(&mut self, o: Self) {
                *self = $op::$f(*self, o);
            }
        }
    };
}
binary!(Add, add, AddAssign, add_assign);
binary!(Sub, sub, SubAssign, sub_assign);
binary!(Mul, mul, MulAssign, mul_assign);
binary!(Div, div, DivAssign, div_assign);

impl<T: Scalar, const L: usize> Neg for Lanes<T, L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self(self.0.map(|x| -x))
    }
}
impl<T: Scalar, const L: usize> Zero for Lanes<T, L> {
    #[inline(always)]
    fn zero() -> Self {
        Self::splat(T::zero())
    }
    /// Every lane is zero.
    fn is_zero(&self) -> bool {
        self.0.iter().all(T::is_zero)
    }
}
impl<T: Scalar, const L: usize> One for Lanes<T, L> {
    #[inline(always)]
    fn one() -> Self {
        Self::splat(T::one())
    }
}

impl<T: Scalar, const L: usize> Scalar for Lanes<T, L> {
    #[inline(always)]
    fn from_i32(n: i32) -> Self {
        Self::splat(T::from_i32(n))
    }
    #[inline(always)]
    fn from_f64(x: f64) -> Self {
        Self::splat(T::from_f64(x))
    }
    #[inline(always)]
    fn ratio(num: i32, den: i32) -> Self {
        Self::splat(T::ratio(num, den))
    }
    #[inline(always)]
    fn two() -> Self {
        Self::splat(T::two())
    }
    #[inline(always)]
    fn half() -> Self {
        Self::splat(T::half())
    }
}

/// A value of scalars `T` that packs into [`Lanes`]: `L` values become one whose scalars are
/// `Lanes<T, L>`, and lane `l` unpacks again (`unpack(&pack(v), l) == v[l]`).
pub trait Pack<const L: usize>: Sized {
    /// The packed type (`Self` with `Lanes<T, L>` for its scalars).
    type Packed;
    /// `L` values side by side.
    fn pack(values: &[Self; L]) -> Self::Packed;
    /// Lane `l` of a packed value. Panics unless `l < L`, as indexing an array does.
    fn unpack(packed: &Self::Packed, l: usize) -> Self;
}

macro_rules! pack_float {
    ($($t:ty),*) => {$(
        impl<const L: usize> Pack<L> for $t {
            type Packed = Lanes<$t, L>;
            #[inline]
            fn pack(values: &[Self; L]) -> Lanes<$t, L> {
                Lanes(*values)
            }
            #[inline]
            fn unpack(packed: &Lanes<$t, L>, l: usize) -> Self {
                packed.0[l]
            }
        }
    )*};
}
pack_float!(f64, f32);

impl<T, const R: usize, const C: usize, const L: usize> Pack<L> for SMatrix<T, R, C>
where
    T: Scalar + Pack<L, Packed = Lanes<T, L>>,
{
    type Packed = SMatrix<Lanes<T, L>, R, C>;
    #[inline]
    fn pack(values: &[Self; L]) -> Self::Packed {
        SMatrix::from_fn(|i, j| Lanes::from_fn(|l| values[l][(i, j)]))
    }
    #[inline]
    fn unpack(packed: &Self::Packed, l: usize) -> Self {
        packed.map(|x| x.0[l])
    }
}

macro_rules! pack_algebra {
    ($($name:ident),*) => {$(
        impl<T, const N: usize, const L: usize> Pack<L> for $name<T, N>
        where
            T: Scalar + Pack<L, Packed = Lanes<T, L>>,
        {
            type Packed = $name<Lanes<T, L>, N>;
            #[inline]
            fn pack(values: &[Self; L]) -> Self::Packed {
                $name(Pack::pack(&values.map(|v| v.0)))
            }
            #[inline]
            fn unpack(packed: &Self::Packed, l: usize) -> Self {
                $name(Pack::unpack(&packed.0, l))
            }
        }
    )*};
}
pack_algebra!(Twist, Momentum);

impl<T: Scalar + Pack<L, Packed = Lanes<T, L>>, const L: usize> Pack<L> for SO3<T> {
    type Packed = SO3<Lanes<T, L>>;
    #[inline]
    fn pack(values: &[Self; L]) -> Self::Packed {
        SO3::from_matrix_unchecked(Pack::pack(&values.map(|v| *v.matrix())))
    }
    #[inline]
    fn unpack(packed: &Self::Packed, l: usize) -> Self {
        SO3::from_matrix_unchecked(Pack::unpack(packed.matrix(), l))
    }
}

impl<T: Scalar + Pack<L, Packed = Lanes<T, L>>, const L: usize> Pack<L> for SO2<T> {
    type Packed = SO2<Lanes<T, L>>;
    #[inline]
    fn pack(values: &[Self; L]) -> Self::Packed {
        SO2::from_complex_unchecked(
            Lanes::from_fn(|l| values[l].re()),
            Lanes::from_fn(|l| values[l].im()),
        )
    }
    #[inline]
    fn unpack(packed: &Self::Packed, l: usize) -> Self {
        SO2::from_complex_unchecked(packed.re().0[l], packed.im().0[l])
    }
}

macro_rules! pack_euclidean {
    ($($name:ident),*) => {$(
        impl<T: Scalar + Pack<L, Packed = Lanes<T, L>>, const L: usize> Pack<L> for $name<T> {
            type Packed = $name<Lanes<T, L>>;
            #[inline]
            fn pack(values: &[Self; L]) -> Self::Packed {
                $name::new(
                    Pack::pack(&values.map(|v| v.rotation)),
                    Pack::pack(&values.map(|v| v.translation)),
                )
            }
            #[inline]
            fn unpack(packed: &Self::Packed, l: usize) -> Self {
                $name::new(
                    Pack::unpack(&packed.rotation, l),
                    Pack::unpack(&packed.translation, l),
                )
            }
        }
    )*};
}
pack_euclidean!(SE3, SE2);

impl<G, const N: usize, const L: usize> Pack<L> for Cotangent<G, N>
where
    G: LieGroup<N> + Pack<L>,
    G::Packed: LieGroup<N>,
    Momentum<G::Scalar, N>: Pack<L, Packed = Momentum<<G::Packed as LieGroup<N>>::Scalar, N>>,
{
    type Packed = Cotangent<G::Packed, N>;
    #[inline]
    fn pack(values: &[Self; L]) -> Self::Packed {
        Cotangent::new(
            Pack::pack(&values.map(|v| v.q)),
            Pack::pack(&values.map(|v| v.p)),
        )
    }
    #[inline]
    fn unpack(packed: &Self::Packed, l: usize) -> Self {
        Cotangent::new(Pack::unpack(&packed.q, l), Pack::unpack(&packed.p, l))
    }
}
