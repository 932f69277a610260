//! The equivariant (right-invariant) tracking error on `SE(3) ⋉ ℝ⁶` and its Lie–Poisson error
//! system (section `sec:lie_group_error`).
//!
//! ```text
//! (Q_E, P_E) = (Q, P)(Q_d, P_d)⁻¹ = (Q Q_d⁻¹, Ad*_{Q_d⁻¹}(P - P_d))      (eq:err_def, corrected)
//! U_E = Ad_{Q_d}(U - U_d),   P_E = 𝕀̄ U_E,   𝕀̄ = Ad*_{Q_d⁻¹} 𝕀 Ad_{Q_d⁻¹}   (eq:binert_definition)
//! H_E = ½ P_Eᵀ U_E                                                      (eq:error_hamiltonian)
//! W_E = ad*_{U_E} Ad*_{Q_d⁻¹} P_d + Ad*_{Q_d⁻¹}(W - W_d)                 (eq:P_E_dot)
//! Q̇_E = Q_E U_E^∧,   Ṗ_E = ad*_{U_E} P_E + W_E                           (eq:err_dynamics)
//! ```
//!
//! Everything here is generic over the group and branch-free. The paper's SE(3) component forms
//! (`eq:err_states`, the corrected `eq:err_inputs`) are in [`reference`](crate::equal_forms),
//! checked against these.

use crate::inertia::Inertia;
use kirchhoff_lie::nalgebra::SMatrix;
use kirchhoff_lie::{Cotangent, LieGroup, Momentum, Pack, SE2, SE3, Scalar, Twist, Wrench};

/// A desired trajectory sample: `(Q_d, P_d)` and the feed-forward wrench `W_d` that makes it a
/// solution of the dynamics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Desired<G: LieGroup<N>, const N: usize> {
    /// `Q_d`.
    pub q: G,
    /// `P_d`.
    pub p: Momentum<G::Scalar, N>,
    /// `W_d = Ṗ_d - ad*_{U_d} P_d`.
    pub w: Wrench<G::Scalar, N>,
}

macro_rules! cast_desired {
    ($($g:ident, $n:literal);*) => {$(
        impl Desired<$g<f64>, $n> {
            /// The sample in another scalar type (`T::from_f64` of every entry: dual numbers
            /// as constants, exact rationals, the same value in every lane).
            pub fn cast<T: Scalar>(&self) -> Desired<$g<T>, $n> {
                Desired {
                    q: self.q.cast(),
                    p: self.p.cast(),
                    w: self.w.cast(),
                }
            }
        }
    )*};
}
cast_desired!(SE3, 6; SE2, 3);

impl<G, const N: usize, const L: usize> Pack<L> for Desired<G, N>
where
    G: LieGroup<N> + Pack<L>,
    G::Packed: LieGroup<N>,
    Momentum<G::Scalar, N>: Pack<L, Packed = Momentum<<G::Packed as LieGroup<N>>::Scalar, N>>,
{
    type Packed = Desired<G::Packed, N>;
    /// `L` desired samples side by side.
    fn pack(values: &[Self; L]) -> Self::Packed {
        Desired {
            q: Pack::pack(&values.map(|v| v.q)),
            p: Pack::pack(&values.map(|v| v.p)),
            w: Pack::pack(&values.map(|v| v.w)),
        }
    }
    fn unpack(packed: &Self::Packed, l: usize) -> Self {
        Desired {
            q: Pack::unpack(&packed.q, l),
            p: Pack::unpack(&packed.p, l),
            w: Pack::unpack(&packed.w, l),
        }
    }
}

impl<G: LieGroup<N>, const N: usize> Desired<G, N> {
    /// `(Q_d, P_d)` as an element of the cotangent group.
    pub fn state(&self) -> Cotangent<G, N> {
        Cotangent::new(self.q, self.p)
    }
}

/// The error state `(Q_E, P_E)` with the error velocity `U_E`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorState<G: LieGroup<N>, const N: usize> {
    /// `(Q_E, P_E)`.
    pub xi: Cotangent<G, N>,
    /// `U_E = Ad_{Q_d}(U - U_d)` (with `U - U_d = 𝕀⁻¹(P - P_d)`).
    pub u: Twist<G::Scalar, N>,
}

