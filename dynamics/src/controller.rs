//! The energy-based tracking controller, written once for any group (`docs/math.md`, section 6),
//! its SE(3) gains (the paper's `eq:tau_input`, `eq:f_input`), and the Lyapunov function.
//!
//! With `W̃ = Ad_{Q_d} U_d` and `K_d` the damping,
//!
//! ```text
//! W = W_d + Ad*_{Q_d} [ -ad*_{W̃} P_E - ad*_{U_E} Ad*_{Q_d⁻¹} P_d - K_d U_E - ∇Φ(Q_E) ]
//! L_E = H_E + Φ(Q_E),     L̇_E = -U_Eᵀ K_d U_E ≤ 0
//! ```
//!
//! where `∇Φ` is the left-trivialised differential of a potential with its minimum at the
//! identity (`d/dt Φ(Q_E) = ⟨∇Φ(Q_E), U_E⟩`). For SE(3), `Φ = ½ tr(K^R_p (I - R_E)) +
//! ½ x_Eᵀ K^x_p x_E` (the halves are the correction of the printed `L_E`) and
//! `∇Φ = (ℙ_so(3)(K^R_p R_E)^∨, R_Eᵀ K^x_p x_E)`.

use crate::gains::{SE2Gains, SE3Gains, SO3Gains};
use crate::inertia::Inertia;
use crate::tracking_error::{Desired, ErrorState, equivariant_error, error_hamiltonian};
use kirchhoff_lie::nalgebra::{Matrix3, Vector2, Vector3};
use kirchhoff_lie::{
    Cotangent, LieGroup, Momentum, Pack, SE2, SE3, SO3, Scalar, Twist, Wrench, skew_part_vee,
};

/// The shaped potential energy `Φ` and damping `K_d` of a PD tracker on a group.
pub trait TrackingGains<G: LieGroup<N>, const N: usize> {
    /// `Φ(Q_E)`, zero and minimal at the identity.
    fn potential(&self, q_e: &G) -> G::Scalar;
    /// `∇Φ(Q_E) ∈ g*`, with `d/dt Φ(Q_E) = ⟨∇Φ, U_E⟩` when `Q̇_E = Q_E U_E^∧` (for SE(3) this is
    /// `eq:dot_potential`, with the printed trace term halved).
    fn potential_gradient(&self, q_e: &G) -> Momentum<G::Scalar, N>;
    /// `K_d U_E`, a symmetric positive-definite map from twists to wrenches.
    fn damping(&self, u_e: &Twist<G::Scalar, N>) -> Wrench<G::Scalar, N>;
}

/// `½ tr(K (I - R)) = ¼ Σᵢⱼ Kᵢⱼ (AᵀA)ᵢⱼ`, `A = I - R`, for symmetric `K`: a sum of squares, with
/// no cancellation near `R = I` (`docs/math.md`, section 6).
#[inline]
pub fn half_trace_potential<S: Scalar>(k: &Matrix3<S>, r: &Matrix3<S>) -> S {
    let a = Matrix3::identity() - r;
    let ata = a.tr_mul(&a);
    k.component_mul(&ata).sum() * S::ratio(1, 4)
}

impl<S: Scalar> TrackingGains<SE3<S>, 6> for SE3Gains<S> {
    fn potential(&self, q: &SE3<S>) -> S {
        let x = &q.translation;
        half_trace_potential(&self.k_rp, q.rotation.matrix()) + x.dot(&(self.k_xp * x)) * S::half()
    }
    fn potential_gradient(&self, q: &SE3<S>) -> Momentum<S, 6> {
        let r = q.rotation.matrix();
        Momentum::join(
            skew_part_vee(&(self.k_rp * r)),
            r.tr_mul(&(self.k_xp * q.translation)),
        )
    }
    fn damping(&self, u: &Twist<S, 6>) -> Wrench<S, 6> {
        let (w, v) = u.split();
        Wrench::join(self.k_rd * w, self.k_xd * v)
    }
}

impl<S: Scalar> TrackingGains<SO3<S>, 3> for SO3Gains<S> {
    fn potential(&self, q: &SO3<S>) -> S {
        half_trace_potential(&self.k_rp, q.matrix())
    }
    fn potential_gradient(&self, q: &SO3<S>) -> Momentum<S, 3> {
        Momentum(skew_part_vee(&(self.k_rp * q.matrix())))
    }
    fn damping(&self, u: &Twist<S, 3>) -> Wrench<S, 3> {
        Momentum(self.k_rd * u.0)
    }
}

