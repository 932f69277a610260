//! The Lie-group traits.
//!
//! Operation names follow Solà, Deray, Atchuthan, "A micro Lie theory for state estimation in
//! robotics" (2018): `compose`, `inverse`, `exp`, `log`, `hat` (`∧`), `vee` (`∨`), `Ad`, `ad`,
//! `rplus` (`⊕`), `rminus` (`⊖`), right/left Jacobians. Dual maps follow the paper:
//! `Ad*_X = (Ad_X)ᵀ`, `ad*_u = (ad_u)ᵀ`, so `⟨Ad*_X P, u⟩ = ⟨P, Ad_X u⟩`.

use crate::algebra::{Momentum, Twist};
use crate::error::LieError;
use crate::scalar::{Real, Scalar};
use nalgebra::SMatrix;

/// A matrix Lie group of dimension `N`, generic over its scalar.
///
/// Everything except [`exp`](Self::exp), [`log`](Self::log) and what is built on them is
/// branch-free and needs only a [`Scalar`], so it can be traced symbolically or evaluated exactly.
pub trait LieGroup<const N: usize>: Copy + core::fmt::Debug {
    /// The scalar type.
    type Scalar: Scalar;
    /// The Lie algebra as matrices (the image of [`hat`](Self::hat)).
    type Algebra: Copy + core::fmt::Debug;

    /// The identity `E`.
    fn identity() -> Self;
    /// The product `X Y`.
    fn compose(&self, other: &Self) -> Self;
    /// The inverse `X⁻¹`.
    fn inverse(&self) -> Self;

    /// `u^∧`: coordinates to the matrix Lie algebra.
    fn hat(u: &Twist<Self::Scalar, N>) -> Self::Algebra;
    /// `A^∨`: the inverse of [`hat`](Self::hat).
    fn vee(a: &Self::Algebra) -> Twist<Self::Scalar, N>;

    /// `Ad_X` as an `N × N` matrix: `X u^∧ X⁻¹ = (Ad_X u)^∧`. Along `Ẋ = X U^∧`,
    /// `d/dt Ad_X = Ad_X ad_U = ad_{Ad_X U} Ad_X` and
    /// `d/dt Ad*_{X⁻¹} = -Ad*_{X⁻¹} ad*_U = -ad*_{Ad_X U} Ad*_{X⁻¹}` (`eq:ad_ids`).
    fn adjoint_matrix(&self) -> SMatrix<Self::Scalar, N, N>;
    /// `Ad_X u`.
    fn adjoint(&self, u: &Twist<Self::Scalar, N>) -> Twist<Self::Scalar, N> {
        Twist(self.adjoint_matrix() * u.0)
    }
    /// `Ad*_X = (Ad_X)ᵀ` as a matrix.
    fn coadjoint_matrix(&self) -> SMatrix<Self::Scalar, N, N> {
        self.adjoint_matrix().transpose()
    }
    /// `Ad*_X P = (Ad_X)ᵀ P`. Note `Ad*_{XY} = Ad*_Y Ad*_X` (a right action).
    ///
    /// ```
    /// use kirchhoff_lie::{LieGroup, Momentum, SE3, Twist};
    /// use kirchhoff_lie::nalgebra::Vector6;
    /// let x = SE3::<f64>::exp(&Twist(Vector6::new(0.3, -1.2, 2.0, 1.0, 0.5, -2.0)));
    /// let u = Twist(Vector6::<f64>::new(0.1, 0.2, 0.3, -1.0, 0.0, 2.0));
    /// let p = Momentum(Vector6::new(1.0, -2.0, 0.5, 3.0, 0.0, -1.0));
    /// // the duality that defines Ad*: ⟨Ad*_X P, u⟩ = ⟨P, Ad_X u⟩
    /// assert!((x.coadjoint(&p).pair(&u) - p.pair(&x.adjoint(&u))).abs() < 1e-12);
    /// ```
    fn coadjoint(&self, p: &Momentum<Self::Scalar, N>) -> Momentum<Self::Scalar, N> {
        Momentum(self.coadjoint_matrix() * p.0)
    }

