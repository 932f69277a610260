//! Lie-algebra elements ("twists") and their duals ("momenta", "wrenches"), kept apart by type.
//!
//! A [`Twist`] lives in the Lie algebra `g ≅ ℝᴺ`; a [`Momentum`] (alias [`Wrench`]) lives in the dual
//! `g* ≅ ℝᴺ`. They meet only through the duality pairing `⟨P, u⟩ = Pᵀu` ([`Momentum::pair`]).
//! `Ad_X` acts on twists, `Ad*_X = (Ad_X)ᵀ` on momenta, so `⟨Ad*_X P, u⟩ = ⟨P, Ad_X u⟩`.
//! For SE(3) both are ordered rotation first: `u = (ω, v)`, `P = (π, p)`, `W = (τ, f)`.
//!
//! Mixing them does not compile:
//! ```compile_fail
//! use kirchhoff_lie::{LieGroup, Twist, SO3};
//! let u = Twist::<f64, 3>::zero();
//! let p: kirchhoff_lie::Momentum<f64, 3> = SO3::identity().adjoint(&u); // Ad gives a Twist
//! ```

use crate::scalar::Scalar;
use core::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};
use nalgebra::{Matrix3, SVector, Vector3};

macro_rules! algebra_vector {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $name<S: Scalar, const N: usize>(pub SVector<S, N>);

        impl<S: Scalar, const N: usize> $name<S, N> {
            /// Wraps coordinates.
            #[inline]
            pub fn from_vector(v: SVector<S, N>) -> Self {
                Self(v)
            }
            /// The coordinates.
            #[inline]
            pub fn vector(&self) -> &SVector<S, N> {
                &self.0
            }
            /// The zero element.
            #[inline]
            pub fn zero() -> Self {
                Self(SVector::zeros())
            }
            /// The `i`-th basis element (`i < N`; a larger `i` gives zero).
            #[inline]
            pub fn basis(i: usize) -> Self {
                Self(SVector::from_fn(|r, _| if r == i { S::one() } else { S::zero() }))
            }
            /// Coordinates from a function of the index.
            #[inline]
            pub fn from_fn(f: impl FnMut(usize) -> S) -> Self {
                let mut f = f;
                Self(SVector::from_fn(|r, _| f(r)))
            }
            /// Coordinate `i` (zero past the end: no panic).
            #[inline]
            pub fn get(&self, i: usize) -> S {
                self.0.get(i).copied().unwrap_or_else(S::zero)
            }
        }
        impl<const N: usize> $name<f64, N> {
            /// The element in another scalar type (each coordinate by `T::from_f64`: exact
            /// for dual numbers, rationals, lanes and symbolic constants, rounded for `f32`).
            #[inline]
            pub fn cast<T: Scalar>(&self) -> $name<T, N> {
                $name(self.0.map(T::from_f64))
            }
        }
        impl<S: Scalar, const N: usize> Add for $name<S, N> {
            type Output = Self;
            #[inline]
            fn add(self, o: Self) -> Self {
                Self(self.0 + o.0)
            }
        }
        impl<S: Scalar, const N: usize> Sub for $name<S, N> {
            type Output = Self;
            #[inline]
            fn sub(self, o: Self) -> Self {
                Self(self.0 - o.0)
            }
        }
        impl<S: Scalar, const N: usize> AddAssign for $name<S, N> {
            #[inline]
            fn add_assign(&mut self, o: Self) {
                self.0 += o.0;
            }
        }
        impl<S: Scalar, const N: usize> SubAssign for $name<S, N> {
            #[inline]
            fn sub_assign(&mut self, o: Self) {
                self.0 -= o.0;
            }
        }
        impl<S: Scalar, const N: usize> Neg for $name<S, N> {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                Self(-self.0)
            }
        }
        impl<S: Scalar, const N: usize> Mul<S> for $name<S, N> {
            type Output = Self;
            #[inline]
            fn mul(self, s: S) -> Self {
                Self(self.0 * s)
            }
        }
        impl<S: Scalar> $name<S, 6> {
            /// Splits into the rotational and the translational part.
            #[inline]
            pub fn split(&self) -> (Vector3<S>, Vector3<S>) {
                let v = &self.0;
                (Vector3::new(v[0], v[1], v[2]), Vector3::new(v[3], v[4], v[5]))
            }
            /// Joins a rotational and a translational part.
            #[inline]
            pub fn join(a: Vector3<S>, b: Vector3<S>) -> Self {
                Self(SVector::<S, 6>::new(a.x, a.y, a.z, b.x, b.y, b.z))
            }
        }
    };
}

algebra_vector!(
    /// An element `u` of the Lie algebra `g ≅ ℝᴺ`: a velocity, a perturbation, a rotation vector.
    /// For SE(3), `u = (ω, v)` (angular first).
    Twist
);
algebra_vector!(
    /// An element `P` of the dual algebra `g* ≅ ℝᴺ`: a momentum, or a wrench.
    /// For SE(3), `P = (π, p)` (angular first).
    Momentum
);

/// A wrench `W = (τ, f)` is an element of the dual algebra, like a momentum.
pub type Wrench<S, const N: usize> = Momentum<S, N>;

impl<S: Scalar, const N: usize> Momentum<S, N> {
    /// The duality pairing `⟨P, u⟩ = Pᵀ u`.
    #[inline]
    pub fn pair(&self, u: &Twist<S, N>) -> S {
        self.0.dot(&u.0)
    }
}

/// `a^×`: the skew-symmetric matrix with `a^× b = a × b`.
#[inline]
pub fn skew<S: Scalar>(a: &Vector3<S>) -> Matrix3<S> {
    let z = S::zero();
    Matrix3::new(z, -a.z, a.y, a.z, z, -a.x, -a.y, a.x, z)
}

/// `(A)^∨` of a skew-symmetric `A`: reads `(A₃₂, A₁₃, A₂₁)`, the inverse of [`skew`].
#[inline]
pub fn unskew<S: Scalar>(a: &Matrix3<S>) -> Vector3<S> {
    Vector3::new(a[(2, 1)], a[(0, 2)], a[(1, 0)])
}

/// `ℙ_so(3)(A)^∨ = ((A - Aᵀ)/2)^∨` (`eq:so3_proj`), computed without forming the projection.
///
/// It is the gradient of a trace: `tr(A v^×) = -2 ℙ_so(3)(A)^∨ · v` (`eq:trace_id`, whose printed
/// sign is wrong, see `docs/errata.md`), which gives the rotational part of `∇Φ`.
#[inline]
pub fn skew_part_vee<S: Scalar>(a: &Matrix3<S>) -> Vector3<S> {
    let h = S::half();
    Vector3::new(
        (a[(2, 1)] - a[(1, 2)]) * h,
        (a[(0, 2)] - a[(2, 0)]) * h,
        (a[(1, 0)] - a[(0, 1)]) * h,
    )
}