impl<S: Scalar> TrackingGains<SE2<S>, 3> for SE2Gains<S> {
    /// `k^R_p ½((1 - cos ψ)² + sin² ψ) + ½ xᵀ K^x_p x` (`= k^R_p (1 - cos ψ) + …`).
    fn potential(&self, q: &SE2<S>) -> S {
        let (c, s) = (q.rotation.re(), q.rotation.im());
        let a = S::one() - c;
        let x = &q.translation;
        (self.k_rp * (a * a + s * s) + x.dot(&(self.k_xp * x))) * S::half()
    }
    /// `(k^R_p sin ψ, Rᵀ K^x_p x)`.
    fn potential_gradient(&self, q: &SE2<S>) -> Momentum<S, 3> {
        let f = q.rotation.act_inverse(&(self.k_xp * q.translation));
        Momentum(Vector3::new(self.k_rp * q.rotation.im(), f[0], f[1]))
    }
    /// `(k^R_d ω, K^x_d v)`.
    fn damping(&self, u: &Twist<S, 3>) -> Wrench<S, 3> {
        let v = self.k_xd * Vector2::new(u.0[1], u.0[2]);
        Momentum(Vector3::new(self.k_rd * u.0[0], v[0], v[1]))
    }
}

/// A tracking controller on `G ⋉ g*`: its wrench at a state and desired sample, and the
/// certificate of its closed loop on the model it is designed for, `(L, D)` with
/// `L̇ = -D ≤ 0`. What [`ClosedLoop`](crate::closed_loop::ClosedLoop) flies and records; implement it
/// to fly a controller of your own.
pub trait Controller<G: LieGroup<N>, const N: usize> {
    /// The body-frame wrench.
    fn wrench(&self, x: &Cotangent<G, N>, d: &Desired<G, N>) -> Wrench<G::Scalar, N>;
    /// The Lyapunov function and the dissipation at `(x, d)`.
    fn certificate(&self, x: &Cotangent<G, N>, d: &Desired<G, N>) -> (G::Scalar, G::Scalar);
}

impl<G: LieGroup<N>, const N: usize, K: TrackingGains<G, N>> Controller<G, N> for Tracker<G, N, K> {
    #[inline]
    fn wrench(&self, x: &Cotangent<G, N>, d: &Desired<G, N>) -> Wrench<G::Scalar, N> {
        Tracker::wrench(self, x, d)
    }
    /// `(L_E, U_Eᵀ K_d U_E)`.
    fn certificate(&self, x: &Cotangent<G, N>, d: &Desired<G, N>) -> (G::Scalar, G::Scalar) {
        let e = equivariant_error(x, d, &self.inertia);
        (self.lyapunov(&e), self.dissipation(&e))
    }
}

/// The equivariant tracking controller on `G ⋉ g*` with inertia `𝕀` and gains `K`
/// (a [`TrackingGains`] of `G`: the potential `Φ` and the damping `K_d`).
#[derive(Clone, Copy, Debug)]
pub struct Tracker<G: LieGroup<N>, const N: usize, K> {
    /// The inertia of the model the controller is designed for.
    pub inertia: Inertia<G::Scalar, N>,
    /// The gains.
    pub gains: K,
}

impl<G, const N: usize, K, const L: usize> Pack<L> for Tracker<G, N, K>
where
    G: LieGroup<N> + Pack<L>,
    G::Packed: LieGroup<N>,
    Inertia<G::Scalar, N>: Pack<L, Packed = Inertia<<G::Packed as LieGroup<N>>::Scalar, N>>,
    K: Pack<L> + Copy,
{
    type Packed = Tracker<G::Packed, N, K::Packed>;
    /// `L` trackers side by side (each lane its own inertia and gains), to run the law on `L`
    /// states at once over [`Lanes`](kirchhoff_lie::Lanes).
    fn pack(values: &[Self; L]) -> Self::Packed {
        Tracker {
            inertia: Pack::pack(&values.map(|v| v.inertia)),
            gains: Pack::pack(&values.map(|v| v.gains)),
        }
    }
    fn unpack(packed: &Self::Packed, l: usize) -> Self {
        Tracker {
            inertia: Pack::unpack(&packed.inertia, l),
            gains: Pack::unpack(&packed.gains, l),
        }
    }
}

macro_rules! cast_tracker {
    ($($g:ident, $n:literal, $k:ident);*) => {$(
        impl Tracker<$g<f64>, $n, $k<f64>> {
            /// The tracker in another scalar type (inertia and gains by `T::from_f64`).
            pub fn cast<T: Scalar>(&self) -> Tracker<$g<T>, $n, $k<T>> {
                Tracker {
                    inertia: self.inertia.cast(),
                    gains: self.gains.cast(),
                }
            }
        }
    )*};
}
cast_tracker!(SE3, 6, SE3Gains; SO3, 3, SO3Gains; SE2, 3, SE2Gains);

/// The paper's tracker on SE(3) (the submersible).
pub type SE3Tracker<S> = Tracker<SE3<S>, 6, SE3Gains<S>>;
/// The attitude tracker on SO(3).
pub type SO3Tracker<S> = Tracker<SO3<S>, 3, SO3Gains<S>>;
/// The planar tracker on SE(2) (surface vessels).
pub type SE2Tracker<S> = Tracker<SE2<S>, 3, SE2Gains<S>>;

