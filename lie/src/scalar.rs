//! The scalar traits every group operation is generic over.
//!
//! * [`Scalar`]: a field (`+ - * /`, exact small integer constants). Everything the controller
//!   uses — compose, inverse, Ad, ad, their duals, hat, vee, the action on points, matrix
//!   products — needs only this, contains no branch, and can therefore be traced by a symbolic
//!   scalar or evaluated exactly over the rationals.
//! * [`Real`]: an ordered [`Scalar`] with the transcendental functions needed by exp, log and the
//!   Jacobians. Their branches (series near zero) compare through this trait, with switch points
//!   chosen per floating type from [`Real::EPS_ROOT`], so they keep working for dual numbers.

use core::fmt::Debug;
use core::ops::Neg;
use nalgebra::{ClosedAddAssign, ClosedDivAssign, ClosedMulAssign, ClosedSubAssign};
use num_traits::{One, Zero};

/// A field scalar: `f64`, `f32`, dual numbers, exact rationals or symbolic expressions.
///
/// All operations are branch-free. `Copy` is required so that generic code reads like the math;
/// arbitrary-size types (big rationals, expression graphs) implement it as handles.
pub trait Scalar:
    nalgebra::Scalar
    + Copy
    + Debug
    + Zero
    + One
    + ClosedAddAssign
    + ClosedSubAssign
    + ClosedMulAssign
    + ClosedDivAssign
    + Neg<Output = Self>
{
    /// The integer `n`, exactly.
    fn from_i32(n: i32) -> Self;

    /// A value given as an `f64` (a parameter, a gain). Exact types convert the binary value
    /// exactly; symbolic types make a constant.
    fn from_f64(x: f64) -> Self;

    /// The exact ratio `num / den` (`den != 0`).
    #[inline]
    fn ratio(num: i32, den: i32) -> Self {
        Self::from_i32(num) / Self::from_i32(den)
    }

    /// `2`.
    #[inline]
    fn two() -> Self {
        Self::one() + Self::one()
    }

    /// `1/2`.
    #[inline]
    fn half() -> Self {
        Self::ratio(1, 2)
    }
}

/// An ordered scalar with the functions exp, log and the Jacobians need.
///
/// Implemented by `f64`, `f32` and [`Dual`](crate::Dual) over either. Comparisons of a dual number
/// compare its real part, so branches are taken as for the underlying float.
pub trait Real: Scalar + PartialOrd {
    /// Machine epsilon of the underlying floating-point type.
    const EPSILON: f64;
    /// `EPS_ROOT[n] = EPSILON^(1/(n+1))`: the switch point of a series truncated after order `n`
    /// (its first neglected term is below `EPSILON` there).
    const EPS_ROOT: [f64; 8];
    /// The tolerance of validating constructors: a matrix is accepted as a rotation when every
    /// entry of `RᵀR - I` is at most this in magnitude (`1e-9` for `f64`, `1e-4` for `f32`).
    const ORTHONORMAL_TOL: f64;

    /// Square root.
    fn sqrt(self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Four-quadrant arctangent of `self / x`.
    fn atan2(self, x: Self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// The (real part of the) value as an `f64`.
    fn to_f64(self) -> f64;
    /// Whether the value (and every derivative part) is finite.
    fn is_finite(self) -> bool;

    /// Evaluates `f`, a computation that branches on values of this scalar, as `N` values.
    /// For a float it is `f()`. A traced scalar (the code generator's) traces each side of each
    /// branch `f` takes and joins them here, so that the branches of one computation do not
    /// multiply with those of the next: the library wraps each of its branching computations
    /// (the series switch points, the large-angle and finiteness fallbacks, the pivot of a
    /// quaternion) in one.
    #[inline(always)]
    fn branch<const N: usize>(f: impl Fn() -> [Self; N]) -> [Self; N] {
        f()
    }
}

macro_rules! impl_float {
    ($t:ty, $sqrt:path, $sin:path, $cos:path, $atan2:path, $fabs:path, $tol:expr, $roots:expr) => {
        impl Scalar for $t {
            #[inline(always)]
            fn from_i32(n: i32) -> Self {
                n as $t
            }
            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn ratio(num: i32, den: i32) -> Self {
                num as $t / den as $t
            }
            #[inline(always)]
            fn two() -> Self {
                2.0
            }
            #[inline(always)]
            fn half() -> Self {
                0.5
            }
        }
        impl Real for $t {
            const EPSILON: f64 = <$t>::EPSILON as f64;
            const EPS_ROOT: [f64; 8] = $roots;
            const ORTHONORMAL_TOL: f64 = $tol;
            #[inline(always)]
            fn sqrt(self) -> Self {
                $sqrt(self)
            }
            #[inline(always)]
            fn sin(self) -> Self {
                $sin(self)
            }
            #[inline(always)]
            fn cos(self) -> Self {
                $cos(self)
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                $atan2(self, x)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                $fabs(self)
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
        }
    };
}

// EPS_ROOT[n] = EPSILON^(1/(n+1)); checked against `libm::pow` in the tests.
impl_float!(
    f64,
    libm::sqrt,
    libm::sin,
    libm::cos,
    libm::atan2,
    libm::fabs,
    1e-9,
    [
        2.220446049250313e-16,
        1.4901161193847656e-8,
        6.055454452393343e-6,
        1.220703125e-4,
        7.40095979741405e-4,
        2.460783300575925e-3,
        5.8046651919412065e-3,
        1.1048543456039806e-2,
    ]
);
impl_float!(
    f32,
    libm::sqrtf,
    libm::sinf,
    libm::cosf,
    libm::atan2f,
    libm::fabsf,
    1e-4,
    [
        1.1920928955078125e-7,
        3.4526698300124393e-4,
        4.92156660115185e-3,
        1.8581361171917516e-2,
        4.123462221165294e-2,
        7.015387801933583e-2,
        1.0254191950095476e-1,
        1.363134665831572e-1,
    ]
);