    /// `ad_u` as a matrix: `ad_u v = [u, v]`.
    fn ad_matrix(u: &Twist<Self::Scalar, N>) -> SMatrix<Self::Scalar, N, N>;
    /// The bracket `[u, v] = ad_u v`.
    fn bracket(u: &Twist<Self::Scalar, N>, v: &Twist<Self::Scalar, N>) -> Twist<Self::Scalar, N> {
        Twist(Self::ad_matrix(u) * v.0)
    }
    /// `ad*_u = (ad_u)ᵀ` as a matrix.
    fn coad_matrix(u: &Twist<Self::Scalar, N>) -> SMatrix<Self::Scalar, N, N> {
        Self::ad_matrix(u).transpose()
    }
    /// `ad*_u P = (ad_u)ᵀ P`; Lie–Poisson dynamics read `Ṗ = ad*_U P + W` (`eq:se3_dynamics`).
    fn coad(
        u: &Twist<Self::Scalar, N>,
        p: &Momentum<Self::Scalar, N>,
    ) -> Momentum<Self::Scalar, N> {
        Momentum(Self::coad_matrix(u) * p.0)
    }
    /// The linear map `u ↦ ad*_u P` as a matrix (column `i` is `ad*_{eᵢ} P`). It is
    /// antisymmetric: `vᵀ (ad*_u P) = -uᵀ (ad*_v P)`.
    fn coad_by_momentum_matrix(p: &Momentum<Self::Scalar, N>) -> SMatrix<Self::Scalar, N, N> {
        let mut m = SMatrix::<Self::Scalar, N, N>::zeros();
        for i in 0..N {
            m.set_column(i, &Self::coad(&Twist::basis(i), p).0);
        }
        m
    }

    /// The exponential map `exp(u) = exp(u^∧)`.
    fn exp(u: &Twist<Self::Scalar, N>) -> Self
    where
        Self::Scalar: Real;
    /// The logarithm, the inverse of [`exp`](Self::exp) on its injectivity domain (for rotations,
    /// angles in `[0, π]`).
    fn log(&self) -> Twist<Self::Scalar, N>
    where
        Self::Scalar: Real;

    /// `X ⊕ u = X exp(u)` (right plus).
    fn rplus(&self, u: &Twist<Self::Scalar, N>) -> Self
    where
        Self::Scalar: Real,
    {
        self.compose(&Self::exp(u))
    }
    /// `Y ⊖ X = log(X⁻¹ Y)` (right minus), called on `Y`.
    fn rminus(&self, x: &Self) -> Twist<Self::Scalar, N>
    where
        Self::Scalar: Real,
    {
        x.inverse().compose(self).log()
    }
}

