//! The semidirect "cotangent" group `G ⋉ g*` of any Lie group `G` (`eq:group_mul`).
//!
//! Elements are pairs `(Q, P)`, `Q ∈ G`, `P ∈ g*` (a configuration and a momentum), with the
//! right coadjoint action (since `Ad*_{Q₁Q₂} = Ad*_{Q₂} Ad*_{Q₁}`):
//!
//! ```text
//! (Q₁, P₁)(Q₂, P₂) = (Q₁Q₂, Ad*_{Q₂} P₁ + P₂)           (eq:group_mul, corrected index)
//! (Q, P)⁻¹         = (Q⁻¹, -Ad*_{Q⁻¹} P)
//! ```
//!
//! Its Lie algebra is `g ⋉ g*`, coordinates `(ξ, η) ∈ ℝ²ᴺ` (`M = 2N`), with
//!
//! ```text
//! Ad_(Q,P)(ξ, η) = (Ad_Q ξ, Ad*_{Q⁻¹}(η + ad*_ξ P))
//! ad_(ζ,μ)(ξ, η) = ([ζ, ξ], ad*_ξ μ - ad*_ζ η)
//! exp(ξ, η)      = (exp ξ, J_l(ξ)ᵀ η)        log(Q, P) = (ξ, J_l(ξ)⁻ᵀ P), ξ = log Q
//! ```
//!
//! (`exp`: the one-parameter subgroup solves `Ṗ = ad*_ξ P + η`, `P(0) = 0`, so
//! `P(1) = ∫₀¹ exp(s ad_ξ)ᵀ ds η = J_l(ξ)ᵀ η`.) The right-invariant error of the paper,
//! `(Q, P)(Q_d, P_d)⁻¹` (`eq:err_def`), is [`Cotangent::right_error`].
//!
//! Its Jacobians, for every `G` with [`JacobianDerivative`] (`docs/math.md`, "The cotangent
//! group's Jacobians"), are block lower triangular:
//!
//! ```text
//! J_l(ξ, η) = [[J_l(ξ), 0], [X, J_r(ξ)ᵀ]],   X δ = C_{J_r(ξ)ᵀ η} J_l(ξ) δ - (DJ_l(-ξ)[δ])ᵀ η
//! J_r(ξ, η) = J_l(-ξ, -η)
//! J_l⁻¹     = [[J_l(ξ)⁻¹, 0], [-J_r(ξ)⁻ᵀ X J_l(ξ)⁻¹, J_r(ξ)⁻ᵀ]]
//! ```
//!
//! Where `g` has an invariant form `K` (`ad_ξᵀ K = -K ad_ξ`: `I` on `so(3)`, the Klein form on
//! `se(3)`), `g*` is the adjoint representation in disguise: `-ad_ξᵀ = K ad_ξ K⁻¹` and
//! `C_η = K ad_{K⁻¹η}`, so the lower-left blocks of `J_l = Σ ad_uᵏ/(k+1)!` and of its inverse are
//! `X = K DJ_l(ξ)[K⁻¹η]` and `K D(J_l⁻¹)(ξ)[K⁻¹η]`, with no product to cancel.
//!
//! with `C_P ξ = ad*_ξ P`: from `exp(u + δ) = exp(u) exp(J_r(u) δ)` to first order, using
//! `(Q, P)(exp a, b) = (Q exp a, P + ad*_a P + b)` for small `(a, b)`.

use crate::algebra::{Momentum, Twist};
pub use crate::group::cotangent_blocks_by_products;
use crate::group::{JacobianDerivative, LieGroup, LieJacobians};
use crate::scalar::Real;
use crate::se2::SE2;
use crate::se3::SE3;
use crate::so2::SO2;
use crate::so3::SO3;
use nalgebra::{SMatrix, SVector};

/// An element `(Q, P)` of `G ⋉ g*` for an `N`-dimensional group `G`. It is a Lie group of
/// dimension `2N` (`LieGroup<2N>`, for `N` from 1 to 16, [`TwiceDim`]): its dimension is never
/// written by hand.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cotangent<G: LieGroup<N>, const N: usize> {
    /// The configuration `Q ∈ G`.
    pub q: G,
    /// The momentum `P ∈ g*`.
    pub p: Momentum<G::Scalar, N>,
}

