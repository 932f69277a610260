//! What an argument or an output of a generated function can be, and how it is stored.
//!
//! A generated function takes plain arrays; the traced body sees the library's own types. A
//! [`Kind`] connects the two: its storage (a scalar, a vector or a row-major matrix, and what
//! the entries mean), how the typed value is read from the stored entries, and, for Jacobians
//! ([`Perturb`]), how the value moves along a tangent direction.
//!
//! | type in the body | storage | tangent (Jacobian columns) |
//! | --- | --- | --- |
//! | `S` (a scalar) | `T` | itself |
//! | `SMatrix<S, R, C>` (`Vector3<S>`, `Matrix3<S>`, …) | `[T; R]` if `C = 1`, else `[[T; C]; R]` (row-major) | the entries, row-major |
//! | `Twist<S, N>`, `Momentum<S, N>` | `[T; N]` | the coordinates |
//! | `SO2<S>` | `[cos θ, sin θ]` | `δθ`: `R exp(δθ)` |
//! | `SE2<S>` | `[cos θ, sin θ, x, y]` | `(δθ, δv₁, δv₂)`: `Q exp(δξ)`, rotation first |
//! | `SO3<S>`, [`QuatRotation<S>`] | unit quaternion `[x, y, z, w]` | `δθ`: `R exp(δθ^×)` |
//! | `SE3<S>` | `[x, y, z, w, t₁, t₂, t₃]` (quaternion, translation) | `(δθ, δv)`: `Q exp(δξ)`, rotation first |
//! | `SO2Cotangent<S>`, `SE2Cotangent<S>`, `SO3Cotangent<S>`, `SE3Cotangent<S>` | `G`'s storage, then the `N` momentum coordinates | `G`'s tangent, then the momentum |
//!
//! Every group is perturbed **on the right**, `X ⊕ δ = X exp(δ)` (Solà's convention): the
//! tangent is the body frame. Group values are read as given, without renormalising: a
//! quaternion of norm `1 + δ` moves the result by `O(δ)`, as documented on each generated
//! argument. Outputs ([`Output`]) are scalars, vectors, matrices, twists and momenta, a rotation as
//! its quaternion ([`QuatRotation`], whose Jacobian rows are its tangent `δθ`), and tuples of
//! these (one flat vector); other group values are written as their components, for example a
//! rotation matrix as a `Matrix3`.

use kirchhoff_lie::nalgebra::{Matrix3, Quaternion, SMatrix, Vector2, Vector3};
use kirchhoff_lie::{
    Cotangent, Dual, Momentum, Real, SE2, SE3, SO2, SO3, Scalar, Twist, quaternion_mul_conj, skew,
};

/// The storage of an argument or output: a scalar, `[T; n]`, or `[[T; c]; r]` (row-major).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// A scalar.
    Scalar,
    /// `[T; n]`.
    Vector(usize),
    /// `[[T; c]; r]` (row-major).
    Matrix(usize, usize),
}

impl Shape {
    /// Number of entries.
    pub const fn len(self) -> usize {
        match self {
            Shape::Scalar => 1,
            Shape::Vector(n) => n,
            Shape::Matrix(r, c) => r * c,
        }
    }
    /// Whether the shape has no entries.
    pub const fn is_empty(self) -> bool {
        self.len() == 0
    }
}

/// A type a traced body can take as an argument: how it is stored and read.
///
/// Implemented for the scalar itself, nalgebra's fixed-size matrices and vectors, the library's
/// twists and momenta, SO(2), SE(2), SO(3), SE(3), their cotangent states, and
/// [`QuatRotation`]. To add a kind, implement this and [`Perturb`] (and [`Store`] for values a
/// test fills in).
pub trait Kind<S: Scalar>: Sized + Clone {
    /// The storage.
    const SHAPE: Shape;
    /// The dimension of the tangent space (the number of Jacobian columns).
    const DOF: usize;
    /// Whether it is a group element (perturbed by `exp`, not entry by entry).
    const GROUP: bool;
    /// What the stored entries are (stated in the generated documentation).
    const LAYOUT: &'static str;
    /// The value of the stored entries (`entries.len() == SHAPE.len()`).
    fn read(entries: &[S]) -> Self;
    /// The entries, if they are the tangent coordinates themselves (plain kinds; `None` for a
    /// group): what an affine recomposition subtracts.
    fn coordinates(&self) -> Option<Vec<S>>;
}