/// The equivariant error (`eq:err_def`) and `U_E`.
#[inline]
pub fn equivariant_error<G: LieGroup<N>, const N: usize>(
    x: &Cotangent<G, N>,
    d: &Desired<G, N>,
    inertia: &Inertia<G::Scalar, N>,
) -> ErrorState<G, N> {
    equivariant_error_with(x, d, inertia, &x.q.compose(&d.q.inverse()))
}

/// [`equivariant_error`] with `Q_E = Q Q_d⁻¹` supplied by the caller (for SE(3) from unit
/// quaternions, [`se3::error_pose`]); `Q` itself is not read.
#[inline]
pub fn equivariant_error_with<G: LieGroup<N>, const N: usize>(
    x: &Cotangent<G, N>,
    d: &Desired<G, N>,
    inertia: &Inertia<G::Scalar, N>,
    q_e: &G,
) -> ErrorState<G, N> {
    let dp = x.p - d.p;
    let qdi = d.q.inverse();
    let xi = Cotangent::new(*q_e, qdi.coadjoint(&dp));
    ErrorState {
        xi,
        u: d.q.adjoint(&inertia.velocity(&dp)),
    }
}

/// `𝕀̄ = Ad*_{Q_d⁻¹} 𝕀 Ad_{Q_d⁻¹}` (`eq:binert_definition`), the time-varying error inertia.
pub fn error_inertia<G: LieGroup<N>, const N: usize>(
    q_d: &G,
    inertia: &Inertia<G::Scalar, N>,
) -> SMatrix<G::Scalar, N, N> {
    let qdi = q_d.inverse();
    qdi.coadjoint_matrix() * inertia.matrix() * qdi.adjoint_matrix()
}

/// `H_E = ½ P_Eᵀ U_E` (`eq:error_hamiltonian`).
#[inline]
pub fn error_hamiltonian<G: LieGroup<N>, const N: usize>(e: &ErrorState<G, N>) -> G::Scalar {
    e.xi.p.pair(&e.u) * <G::Scalar as kirchhoff_lie::Scalar>::half()
}

/// The error input `W_E = ad*_{U_E} Ad*_{Q_d⁻¹} P_d + Ad*_{Q_d⁻¹}(W - W_d)` (`eq:P_E_dot`; the
/// component form `eq:err_inputs` as printed omits a term, see [`se3_error_input`](crate::equal_forms::se3_error_input)).
#[inline]
pub fn error_input<G: LieGroup<N>, const N: usize>(
    e: &ErrorState<G, N>,
    d: &Desired<G, N>,
    w: &Wrench<G::Scalar, N>,
) -> Wrench<G::Scalar, N> {
    let qdi = d.q.inverse();
    G::coad(&e.u, &qdi.coadjoint(&d.p)) + qdi.coadjoint(&(*w - d.w))
}

/// The error dynamics (`eq:err_dynamics`): `(U_E, Ṗ_E)` with `Q̇_E = Q_E U_E^∧`,
/// `Ṗ_E = ad*_{U_E} P_E + W_E`.
#[inline]
pub fn error_dynamics<G: LieGroup<N>, const N: usize>(
    e: &ErrorState<G, N>,
    w_e: &Wrench<G::Scalar, N>,
) -> (Twist<G::Scalar, N>, Momentum<G::Scalar, N>) {
    (e.u, G::coad(&e.u, &e.xi.p) + *w_e)
}

/// SE(3) specifics of the error.
pub mod se3 {
    use kirchhoff_lie::nalgebra::{Quaternion, Vector3};
    use kirchhoff_lie::{SE3, SO3, Scalar};

    /// The error pose `Q_E = Q Q_d⁻¹ = (R_E, x - R_E x_d)` (`eq:err_states`) from unit
    /// quaternions `q`, `q_d` of `R`, `R_d`, with `R_E = R(q ⊗ q_d⁻¹)`: what
    /// [`Tracker::wrench_with_error`](crate::controller::Tracker::wrench_with_error) takes.
    #[inline]
    pub fn error_pose<S: Scalar>(
        q: &Quaternion<S>,
        x: &Vector3<S>,
        q_d: &Quaternion<S>,
        x_d: &Vector3<S>,
    ) -> SE3<S> {
        let r_e = SO3::from_unit_quaternion_ratio_unchecked(q, q_d);
        SE3::new(r_e, x - r_e.act(x_d))
    }
}
