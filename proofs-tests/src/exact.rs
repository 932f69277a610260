//! Exact verification: random rational points on the manifold, identities evaluated over [`Q`],
//! and the Schwartz–Zippel bound from [`Deg`].
//!
//! A point draws every parameter independently and uniformly from
//! `S = {k / 64 : k ∈ ℤ, |k| ≤ 4096}` (`|S| = 8193`): rotations `R = cay(a)` (the Cayley
//! transform is exactly orthogonal), translations, momenta, wrenches, gains (symmetric) and the
//! inertia `𝕀 = Aᵀ D A` (`A` unit upper triangular, `D = diag(1 + tᵢ²)`), whose inverse is
//! computed without approximation; no sampled point divides by zero. Time derivatives are taken with dual numbers over `Q`:
//! `R (I + ε ω^×)` is exactly orthogonal when `ε² = 0`.
//!
//! Each residual is a rational function `N/M` of the parameters. If it is not identically zero,
//! `N` is a nonzero polynomial of degree at most `D` (computed by running the same code over
//! [`Deg`]), which vanishes at a uniform random point of `Sⁿ` with probability at most `D/|S|`
//! (Schwartz–Zippel). An identity that holds exactly at [`POINTS`] independent points is
//! therefore false with probability at most `(D/|S|)^POINTS`.

use crate::degree::Deg;
use crate::rational::Q;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_lie::nalgebra::{Matrix3, SMatrix, Vector2, Vector3};
use kirchhoff_lie::{
    Cotangent, Dual, LieGroup, Momentum, SE2, SE3, SE3Cotangent, SO2, SO3, Scalar, Twist, Wrench,
    skew,
};

/// Number of independent random points per identity by default; `KIRCHHOFF_EXACT_POINTS`
/// raises it for a deep run (as `PROPTEST_CASES` does for the float tests).
pub const POINTS: usize = 16;

/// The number of points to use: [`POINTS`], or `KIRCHHOFF_EXACT_POINTS` if set and larger.
pub fn points() -> usize {
    std::env::var("KIRCHHOFF_EXACT_POINTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .map_or(POINTS, |n: usize| n.max(POINTS))
}
/// Size of the sampling set `S`.
pub const SAMPLE_SET: u64 = 2 * 4096 + 1;

/// A deterministic generator (splitmix64): the points are random with respect to any identity,
/// and the same in every run.
pub struct Rng(u64);
impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// A uniform element of `S`.
    pub fn sample(&mut self) -> Q {
        let k = (self.next() % SAMPLE_SET) as i64 - 4096;
        Q::new(k, 64)
    }
}

/// Everything an identity is evaluated at.
#[derive(Clone, Copy, Debug)]
pub struct Point<S: Scalar> {
    /// The state `(Q, P)`.
    pub x: SE3Cotangent<S>,
    /// A second, independent element of the cotangent group (for the group axioms).
    pub y: SE3Cotangent<S>,
    /// The desired sample `(Q_d, P_d, W_d)`.
    pub d: Desired<SE3<S>, 6>,
    /// The inertia (with its exact inverse).
    pub inertia: Inertia<S, 6>,
    /// Symmetric gains (`K^R_p` not diagonal).
    pub gains: SE3Gains<S>,
    /// An input wrench.
    pub w: Wrench<S, 6>,
}

fn sym3<S: Scalar>(next: &mut impl FnMut() -> S) -> Matrix3<S> {
    let v: [S; 6] = std::array::from_fn(|_| next());
    Matrix3::new(v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5])
}

fn pose<S: Scalar>(next: &mut impl FnMut() -> S) -> SE3<S> {
    let a = Vector3::new(next(), next(), next());
    SE3::new(SO3::cayley(&a), Vector3::new(next(), next(), next()))
}

/// `A⁻¹` of a unit upper-triangular matrix, by back substitution (no division).
fn inverse_unit_upper<S: Scalar, const N: usize>(a: &SMatrix<S, N, N>) -> SMatrix<S, N, N> {
    let mut inv = SMatrix::<S, N, N>::identity();
    for j in 0..N {
        for i in (0..j).rev() {
            let mut s = S::zero();
            for k in i + 1..=j {
                s += a[(i, k)] * inv[(k, j)];
            }
            inv[(i, j)] = -s;
        }
    }
    inv
}

/// A random symmetric positive-definite inertia `𝕀 = Aᵀ D A` (`A` unit upper triangular,
/// `D = diag(1 + tᵢ²)`, never singular) with its exact inverse `A⁻¹ D⁻¹ A⁻ᵀ`.
pub fn inertia<S: Scalar, const N: usize>(next: &mut impl FnMut() -> S) -> Inertia<S, N> {
    let mut a = SMatrix::<S, N, N>::identity();
    for i in 0..N {
        for j in i + 1..N {
            a[(i, j)] = next();
        }
    }
    let diag: [S; N] = std::array::from_fn(|_| {
        let t = next();
        S::one() + t * t
    });
    let dm = SMatrix::<S, N, N>::from_fn(|i, j| if i == j { diag[i] } else { S::zero() });
    let dinv = SMatrix::<S, N, N>::from_fn(|i, j| {
        if i == j {
            S::one() / diag[i]
        } else {
            S::zero()
        }
    });
    let ai = inverse_unit_upper(&a);
    Inertia::from_parts_unchecked(a.transpose() * dm * a, ai * dinv * ai.transpose())
}