/// A kind whose value can be moved along a tangent direction, for forward-mode Jacobians.
pub trait Perturb<S: Scalar>: Kind<Dual<S>> {
    /// `self ⊕ ε e e_j` to first order in `ε` (the dual part), for `j < DOF`: the right
    /// perturbation `X exp(ε e e_j)` of a group element, `x + ε e e_j` otherwise. It adds to
    /// the dual part `self` already has, so that perturbations along several directions, each
    /// with its own seed `e`, compose (what a Jacobian traced in one pass with symbolic seeds,
    /// then read off backwards, needs).
    fn perturb_by(&self, j: usize, e: S) -> Self;
    /// `self ⊕ ε e_j`: [`Perturb::perturb_by`] with the seed 1.
    fn perturb(&self, j: usize) -> Self {
        self.perturb_by(j, S::one())
    }
}

/// A kind whose value can be written back to storage (with the functions of a [`Real`]
/// scalar): what tests and callers use to fill generated arguments from library values.
pub trait Store<S: Real>: Kind<S> {
    /// Appends the stored entries.
    fn store(&self, out: &mut Vec<S>);
}

/// A type a traced body can return: its storage and entries, and the rows its Jacobian has.
pub trait Output<S: Scalar>: Sized {
    /// The storage.
    const SHAPE: Shape;
    /// The Jacobian's rows: one per entry, or for a group value its tangent coordinates.
    const ROWS: usize = Self::SHAPE.len();
    /// Appends the entries (row-major).
    fn entries(&self, out: &mut Vec<S>);
    /// Appends the Jacobian's rows of one column from the entries' `value` and their
    /// derivative `d` along it: `d` itself, or for a group value the tangent coordinates of the
    /// motion (for a rotation `R exp(δθ)`, the `δθ` that moves `R` by `d`).
    fn rows<T: Scalar>(value: &[T], d: &[T], out: &mut Vec<T>) {
        let _ = value;
        out.extend_from_slice(d);
    }
}

/// Several outputs returned as one, a tuple of up to four: their entries in order, one flat
/// vector; the Jacobian's rows are each part's rows in order.
///
/// ```
/// # use kirchhoff_codegen::{Output, Outputs, QuatRotation, Shape};
/// # use kirchhoff_codegen::kirchhoff_lie::nalgebra::{Quaternion, Vector3};
/// type Step = Outputs<(QuatRotation<f64>, Vector3<f64>)>;
/// assert_eq!(<Step as Output<f64>>::SHAPE, Shape::Vector(7));
/// assert_eq!(<Step as Output<f64>>::ROWS, 6);
/// let step: Step = Outputs((
///     QuatRotation::from_quaternion_unchecked(Quaternion::identity()),
///     Vector3::x(),
/// ));
/// let mut entries = Vec::new();
/// step.entries(&mut entries);
/// assert_eq!(entries, [0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0]);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Outputs<T>(pub T);

macro_rules! tuple_output {
    ($(($($t:ident $v:ident),*)),*) => {$(
        impl<S: Scalar, $($t: Output<S>),*> Output<S> for Outputs<($($t,)*)> {
            const SHAPE: Shape = Shape::Vector(0 $(+ $t::SHAPE.len())*);
            const ROWS: usize = 0 $(+ $t::ROWS)*;
            fn entries(&self, out: &mut Vec<S>) {
                let ($($v,)*) = &self.0;
                $($v.entries(out);)*
            }
            fn rows<T: Scalar>(value: &[T], d: &[T], out: &mut Vec<T>) {
                let mut at = 0;
                $(
                    let n = $t::SHAPE.len();
                    $t::rows(&value[at..at + n], &d[at..at + n], out);
                    at += n;
                )*
                let _ = at;
            }
        }
    )*};
}
tuple_output!((A a, B b), (A a, B b, C c), (A a, B b, C c, D dd));