/// Groups with closed-form Jacobians of `exp` (Solà's `J_r`, `J_l`).
///
/// `exp(u + δ) ≈ exp(u) exp(J_r(u) δ) ≈ exp(J_l(u) δ) exp(u)`; `J_l(u) = Σₖ ad_uᵏ/(k+1)!`,
/// `J_r(u) = J_l(-u)`.
pub trait LieJacobians<const N: usize>: LieGroup<N> {
    /// The left Jacobian `J_l(u)`.
    fn left_jacobian(u: &Twist<Self::Scalar, N>) -> SMatrix<Self::Scalar, N, N>
    where
        Self::Scalar: Real;
    /// `J_l(u)⁻¹` in closed form.
    fn left_jacobian_inverse(u: &Twist<Self::Scalar, N>) -> SMatrix<Self::Scalar, N, N>
    where
        Self::Scalar: Real;
    /// The right Jacobian `J_r(u) = J_l(-u)`.
    fn right_jacobian(u: &Twist<Self::Scalar, N>) -> SMatrix<Self::Scalar, N, N>
    where
        Self::Scalar: Real,
    {
        Self::left_jacobian(&-*u)
    }
    /// `J_r(u)⁻¹ = J_l(-u)⁻¹`.
    fn right_jacobian_inverse(u: &Twist<Self::Scalar, N>) -> SMatrix<Self::Scalar, N, N>
    where
        Self::Scalar: Real,
    {
        Self::left_jacobian_inverse(&-*u)
    }
    /// The rotation angle of `u`, for a group whose Jacobians are singular at the angles
    /// `2πk`, `k ≠ 0` (SO(3), SE(3), SE(2)); `None` for one whose Jacobians are never singular
    /// (the default).
    fn rotation_angle(u: &Twist<Self::Scalar, N>) -> Option<Self::Scalar>
    where
        Self::Scalar: Real,
    {
        let _ = u;
        None
    }
    /// [`left_jacobian_inverse`](Self::left_jacobian_inverse), refused where `J_l(u)` is
    /// singular to the scalar's precision: the rotation angle within 8 ulps of `2πk`, `k ≠ 0`.
    /// There the closed form returns a finite matrix (entries near `1/ε` at `fl(2π)`) that is
    /// the exact inverse for the rounded input but changes completely with its last bit.
    ///
    /// ```
    /// use kirchhoff_lie::{LieError, LieJacobians, SO3, Twist};
    /// use kirchhoff_lie::nalgebra::Vector3;
    /// let near = Twist(Vector3::new(0.0, 0.0, 6.28));
    /// assert!(SO3::try_left_jacobian_inverse(&near).is_ok());
    /// let turn = Twist(Vector3::new(0.0, 0.0, 2.0 * std::f64::consts::PI));
    /// assert!(matches!(
    ///     SO3::try_left_jacobian_inverse(&turn),
    ///     Err(LieError::SingularJacobian { turns: 1, .. })
    /// ));
    /// ```
    ///
    /// # Errors
    ///
    /// [`LieError::SingularJacobian`] where `J_l(u)` is singular to the scalar's precision.
    fn try_left_jacobian_inverse(
        u: &Twist<Self::Scalar, N>,
    ) -> Result<SMatrix<Self::Scalar, N, N>, LieError>
    where
        Self::Scalar: Real,
    {
        check_turns(Self::rotation_angle(u))?;
        Ok(Self::left_jacobian_inverse(u))
    }
    /// [`right_jacobian_inverse`](Self::right_jacobian_inverse), checked as
    /// [`try_left_jacobian_inverse`](Self::try_left_jacobian_inverse).
    ///
    /// # Errors
    ///
    /// [`LieError::SingularJacobian`] where `J_r(u)` is singular to the scalar's precision.
    fn try_right_jacobian_inverse(
        u: &Twist<Self::Scalar, N>,
    ) -> Result<SMatrix<Self::Scalar, N, N>, LieError>
    where
        Self::Scalar: Real,
    {
        check_turns(Self::rotation_angle(u))?;
        Ok(Self::right_jacobian_inverse(u))
    }
}

/// The derivative of the left Jacobian, `DJ_l(u)[δ] = d/dt J_l(u + t δ)` at `t = 0`, in closed
/// form with stable coefficients. The cotangent group `G ⋉ g*` has Jacobians
/// ([`LieJacobians`] on [`Cotangent`](crate::Cotangent)) for every `G` that implements it: their
/// momentum rows hold `(DJ_l(ξ)[δ])ᵀ η` (`docs/math.md`, "The cotangent group's Jacobians").
///
/// ```
/// use kirchhoff_lie::nalgebra::Vector3;
/// use kirchhoff_lie::{Dual, JacobianDerivative, LieJacobians, SO3, Twist};
///
/// let (u, d) = (Vector3::new(0.3, -1.2, 0.4), Vector3::new(0.5, 0.1, -0.2));
/// let exact = SO3::<f64>::left_jacobian_derivative(&Twist(u), &Twist(d));
/// // against the dual numbers: J_l at u + ε δ
/// let dual = SO3::left_jacobian(&Twist(u.zip_map(&d, Dual::new)));
/// assert!((exact - dual.map(|x| x.du)).norm() < 1e-15);
/// ```
pub trait JacobianDerivative<const N: usize>: LieJacobians<N> {
    /// `DJ_l(u)[δ]`.
    fn left_jacobian_derivative(
        u: &Twist<Self::Scalar, N>,
        delta: &Twist<Self::Scalar, N>,
    ) -> SMatrix<Self::Scalar, N, N>
    where
        Self::Scalar: Real;