/// What the tracker computes at one instant.
#[derive(Clone, Copy, Debug)]
pub struct ControlOutput<G: LieGroup<N>, const N: usize> {
    /// The body-frame wrench `W = (τ, f)`.
    pub wrench: Wrench<G::Scalar, N>,
    /// The error state.
    pub error: ErrorState<G, N>,
}

impl<G: LieGroup<N>, const N: usize, K: TrackingGains<G, N>> Tracker<G, N, K> {
    /// The tracker for a model with inertia `𝕀` and gains `K`.
    pub fn new(inertia: Inertia<G::Scalar, N>, gains: K) -> Self {
        Self { inertia, gains }
    }

    /// The coordinate-free tracking law (`docs/math.md`, section 6); for SE(3) it equals
    /// `eq:tau_input`, `eq:f_input` ([`se3_component_law`](crate::equal_forms::se3_component_law)).
    ///
    /// Evaluated as `W = W_d - ad*_{U_d} ΔP - ad*_{ΔU} P_d - Ad*_{Q_d}[K_d U_E + ∇Φ(Q_E)]` with
    /// `ΔP = P - P_d`, `ΔU = 𝕀⁻¹ ΔP`, `U_d = 𝕀⁻¹ P_d`: the same law, since
    /// `Ad*_Q ad*_{Ad_Q u} Ad*_{Q⁻¹} = ad*_u` turns the two conjugated `ad*` terms into body-frame
    /// ones (fewer operations, and no `Ad*_{Q_d⁻¹}` round trip).
    #[inline]
    pub fn control(&self, x: &Cotangent<G, N>, d: &Desired<G, N>) -> ControlOutput<G, N> {
        ControlOutput {
            wrench: self.wrench(x, d),
            error: equivariant_error(x, d, &self.inertia),
        }
    }

    /// The wrench of [`control`](Self::control) alone, computing only what it needs (no `P_E`):
    /// the closed loop's hot path.
    #[inline]
    pub fn wrench(&self, x: &Cotangent<G, N>, d: &Desired<G, N>) -> Wrench<G::Scalar, N> {
        self.wrench_with_error(x, d, &x.q.compose(&d.q.inverse()))
    }

    /// [`wrench`](Self::wrench) with the error pose `Q_E = Q Q_d⁻¹` supplied by the caller, who
    /// may form it more cheaply in another representation (for SE(3) from unit quaternions,
    /// [`se3::error_pose`](crate::tracking_error::se3::error_pose); the code generator does). `Q` itself
    /// is not read: the shaped wrench `Ad*_{Q_d}[K_d U_E + ∇Φ(Q_E)]` needs only `Q_d` and `Q_E`.
    #[inline]
    pub fn wrench_with_error(
        &self,
        x: &Cotangent<G, N>,
        d: &Desired<G, N>,
        q_e: &G,
    ) -> Wrench<G::Scalar, N> {
        let dp = x.p - d.p;
        let du = self.inertia.velocity(&dp);
        let ud = self.inertia.velocity(&d.p);
        let u_e = d.q.adjoint(&du);
        let shaped =
            d.q.coadjoint(&(self.gains.damping(&u_e) + self.gains.potential_gradient(q_e)));
        d.w - G::coad(&ud, &dp) - G::coad(&du, &d.p) - shaped
    }

    /// `L_E = H_E + Φ(Q_E)` (the corrected Lyapunov function of the theorem's proof).
    #[inline]
    pub fn lyapunov(&self, e: &ErrorState<G, N>) -> G::Scalar {
        error_hamiltonian(e) + self.gains.potential(&e.xi.q)
    }

    /// `L_E` from the state, with `Q_E = Q Q_d⁻¹` supplied: `H_E = ½⟨P_E, U_E⟩ = ½⟨ΔP, 𝕀⁻¹ΔP⟩`
    /// since the pairing is invariant, `⟨Ad*_{Q_d⁻¹} ΔP, Ad_{Q_d} ΔU⟩ = ⟨ΔP, ΔU⟩`; equals
    /// [`lyapunov`](Self::lyapunov) of the error state without transforming `ΔP` and `ΔU`.
    #[inline]
    pub fn lyapunov_with_error(
        &self,
        x: &Cotangent<G, N>,
        d: &Desired<G, N>,
        q_e: &G,
    ) -> G::Scalar {
        let dp = x.p - d.p;
        dp.pair(&self.inertia.velocity(&dp)) * <G::Scalar as Scalar>::half()
            + self.gains.potential(q_e)
    }

    /// The dissipation `U_Eᵀ K_d U_E` (`ω_Eᵀ K^R_d ω_E + v_Eᵀ K^x_d v_E` for SE(3)), so that
    /// `L̇_E = -dissipation`: along the closed loop `Ḣ_E = -U_Eᵀ K_d U_E - ⟨∇Φ(Q_E), U_E⟩`
    /// (`eq:dot_H_id`), and `eq:dot_potential` cancels the coupling term.
    #[inline]
    pub fn dissipation(&self, e: &ErrorState<G, N>) -> G::Scalar {
        self.gains.damping(&e.u).pair(&e.u)
    }
}