/// `ε e`: the direction `e` as a dual number.
fn seed<S: Scalar>(e: S) -> Dual<S> {
    Dual::new(S::zero(), e)
}

// --- scalars ---------------------------------------------------------------------------------

impl<S: Scalar> Kind<S> for S {
    const SHAPE: Shape = Shape::Scalar;
    const DOF: usize = 1;
    const GROUP: bool = false;
    const LAYOUT: &'static str = "a scalar";
    fn read(e: &[S]) -> Self {
        e[0]
    }
    fn coordinates(&self) -> Option<Vec<S>> {
        Some(vec![*self])
    }
}
impl<S: Scalar> Perturb<S> for Dual<S> {
    fn perturb_by(&self, _: usize, e: S) -> Self {
        Dual::new(self.re, self.du + e)
    }
}
impl<S: Real> Store<S> for S {
    fn store(&self, out: &mut Vec<S>) {
        out.push(*self);
    }
}
impl<S: Scalar> Output<S> for S {
    const SHAPE: Shape = Shape::Scalar;
    fn entries(&self, out: &mut Vec<S>) {
        out.push(*self);
    }
}

// --- matrices and vectors --------------------------------------------------------------------

const fn matrix_shape(r: usize, c: usize) -> Shape {
    if c == 1 {
        Shape::Vector(r)
    } else {
        Shape::Matrix(r, c)
    }
}

impl<S: Scalar, const R: usize, const C: usize> Kind<S> for SMatrix<S, R, C> {
    const SHAPE: Shape = matrix_shape(R, C);
    const DOF: usize = R * C;
    const GROUP: bool = false;
    const LAYOUT: &'static str = if C == 1 { "entries" } else { "row-major" };
    fn read(e: &[S]) -> Self {
        Self::from_row_slice(e)
    }
    fn coordinates(&self) -> Option<Vec<S>> {
        let mut v = Vec::new();
        Output::entries(self, &mut v);
        Some(v)
    }
}
impl<S: Scalar, const R: usize, const C: usize> Perturb<S> for SMatrix<Dual<S>, R, C> {
    fn perturb_by(&self, j: usize, e: S) -> Self {
        let mut m = *self;
        if j < R * C {
            m[(j / C, j % C)].du += e;
        }
        m
    }
}
impl<S: Real, const R: usize, const C: usize> Store<S> for SMatrix<S, R, C> {
    fn store(&self, out: &mut Vec<S>) {
        Output::entries(self, out);
    }
}
impl<S: Scalar, const R: usize, const C: usize> Output<S> for SMatrix<S, R, C> {
    const SHAPE: Shape = matrix_shape(R, C);
    fn entries(&self, out: &mut Vec<S>) {
        for i in 0..R {
            for j in 0..C {
                out.push(self[(i, j)]);
            }
        }
    }
}

macro_rules! coordinates {
    ($($t:ident),*) => {$(
        impl<S: Scalar, const N: usize> Kind<S> for $t<S, N> {
            const SHAPE: Shape = Shape::Vector(N);
            const DOF: usize = N;
            const GROUP: bool = false;
            const LAYOUT: &'static str = "coordinates";
            fn read(e: &[S]) -> Self {
                $t::from_fn(|i| e[i])
            }
            fn coordinates(&self) -> Option<Vec<S>> {
                Some(self.0.iter().copied().collect())
            }
        }
        impl<S: Scalar, const N: usize> Perturb<S> for $t<Dual<S>, N> {
            fn perturb_by(&self, j: usize, e: S) -> Self {
                $t(self.0.perturb_by(j, e))
            }
        }
        impl<S: Real, const N: usize> Store<S> for $t<S, N> {
            fn store(&self, out: &mut Vec<S>) {
                out.extend(self.0.iter().copied());
            }
        }
        impl<S: Scalar, const N: usize> Output<S> for $t<S, N> {
            const SHAPE: Shape = Shape::Vector(N);
            fn entries(&self, out: &mut Vec<S>) {
                out.extend(self.0.iter().copied());
            }
        }
    )*};
}
coordinates!(Twist, Momentum);