/// A point from a stream of parameters.
pub fn point<S: Scalar>(next: &mut impl FnMut() -> S) -> Point<S> {
    let x = SE3Cotangent::new(pose(next), Momentum::from_fn(|_| next()));
    let y = SE3Cotangent::new(pose(next), Momentum::from_fn(|_| next()));
    let d = Desired {
        q: pose(next),
        p: Momentum::from_fn(|_| next()),
        w: Momentum::from_fn(|_| next()),
    };
    let inertia = inertia(next);
    let gains = SE3Gains {
        k_rp: sym3(next),
        k_rd: sym3(next),
        k_xp: sym3(next),
        k_xd: sym3(next),
    };
    Point {
        x,
        y,
        d,
        inertia,
        gains,
        w: Momentum::from_fn(|_| next()),
    }
}

/// `S` as a dual constant.
pub fn constant<S: Scalar>(v: S) -> Dual<S> {
    Dual::constant(v)
}

/// `Q (I + ε U^∧)` for SE(3): exactly on the group to first order.
pub fn lift_pose<S: Scalar>(q: &SE3<S>, u: &Twist<S, 6>) -> SE3<Dual<S>> {
    let (w, v) = u.split();
    let r = q.rotation.matrix();
    let rd = r * skew(&w);
    let xd = r * v;
    SE3::new(
        SO3::from_matrix_unchecked(Matrix3::from_fn(|i, j| Dual::new(r[(i, j)], rd[(i, j)]))),
        Vector3::from_fn(|i, _| Dual::new(q.translation[i], xd[i])),
    )
}

/// A vector of dual constants.
pub fn constants<S: Scalar>(m: &Momentum<S, 6>) -> Momentum<Dual<S>, 6> {
    Momentum::from_fn(|i| constant(m.get(i)))
}

/// A group whose elements can be moved to first order along a twist with dual numbers:
/// `Q ↦ Q (I + ε U^∧)`, exactly on the group when `ε² = 0` (so it works over ℚ, where `exp`
/// does not).
pub trait Lift<const N: usize>: LieGroup<N> {
    /// The same group over dual numbers.
    type Dual: LieGroup<N, Scalar = Dual<Self::Scalar>>;
    /// `Q (I + ε U^∧)`.
    fn lift(&self, u: &Twist<Self::Scalar, N>) -> Self::Dual;
}

impl<S: Scalar> Lift<6> for SE3<S> {
    type Dual = SE3<Dual<S>>;
    fn lift(&self, u: &Twist<S, 6>) -> SE3<Dual<S>> {
        lift_pose(self, u)
    }
}

impl<S: Scalar> Lift<3> for SE2<S> {
    type Dual = SE2<Dual<S>>;
    /// `(z (1 + i ε ω), x + ε R v)` for `R = z = (cos, sin)`.
    fn lift(&self, u: &Twist<S, 3>) -> SE2<Dual<S>> {
        let (c, s, w) = (self.rotation.re(), self.rotation.im(), u.0[0]);
        let v = self.rotation.act(&Vector2::new(u.0[1], u.0[2]));
        SE2::new(
            SO2::from_complex_unchecked(Dual::new(c, -s * w), Dual::new(s, c * w)),
            Vector2::from_fn(|i, _| Dual::new(self.translation[i], v[i])),
        )
    }
}

/// The state moving along the ideal dynamics under `w`, and the desired sample along its own
/// dynamics: `(Q(I + εU^∧), P + ε(ad*_U P + W))`, for any group that lifts.
pub fn lifted<G: Lift<N>, const N: usize>(
    x: &Cotangent<G, N>,
    d: &Desired<G, N>,
    w: &Wrench<G::Scalar, N>,
    inertia: &Inertia<G::Scalar, N>,
) -> (Cotangent<G::Dual, N>, Desired<G::Dual, N>) {
    let lift = |q: &G, p: &Momentum<G::Scalar, N>, w: &Wrench<G::Scalar, N>| {
        let u = inertia.velocity(p);
        let pdot = G::coad(&u, p) + *w;
        Cotangent::new(
            q.lift(&u),
            Momentum::from_fn(|i| Dual::new(p.get(i), pdot.get(i))),
        )
    };
    let xd = lift(&d.q, &d.p, &d.w);
    (
        lift(&x.q, &x.p, w),
        Desired {
            q: xd.q,
            p: xd.p,
            w: Momentum::from_fn(|i| constant(d.w.get(i))),
        },
    )
}

