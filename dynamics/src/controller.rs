//! The energy-based tracking controller, written once for any group (math notes, section 3), the
//! paper's SE(3) component form (`eq:tau_input`, `eq:f_input`), and the Lyapunov function.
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

use crate::error::{Desired, ErrorState, equivariant_error, error_hamiltonian};
use crate::gains::{SE3Gains, SO3Gains};
use crate::inertia::Inertia;
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{
    Cotangent, LieGroup, Momentum, SE3, SE3Cotangent, SO3, Scalar, Twist, Wrench, skew_part_vee,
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
/// no cancellation near `R = I` (math notes, section 6).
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

/// The equivariant tracking controller on `G ⋉ g*` with inertia `𝕀` and gains `K`
/// (a [`TrackingGains`] of `G`: the potential `Φ` and the damping `K_d`).
#[derive(Clone, Copy, Debug)]
pub struct Tracker<G: LieGroup<N>, const N: usize, K> {
    /// The inertia of the model the controller is designed for.
    pub inertia: Inertia<G::Scalar, N>,
    /// The gains.
    pub gains: K,
}

/// The paper's tracker on SE(3) (the submersible).
pub type SE3Tracker<S> = Tracker<SE3<S>, 6, SE3Gains<S>>;
/// The attitude tracker on SO(3).
pub type SO3Tracker<S> = Tracker<SO3<S>, 3, SO3Gains<S>>;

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

    /// The coordinate-free tracking law (math notes, section 3); for SE(3) it equals
    /// `eq:tau_input`, `eq:f_input` ([`se3_component_law`]).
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
    /// [`se3::error_pose`](crate::error::se3::error_pose); the code generator does). `Q` itself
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

    /// The law exactly as written in the math notes (section 3), with the conjugations:
    /// `W = W_d + Ad*_{Q_d}[-ad*_{W̃} P_E - ad*_{U_E} Ad*_{Q_d⁻¹} P_d - K_d U_E - ∇Φ(Q_E)]`,
    /// `W̃ = Ad_{Q_d} U_d`. Kept as the reference [`control`](Self::control) is tested against.
    pub fn control_as_derived(
        &self,
        x: &Cotangent<G, N>,
        d: &Desired<G, N>,
    ) -> Wrench<G::Scalar, N> {
        let e = equivariant_error(x, d, &self.inertia);
        let qdi = d.q.inverse();
        let w_tilde = d.q.adjoint(&self.inertia.velocity(&d.p));
        let inner = -G::coad(&w_tilde, &e.xi.p)
            - G::coad(&e.u, &qdi.coadjoint(&d.p))
            - self.gains.damping(&e.u)
            - self.gains.potential_gradient(&e.xi.q);
        d.w + d.q.coadjoint(&inner)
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

/// The paper's SE(3) component form of the law (`eq:tau_input`, `eq:f_input`), with
/// `ω̃ = ω - ω_d`, `π̃ = π - π_d`, `ṽ = v - v_d`, `p̃ = p - p_d`:
///
/// ```text
/// τ = τ_d + ω̃ × π_d + ω_d × π̃ + ṽ × p_d + v_d × p̃ - R_dᵀ K^R_d ω_E - R_dᵀ ℙ(K^R_p R_E)^∨
///       + (R_dᵀ x_d) × (R_dᵀ K^x_d v_E + Rᵀ K^x_p x_E)
/// f = f_d + ω̃ × p_d + ω_d × p̃ - R_dᵀ K^x_d v_E - Rᵀ K^x_p x_E
/// ```
pub fn se3_component_law<S: Scalar>(
    x: &SE3Cotangent<S>,
    d: &Desired<SE3<S>, 6>,
    inertia: &Inertia<S, 6>,
    g: &SE3Gains<S>,
) -> Wrench<S, 6> {
    let (re, xe, _, _) = crate::error::se3::error_states(x, d);
    let (we, ve) = crate::error::se3::error_velocity(x, d, inertia);
    let (w, v) = inertia.velocity(&x.p).split();
    let (wd, vd) = inertia.velocity(&d.p).split();
    let (pi, p) = x.p.split();
    let (pid, pd) = d.p.split();
    let (taud, fd) = d.w.split();
    let (wt, vt, pit, pt) = (w - wd, v - vd, pi - pid, p - pd);
    let rd = d.q.rotation.matrix();
    let r = x.q.rotation.matrix();
    let xd_body: Vector3<S> = rd.tr_mul(&d.q.translation);
    let kxd_ve = rd.tr_mul(&(g.k_xd * ve));
    let kxp_xe = r.tr_mul(&(g.k_xp * xe));
    let tau = taud + wt.cross(&pid) + wd.cross(&pit) + vt.cross(&pd) + vd.cross(&pt)
        - rd.tr_mul(&(g.k_rd * we))
        - rd.tr_mul(&skew_part_vee(&(g.k_rp * re)))
        + xd_body.cross(&(kxd_ve + kxp_xe));
    let f = fd + wt.cross(&pd) + wd.cross(&pt) - kxd_ve - kxp_xe;
    Wrench::join(tau, f)
}

/// The same law with the damping gains conjugated into the desired body frame,
/// `K̃ = R_dᵀ K R_d`, and `b = R_dᵀ x_d`:
///
/// ```text
/// f_s = K̃^x_d (b × ω̃ + ṽ) + Rᵀ K^x_p (x - R b),    τ_s = K̃^R_d ω̃ + ℙ(R_dᵀ K^R_p R)^∨ - b × f_s
/// W   = W_d - ad*_{U_d} ΔP - ad*_{ΔU} P_d - (τ_s, f_s)
/// ```
///
/// (`v_E = R_d(b × ω̃ + ṽ)`, `x_E = x - R b`, `R_dᵀ ℙ(M)^∨ = ℙ(R_dᵀ M R_d)^∨`). Costlier to
/// evaluate than [`Tracker::wrench`] (two 3x3 congruences), but its derivatives are cheap: a
/// momentum direction costs two 3x3 products instead of `Ad`, `K_d`, `Ad*`, and a rotation
/// direction `R ↦ R(I + δθ^×)` permutes columns of `R`. The code generator traces the control
/// law's Jacobian from this form.
pub fn se3_body_frame_law<S: Scalar>(
    x: &SE3Cotangent<S>,
    d: &Desired<SE3<S>, 6>,
    inertia: &Inertia<S, 6>,
    g: &SE3Gains<S>,
) -> Wrench<S, 6> {
    let rd = d.q.rotation.matrix();
    let r = x.q.rotation.matrix();
    let b = rd.tr_mul(&d.q.translation);
    let kr = rd.tr_mul(&(g.k_rd * rd));
    let kx = rd.tr_mul(&(g.k_xd * rd));
    let dp = x.p - d.p;
    let du = inertia.velocity(&dp);
    let ud = inertia.velocity(&d.p);
    let (wt, vt) = du.split();
    let x_e = x.q.translation - r * b;
    let f = kx * (b.cross(&wt) + vt) + r.tr_mul(&(g.k_xp * x_e));
    let tau = kr * wt + skew_part_vee(&rd.tr_mul(&(g.k_rp * r))) - b.cross(&f);
    d.w - SE3::coad(&ud, &dp) - SE3::coad(&du, &d.p) - Wrench::join(tau, f)
}