// --- groups ----------------------------------------------------------------------------------

fn quaternion<S: Scalar>(e: &[S]) -> Quaternion<S> {
    Quaternion::new(e[3], e[0], e[1], e[2])
}

fn store_quaternion<S: Real>(r: &SO3<S>, out: &mut Vec<S>) {
    let q = r.to_quaternion();
    out.extend([q.coords[0], q.coords[1], q.coords[2], q.coords[3]]);
}

/// `R (I + ε e_j^×)`: the right perturbation of a rotation matrix, exact to first order.
fn perturb_so3<S: Scalar>(r: &SO3<Dual<S>>, j: usize, s: S) -> SO3<Dual<S>> {
    let mut e = Vector3::zeros();
    if j < 3 {
        e[j] = seed(s);
    }
    SO3::from_matrix_unchecked(r.matrix() * (Matrix3::identity() + skew(&e)))
}

/// `R (1 + ε e i)`: the right perturbation of a unit complex number.
fn perturb_so2<S: Scalar>(r: &SO2<Dual<S>>, e: S) -> SO2<Dual<S>> {
    let (c, s) = (r.re(), r.im());
    let e = seed(e);
    SO2::from_complex_unchecked(c - e * s, s + e * c)
}

impl<S: Scalar> Kind<S> for SO2<S> {
    const SHAPE: Shape = Shape::Vector(2);
    const DOF: usize = 1;
    const GROUP: bool = true;
    const LAYOUT: &'static str = "unit complex number `[cos θ, sin θ]`";
    fn read(e: &[S]) -> Self {
        SO2::from_complex_unchecked(e[0], e[1])
    }
    fn coordinates(&self) -> Option<Vec<S>> {
        None
    }
}
impl<S: Scalar> Perturb<S> for SO2<Dual<S>> {
    fn perturb_by(&self, j: usize, e: S) -> Self {
        if j == 0 { perturb_so2(self, e) } else { *self }
    }
}
impl<S: Real> Store<S> for SO2<S> {
    fn store(&self, out: &mut Vec<S>) {
        out.extend([self.re(), self.im()]);
    }
}

impl<S: Scalar> Kind<S> for SE2<S> {
    const SHAPE: Shape = Shape::Vector(4);
    const DOF: usize = 3;
    const GROUP: bool = true;
    const LAYOUT: &'static str = "`[cos θ, sin θ, x₁, x₂]`";
    fn read(e: &[S]) -> Self {
        SE2::new(
            SO2::from_complex_unchecked(e[0], e[1]),
            Vector2::new(e[2], e[3]),
        )
    }
    fn coordinates(&self) -> Option<Vec<S>> {
        None
    }
}
impl<S: Scalar> Perturb<S> for SE2<Dual<S>> {
    fn perturb_by(&self, j: usize, e: S) -> Self {
        // Q exp(ε e_j) = (R (1 + ε δθ), x + ε R δv) to first order
        let mut q = *self;
        match j {
            0 => q.rotation = perturb_so2(&self.rotation, e),
            1 | 2 => {
                let mut v = Vector2::zeros();
                v[j - 1] = seed(e);
                q.translation += self.rotation.act(&v);
            }
            _ => {}
        }
        q
    }
}
impl<S: Real> Store<S> for SE2<S> {
    fn store(&self, out: &mut Vec<S>) {
        self.rotation.store(out);
        out.extend(self.translation.iter().copied());
    }
}