impl<S: Scalar> Point<S> {
    /// The state moving along the open-loop dynamics under `w`, and the desired sample along its
    /// own dynamics ([`lifted`]).
    pub fn lifted(&self, w: &Wrench<S, 6>) -> (SE3Cotangent<Dual<S>>, Desired<SE3<Dual<S>>, 6>) {
        lifted(&self.x, &self.d, w, &self.inertia)
    }

    /// The inertia and gains as dual constants.
    pub fn dual_parts(&self) -> (Inertia<Dual<S>, 6>, SE3Gains<Dual<S>>) {
        let c = |m: &Matrix3<S>| m.map(constant);
        (
            Inertia::from_parts_unchecked(
                self.inertia.matrix().map(constant),
                self.inertia.inverse().map(constant),
            ),
            SE3Gains {
                k_rp: c(&self.gains.k_rp),
                k_rd: c(&self.gains.k_rd),
                k_xp: c(&self.gains.k_xp),
                k_xd: c(&self.gains.k_xd),
            },
        )
    }
}

/// A kind of sample point for exact checks: how to draw one from a stream of parameters.
pub trait Space {
    /// The point, over any scalar.
    type Point<S: Scalar>;
    /// A point from a stream of parameters.
    fn point<S: Scalar>(next: &mut impl FnMut() -> S) -> Self::Point<S>;
}

/// An identity `residual(point) = 0` on points of a [`Space`], checked exactly.
pub trait IdentityOn<P: Space> {
    /// The residual entries (all zero when the identity holds).
    fn residual<S: Scalar>(p: &P::Point<S>) -> Vec<S>;
}

/// The SE(3) points ([`Point`]): the paper's submersible.
pub struct Spatial;
impl Space for Spatial {
    type Point<S: Scalar> = Point<S>;
    fn point<S: Scalar>(next: &mut impl FnMut() -> S) -> Point<S> {
        point(next)
    }
}

/// An identity on SE(3) points (shorthand for `IdentityOn<Spatial>`).
pub trait Identity {
    /// The residual entries (all zero when the identity holds).
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S>;
}

impl<I: Identity> IdentityOn<Spatial> for I {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        <I as Identity>::residual(p)
    }
}

/// What an exact check found.
#[derive(Clone, Copy, Debug)]
pub struct Verdict {
    /// Points at which every residual entry was exactly zero.
    pub zero_at: usize,
    /// Points tried.
    pub points: usize,
    /// The degree bound `D`.
    pub degree: u32,
}

impl Verdict {
    /// The Schwartz–Zippel bound on the probability that a false identity passed:
    /// `(D/|S|)^points` (as a base-10 exponent).
    pub fn log10_false_positive(&self) -> f64 {
        self.points as f64 * (self.degree as f64 / SAMPLE_SET as f64).log10()
    }
}

/// Evaluates an SE(3) identity exactly at [`points`] random points (seeded by `seed`).
pub fn check<I: Identity>(seed: u64) -> Verdict {
    check_on::<Spatial, I>(seed)
}

/// Evaluates an identity on any [`Space`] exactly at [`points`] random points: the same
/// machinery for every group.
pub fn check_on<P: Space, I: IdentityOn<P>>(seed: u64) -> Verdict {
    Deg::reset();
    let degree = I::residual::<Deg>(&P::point(&mut Deg::var))
        .iter()
        .map(|d| d.num)
        .max()
        .unwrap_or(0);
    let mut rng = Rng::new(seed);
    let mut zero_at = 0;
    let points = points();
    for _ in 0..points {
        let ok = Q::scope(|| {
            let p = P::point(&mut || rng.sample());
            I::residual::<Q>(&p).iter().all(|r| r.is_exactly_zero())
        });
        zero_at += ok as usize;
    }
    Verdict {
        zero_at,
        points,
        degree,
    }
}

/// Coordinates of an SE(3) element: `R` (row-major) and `x`.
pub fn se3_coords<S: Scalar>(q: &SE3<S>) -> Vec<S> {
    let r = q.rotation.matrix();
    (0..9)
        .map(|k| r[(k / 3, k % 3)])
        .chain(q.translation.iter().copied())
        .collect()
}

/// Coordinates of a cotangent-group element: `R`, `x`, `P`.
pub fn cot_coords<S: Scalar>(x: &SE3Cotangent<S>) -> Vec<S> {
    let mut c = se3_coords(&x.q);
    c.extend(x.p.0.iter().copied());
    c
}

/// Entrywise `a - b`.
pub fn diff<S: Scalar>(a: &[S], b: &[S]) -> Vec<S> {
    a.iter().zip(b).map(|(x, y)| *x - *y).collect()
}

/// The derivative parts of dual numbers.
pub fn du<S: Scalar>(v: &[Dual<S>]) -> Vec<S> {
    v.iter().map(|d| d.du).collect()
}