/// `SE(3) ⋉ se(3)* ≅ SE(3) × ℝ⁶`, the phase space of the submersible.
pub type SE3Cotangent<S> = Cotangent<SE3<S>, 6>;
/// `SO(3) ⋉ so(3)* ≅ SO(3) × ℝ³`, the phase space of a free rigid body.
pub type SO3Cotangent<S> = Cotangent<SO3<S>, 3>;
/// `SE(2) ⋉ se(2)* ≅ SE(2) × ℝ³`, the phase space of a planar vessel (surge, sway, yaw).
pub type SE2Cotangent<S> = Cotangent<SE2<S>, 3>;
/// `SO(2) ⋉ so(2)* ≅ SO(2) × ℝ`, the phase space of a heading loop.
pub type SO2Cotangent<S> = Cotangent<SO2<S>, 1>;

/// `M = 2N`: `Dim<N>: TwiceDim<M>` holds for exactly one `M`, so the compiler infers the
/// dimension of `G ⋉ g*` from that of `G` (implemented for `N` from 1 to 16).
pub trait TwiceDim<const M: usize> {}

/// The dimension `N` as a type, for [`TwiceDim`].
pub struct Dim<const N: usize>;

macro_rules! twice {
    ($($n:literal => $m:literal),*) => {$(impl TwiceDim<$m> for Dim<$n> {})*};
}
twice!(1 => 2, 2 => 4, 3 => 6, 4 => 8, 5 => 10, 6 => 12, 7 => 14, 8 => 16, 9 => 18, 10 => 20,
       11 => 22, 12 => 24, 13 => 26, 14 => 28, 15 => 30, 16 => 32);

impl<G: LieGroup<N>, const N: usize> Cotangent<G, N> {
    /// `(Q, P)`.
    #[inline]
    pub fn new(q: G, p: Momentum<G::Scalar, N>) -> Self {
        Self { q, p }
    }

    /// The right-invariant error `(Q_E, P_E) = (Q, P)(Q_d, P_d)⁻¹ = (Q Q_d⁻¹, Ad*_{Q_d⁻¹}(P - P_d))`
    /// (`eq:err_def`, corrected), computed in the simplified form.
    #[inline]
    pub fn right_error(&self, desired: &Self) -> Self {
        let qdi = desired.q.inverse();
        Self::new(self.q.compose(&qdi), qdi.coadjoint(&(self.p - desired.p)))
    }

    /// Splits `(ξ, η) ∈ ℝ²ᴺ` into its `g` and `g*` parts.
    #[inline]
    pub fn split<const M: usize>(
        u: &Twist<G::Scalar, M>,
    ) -> (Twist<G::Scalar, N>, Momentum<G::Scalar, N>)
    where
        Dim<N>: TwiceDim<M>,
    {
        (
            Twist::from_fn(|i| u.get(i)),
            Momentum::from_fn(|i| u.get(i + N)),
        )
    }

    /// Joins `ξ ∈ g` and `η ∈ g*` into `(ξ, η) ∈ ℝ²ᴺ`.
    #[inline]
    pub fn join<const M: usize>(
        xi: &Twist<G::Scalar, N>,
        eta: &Momentum<G::Scalar, N>,
    ) -> Twist<G::Scalar, M>
    where
        Dim<N>: TwiceDim<M>,
    {
        Twist::from_fn(|i| if i < N { xi.get(i) } else { eta.get(i - N) })
    }
}

fn block2<S: crate::scalar::Scalar, const N: usize, const M: usize>(
    a: &SMatrix<S, N, N>,
    b: &SMatrix<S, N, N>,
    c: &SMatrix<S, N, N>,
    d: &SMatrix<S, N, N>,
) -> SMatrix<S, M, M> {
    SMatrix::from_fn(|r, col| match (r < N, col < N) {
        (true, true) => a[(r, col)],
        (true, false) => b[(r, col - N)],
        (false, true) => c[(r - N, col)],
        (false, false) => d[(r - N, col - N)],
    })
}