impl<S: Scalar> Kind<S> for SO3<S> {
    const SHAPE: Shape = Shape::Vector(4);
    const DOF: usize = 3;
    const GROUP: bool = true;
    const LAYOUT: &'static str = "unit quaternion `[x, y, z, w]`";
    fn read(e: &[S]) -> Self {
        SO3::from_unit_quaternion_unchecked(&quaternion(e))
    }
    fn coordinates(&self) -> Option<Vec<S>> {
        None
    }
}
impl<S: Scalar> Perturb<S> for SO3<Dual<S>> {
    fn perturb_by(&self, j: usize, e: S) -> Self {
        perturb_so3(self, j, e)
    }
}
impl<S: Real> Store<S> for SO3<S> {
    fn store(&self, out: &mut Vec<S>) {
        store_quaternion(self, out);
    }
}

impl<S: Scalar> Kind<S> for SE3<S> {
    const SHAPE: Shape = Shape::Vector(7);
    const DOF: usize = 6;
    const GROUP: bool = true;
    const LAYOUT: &'static str = "`[x, y, z, w, t₁, t₂, t₃]` (unit quaternion, translation)";
    fn read(e: &[S]) -> Self {
        SE3::new(
            SO3::from_unit_quaternion_unchecked(&quaternion(e)),
            Vector3::new(e[4], e[5], e[6]),
        )
    }
    fn coordinates(&self) -> Option<Vec<S>> {
        None
    }
}
impl<S: Scalar> Perturb<S> for SE3<Dual<S>> {
    fn perturb_by(&self, j: usize, e: S) -> Self {
        // Q exp(ε e_j) = (R (I + ε δθ^×), x + ε R δv) to first order
        let mut q = *self;
        if j < 3 {
            q.rotation = perturb_so3(&self.rotation, j, e);
        } else if j < 6 {
            let mut v = Vector3::zeros();
            v[j - 3] = seed(e);
            q.translation += self.rotation.act(&v);
        }
        q
    }
}
impl<S: Real> Store<S> for SE3<S> {
    fn store(&self, out: &mut Vec<S>) {
        store_quaternion(&self.rotation, out);
        out.extend(self.translation.iter().copied());
    }
}

// one impl per group (a generic `Cotangent<G, N>` would overlap the scalar's blanket impl)
macro_rules! cotangent {
    ($($g:ident, $n:literal);*) => {$(
        impl<S: Scalar> Kind<S> for Cotangent<$g<S>, $n> {
            const SHAPE: Shape = Shape::Vector(<$g<S> as Kind<S>>::SHAPE.len() + $n);
            const DOF: usize = <$g<S> as Kind<S>>::DOF + $n;
            const GROUP: bool = true;
            const LAYOUT: &'static str =
                "the configuration's storage, then the momentum coordinates";
            fn read(e: &[S]) -> Self {
                let k = <$g<S> as Kind<S>>::SHAPE.len();
                Cotangent::new(<$g<S>>::read(&e[..k]), Momentum::from_fn(|i| e[k + i]))
            }
            fn coordinates(&self) -> Option<Vec<S>> {
                None
            }
        }
        impl<S: Scalar> Perturb<S> for Cotangent<$g<Dual<S>>, $n> {
            fn perturb_by(&self, j: usize, e: S) -> Self {
                let mut x = *self;
                let k = <$g<Dual<S>> as Kind<Dual<S>>>::DOF;
                if j < k {
                    x.q = self.q.perturb_by(j, e);
                } else {
                    x.p = self.p.perturb_by(j - k, e);
                }
                x
            }
        }
        impl<S: Real> Store<S> for Cotangent<$g<S>, $n> {
            fn store(&self, out: &mut Vec<S>) {
                self.q.store(out);
                out.extend(self.p.0.iter().copied());
            }
        }
    )*};
}
cotangent!(SO2, 1; SE2, 3; SO3, 3; SE3, 6);