    /// `D(J_l⁻¹)(u)[δ] = -J_l(u)⁻¹ DJ_l(u)[δ] J_l(u)⁻¹`, by that product unless a group gives
    /// a closed form (SO(3) and SE(3) do: the product cancels at large angles, where `J_l⁻¹`
    /// grows like `θ` and its derivative does not).
    fn left_jacobian_inverse_derivative(
        u: &Twist<Self::Scalar, N>,
        delta: &Twist<Self::Scalar, N>,
    ) -> SMatrix<Self::Scalar, N, N>
    where
        Self::Scalar: Real,
    {
        let ji = Self::left_jacobian_inverse(u);
        -(ji * Self::left_jacobian_derivative(u, delta) * ji)
    }

    /// An invariant form of the Lie algebra, `K` with `ad_uᵀ K = -K ad_u` for every `u`,
    /// symmetric and invertible, with its inverse, or `None` where there is none
    /// (`se(2)`). With it `g* ≅ g` as representations, and the cotangent group's Jacobians take
    /// the closed forms `X = K DJ_l(ξ)[K⁻¹η]` ([`Cotangent`](crate::Cotangent), `docs/math.md`).
    fn invariant_form() -> Option<InvariantForm<Self::Scalar, N>> {
        None
    }

    /// The lower-left blocks `(X, Y)` of the cotangent group's `J_l(ξ, η)` and `J_l(ξ, η)⁻¹`
    /// ([`Cotangent`](crate::Cotangent)'s Jacobians): with an invariant form `K`,
    /// `(K DJ_l(ξ)[K⁻¹η], K D(J_l⁻¹)(ξ)[K⁻¹η])`; without one, by products
    /// ([`cotangent_blocks_by_products`]),
    /// which a group overrides where they cancel (SE(2) takes SE(3)'s).
    ///
    /// ```
    /// use kirchhoff_lie::nalgebra::{Vector3, Vector6};
    /// use kirchhoff_lie::{JacobianDerivative, LieJacobians, Momentum, SO3, SO3Cotangent, Twist};
    ///
    /// // a large turn, where the products -J_r⁻ᵀ X J_l⁻¹ would cancel
    /// let (xi, eta) = (Twist(Vector3::new(3e4, -5e4, 2e4)), Momentum(Vector3::new(0.5, 1.0, -2.0)));
    /// let (x, y) = SO3::<f64>::cotangent_blocks(&xi, &eta);
    /// let u = Twist(Vector6::new(3e4, -5e4, 2e4, 0.5, 1.0, -2.0));
    /// let (jl, jli) = (SO3Cotangent::left_jacobian(&u), SO3Cotangent::left_jacobian_inverse(&u));
    /// assert_eq!(jl.fixed_view::<3, 3>(3, 0), x);
    /// assert_eq!(jli.fixed_view::<3, 3>(3, 0), y);
    /// // the two are inverse
    /// assert!((jl * jli - kirchhoff_lie::nalgebra::Matrix6::identity()).norm() < 1e-9);
    /// ```
    fn cotangent_blocks(
        xi: &Twist<Self::Scalar, N>,
        eta: &Momentum<Self::Scalar, N>,
    ) -> (SMatrix<Self::Scalar, N, N>, SMatrix<Self::Scalar, N, N>)
    where
        Self::Scalar: Real,
    {
        match Self::invariant_form() {
            Some(InvariantForm { form, inverse }) => {
                let mu = Twist(inverse * eta.0);
                (
                    form * Self::left_jacobian_derivative(xi, &mu),
                    form * Self::left_jacobian_inverse_derivative(xi, &mu),
                )
            }
            None => cotangent_blocks_by_products::<Self, N>(xi, eta),
        }
    }
}