impl<G: LieGroup<N>, const N: usize, const M: usize> LieGroup<M> for Cotangent<G, N>
where
    G: LieJacobians<N>,
    Dim<N>: TwiceDim<M>,
{
    type Scalar = G::Scalar;
    /// `(ξ^∧, η)`: the matrix of the `g` part and the `g*` part.
    type Algebra = (G::Algebra, Momentum<G::Scalar, N>);

    fn identity() -> Self {
        Self::new(G::identity(), Momentum::zero())
    }
    /// `(Q₁, P₁)(Q₂, P₂) = (Q₁Q₂, Ad*_{Q₂} P₁ + P₂)` (`eq:group_mul`).
    fn compose(&self, o: &Self) -> Self {
        Self::new(self.q.compose(&o.q), o.q.coadjoint(&self.p) + o.p)
    }
    /// `(Q, P)⁻¹ = (Q⁻¹, -Ad*_{Q⁻¹} P)`.
    fn inverse(&self) -> Self {
        let qi = self.q.inverse();
        Self::new(qi, -qi.coadjoint(&self.p))
    }
    fn hat(u: &Twist<G::Scalar, M>) -> Self::Algebra {
        let (xi, eta) = Self::split(u);
        (G::hat(&xi), eta)
    }
    fn vee(a: &Self::Algebra) -> Twist<G::Scalar, M> {
        Self::join(&G::vee(&a.0), &a.1)
    }
    /// `[[Ad_Q, 0], [Ad*_{Q⁻¹} C_P, Ad*_{Q⁻¹}]]`, `C_P ξ = ad*_ξ P`.
    fn adjoint_matrix(&self) -> SMatrix<G::Scalar, M, M> {
        let a = self.q.adjoint_matrix();
        let ci = self.q.inverse().coadjoint_matrix();
        let c = ci * G::coad_by_momentum_matrix(&self.p);
        block2(&a, &SMatrix::zeros(), &c, &ci)
    }
    fn adjoint(&self, u: &Twist<G::Scalar, M>) -> Twist<G::Scalar, M> {
        let (xi, eta) = Self::split(u);
        let qi = self.q.inverse();
        Self::join(
            &self.q.adjoint(&xi),
            &qi.coadjoint(&(eta + G::coad(&xi, &self.p))),
        )
    }
    /// `[[ad_ζ, 0], [C_μ, -ad*_ζ]]`.
    fn ad_matrix(u: &Twist<G::Scalar, M>) -> SMatrix<G::Scalar, M, M> {
        let (zeta, mu) = Self::split(u);
        block2(
            &G::ad_matrix(&zeta),
            &SMatrix::zeros(),
            &G::coad_by_momentum_matrix(&mu),
            &(-G::coad_matrix(&zeta)),
        )
    }
    fn bracket(a: &Twist<G::Scalar, M>, b: &Twist<G::Scalar, M>) -> Twist<G::Scalar, M> {
        let (zeta, mu) = Self::split(a);
        let (xi, eta) = Self::split(b);
        Self::join(
            &G::bracket(&zeta, &xi),
            &(G::coad(&xi, &mu) - G::coad(&zeta, &eta)),
        )
    }

    fn exp(u: &Twist<G::Scalar, M>) -> Self
    where
        G::Scalar: Real,
    {
        let (xi, eta) = Self::split(u);
        Self::new(G::exp(&xi), Momentum(G::left_jacobian(&xi).tr_mul(&eta.0)))
    }
    fn log(&self) -> Twist<G::Scalar, M>
    where
        G::Scalar: Real,
    {
        let xi = self.q.log();
        let eta: SVector<G::Scalar, N> = G::left_jacobian_inverse(&xi).tr_mul(&self.p.0);
        Self::join(&xi, &Momentum(eta))
    }
}

impl<G, const N: usize, const M: usize> LieJacobians<M> for Cotangent<G, N>
where
    G: JacobianDerivative<N>,
    Dim<N>: TwiceDim<M>,
{
    fn rotation_angle(u: &Twist<G::Scalar, M>) -> Option<G::Scalar>
    where
        G::Scalar: Real,
    {
        G::rotation_angle(&Self::split(u).0)
    }
    /// `[[J_l(ξ), 0], [X, J_r(ξ)ᵀ]]` (the module's documentation); `X` from
    /// [`JacobianDerivative::cotangent_blocks`].
    fn left_jacobian(u: &Twist<G::Scalar, M>) -> SMatrix<G::Scalar, M, M>
    where
        G::Scalar: Real,
    {
        let (xi, eta) = Self::split(u);
        let jl = G::left_jacobian(&xi);
        let (x, _) = G::cotangent_blocks(&xi, &eta);
        block2(
            &jl,
            &SMatrix::zeros(),
            &x,
            &G::right_jacobian(&xi).transpose(),
        )
    }
    /// `[[J_l(ξ)⁻¹, 0], [-J_r(ξ)⁻ᵀ X J_l(ξ)⁻¹, J_r(ξ)⁻ᵀ]]`; with an invariant form `K` the
    /// lower-left block is `K D(J_l⁻¹)(ξ)[K⁻¹η]`, which does not cancel as the product does
    /// at large angles.
    fn left_jacobian_inverse(u: &Twist<G::Scalar, M>) -> SMatrix<G::Scalar, M, M>
    where
        G::Scalar: Real,
    {
        let (xi, eta) = Self::split(u);
        let jli = G::left_jacobian_inverse(&xi);
        let jrit = G::right_jacobian_inverse(&xi).transpose();
        let (_, lower) = G::cotangent_blocks(&xi, &eta);
        block2(&jli, &SMatrix::zeros(), &lower, &jrit)
    }
}