/// A rotation stored as a unit quaternion, seen by the body both as the quaternion and as the
/// [`SO3`] matrix: for bodies whose value is cheapest through the quaternion product (the error
/// rotation `q ⊗ q_d⁻¹` costs fewer operations than `R R_dᵀ`) while their Jacobian is cheapest
/// through the matrix. The two views are perturbed consistently on the right
/// (`q ⊗ (1, ε e_j / 2)` and `R (I + ε e_j^×)`), so a body may use either or both; what it does
/// not use is removed with the dead code.
#[derive(Clone, Copy, Debug)]
pub struct QuatRotation<S: Scalar> {
    q: Quaternion<S>,
    r: SO3<S>,
}

impl<S: Scalar> QuatRotation<S> {
    /// The unit quaternion (used as given).
    pub fn quaternion(&self) -> &Quaternion<S> {
        &self.q
    }
    /// The rotation matrix `R(q)`.
    pub fn so3(&self) -> &SO3<S> {
        &self.r
    }
}

impl<S: Scalar> Kind<S> for QuatRotation<S> {
    const SHAPE: Shape = Shape::Vector(4);
    const DOF: usize = 3;
    const GROUP: bool = true;
    const LAYOUT: &'static str = "unit quaternion `[x, y, z, w]`";
    fn read(e: &[S]) -> Self {
        let q = quaternion(e);
        Self {
            q,
            r: SO3::from_unit_quaternion_unchecked(&q),
        }
    }
    fn coordinates(&self) -> Option<Vec<S>> {
        None
    }
}
impl<S: Scalar> Perturb<S> for QuatRotation<Dual<S>> {
    fn perturb_by(&self, j: usize, e: S) -> Self {
        let mut d = Vector3::zeros();
        if j < 3 {
            d[j] = seed(e) * Dual::constant(S::half());
        }
        // q ⊗ δq = q ⊗ conj(conj δq), δq = (1, ε e e_j / 2)
        let conj = Quaternion::new(Dual::constant(S::one()), -d[0], -d[1], -d[2]);
        Self {
            q: quaternion_mul_conj(&self.q, &conj),
            r: perturb_so3(&self.r, j, e),
        }
    }
}
impl<S: Real> Store<S> for QuatRotation<S> {
    fn store(&self, out: &mut Vec<S>) {
        out.extend([
            self.q.coords[0],
            self.q.coords[1],
            self.q.coords[2],
            self.q.coords[3],
        ]);
    }
}

impl<S: Scalar> QuatRotation<S> {
    /// The rotation of a unit quaternion the caller knows to be unit (a body's result, built
    /// by the quaternion product and [`kirchhoff_lie::quaternion_exp`]).
    pub fn from_quaternion_unchecked(q: Quaternion<S>) -> Self {
        Self {
            q,
            r: SO3::from_unit_quaternion_unchecked(&q),
        }
    }
}

/// A rotation returned as its quaternion `[x, y, z, w]`; its Jacobian's rows are the tangent
/// coordinates `δθ` of `q ⊗ exp(δθ)`: `2 vec(q̄ ⊗ dq)`.
impl<S: Scalar> Output<S> for QuatRotation<S> {
    const SHAPE: Shape = Shape::Vector(4);
    const ROWS: usize = 3;
    fn entries(&self, out: &mut Vec<S>) {
        out.extend([
            self.q.coords[0],
            self.q.coords[1],
            self.q.coords[2],
            self.q.coords[3],
        ]);
    }
    fn rows<T: Scalar>(value: &[T], d: &[T], out: &mut Vec<T>) {
        // q̄ ⊗ dq = (w dw + v·dv, w dv - dw v - v × dv)
        let v = Vector3::new(value[0], value[1], value[2]);
        let dv = Vector3::new(d[0], d[1], d[2]);
        let r = (dv * value[3] - v * d[3] - v.cross(&dv)) * T::two();
        out.extend([r[0], r[1], r[2]]);
    }
}

impl<S: Real> QuatRotation<S> {
    /// The value of a rotation (its quaternion with `w ≥ 0`).
    pub fn from_so3(r: &SO3<S>) -> Self {
        Self {
            q: r.to_quaternion(),
            r: *r,
        }
    }
}