/// The lower-left blocks `(X, -J_r(ξ)⁻ᵀ X J_l(ξ)⁻¹)` of the cotangent group's `J_l` and
/// `J_l⁻¹` by the module's products, `X δ = C_{J_r(ξ)ᵀη} J_l(ξ) δ - (DJ_l(-ξ)[δ])ᵀ η`: the
/// default of [`JacobianDerivative::cotangent_blocks`] for a group without an invariant form.
/// They hold for every `G`, but their terms cancel where `J_l⁻¹` is large (`θ` near `2πk` or
/// large) or where the translation dominates, which the closed forms do not.
pub fn cotangent_blocks_by_products<G, const N: usize>(
    xi: &Twist<G::Scalar, N>,
    eta: &Momentum<G::Scalar, N>,
) -> (SMatrix<G::Scalar, N, N>, SMatrix<G::Scalar, N, N>)
where
    G: JacobianDerivative<N>,
    G::Scalar: Real,
{
    let jl = G::left_jacobian(xi);
    let p = Momentum(G::right_jacobian(xi).tr_mul(&eta.0));
    let minus = -*xi;
    let mut d = SMatrix::<G::Scalar, N, N>::zeros();
    for j in 0..N {
        let e = Twist::basis(j);
        d.set_column(j, &G::left_jacobian_derivative(&minus, &e).tr_mul(&eta.0));
    }
    let x = G::coad_by_momentum_matrix(&p) * jl - d;
    let jli = G::left_jacobian_inverse(xi);
    let jrit = G::right_jacobian_inverse(xi).transpose();
    let y = -(jrit * x * jli);
    (x, y)
}

/// An invariant form `K` of a Lie algebra and its inverse
/// ([`JacobianDerivative::invariant_form`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InvariantForm<S: Scalar, const N: usize> {
    /// `K`, symmetric, with `ad_uᵀ K = -K ad_u`.
    pub form: SMatrix<S, N, N>,
    /// `K⁻¹`.
    pub inverse: SMatrix<S, N, N>,
}

impl<S: Scalar, const N: usize> InvariantForm<S, N> {
    /// A form that is its own inverse (`I`, the Klein form).
    pub fn involution(form: SMatrix<S, N, N>) -> Self {
        Self {
            form,
            inverse: form,
        }
    }
}

/// Refuses a rotation angle within 8 ulps of `2πk`, `k ≥ 1` (see
/// [`LieJacobians::try_left_jacobian_inverse`]).
fn check_turns<S: Real>(angle: Option<S>) -> Result<(), LieError> {
    let Some(theta) = angle else {
        return Ok(());
    };
    let t = libm::fabs(theta.to_f64());
    let turns = libm::round(t / core::f64::consts::TAU);
    if turns >= 1.0 && libm::fabs(t - turns * core::f64::consts::TAU) <= 8.0 * S::EPSILON * t {
        return Err(LieError::SingularJacobian {
            angle: t,
            turns: turns as u64,
        });
    }
    Ok(())
}

/// Projects a configuration back onto its group after round-off drift: what the integrators of
/// `kirchhoff-dynamics` apply after each step. A group of your own implements it in its crate
/// (a Newton step towards the constraint, or the identity for a group without one, such as
/// `ℝⁿ`).
pub trait Renormalize {
    /// The nearest element (to first order) of the group.
    fn renormalized(&self) -> Self;
}
