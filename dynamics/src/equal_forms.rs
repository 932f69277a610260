//! Reference forms: the same quantities written as the paper writes them, or rearranged, kept to
//! check the generic code against (here, in `kirchhoff-proofs`, exactly over the rationals) and
//! for the code generator, which traces the form that differentiates cheapest.
//!
//! A controller does not call these: it calls [`Tracker::wrench`] (or [`Tracker::control`] for
//! the error state as well) and [`Tracker::lyapunov`]. Every function here equals one of those,
//! as the tests show.
//!
//! | here | equals | paper |
//! | --- | --- | --- |
//! | [`coordinate_free_law`] | [`Tracker::wrench`] on any group | the law before simplification |
//! | [`se3_component_law`] | [`Tracker::wrench`] on SE(3) | `eq:tau_input`, `eq:f_input` |
//! | [`se3_body_frame_law`] | [`Tracker::wrench`] on SE(3) | (gains in the desired body frame) |
//! | [`se3_error_states`] | [`equivariant_error`](crate::tracking_error::equivariant_error()) | `eq:err_states` |
//! | [`se3_error_velocity`] | `U_E` of the error state | `eq:err_inputs` (velocities) |
//! | [`se3_error_input`] | [`error_input`](crate::tracking_error::error_input) | `eq:err_inputs`, corrected |

use crate::controller::{Tracker, TrackingGains};
use crate::gains::SE3Gains;
use crate::inertia::Inertia;
use crate::tracking_error::{Desired, equivariant_error};
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{Cotangent, LieGroup, SE3, SE3Cotangent, Scalar, Wrench, skew_part_vee};

/// The law as derived (`docs/math.md`, section 6), with the conjugations:
/// `W = W_d + Ad*_{Q_d}[-ad*_{W̃} P_E - ad*_{U_E} Ad*_{Q_d⁻¹} P_d - K_d U_E - ∇Φ(Q_E)]`,
/// `W̃ = Ad_{Q_d} U_d`, on any group. [`Tracker::wrench`] is tested against it.
pub fn coordinate_free_law<G: LieGroup<N>, const N: usize, K: TrackingGains<G, N>>(
    tracker: &Tracker<G, N, K>,
    x: &Cotangent<G, N>,
    d: &Desired<G, N>,
) -> Wrench<G::Scalar, N> {
    let e = equivariant_error(x, d, &tracker.inertia);
    let qdi = d.q.inverse();
    let w_tilde = d.q.adjoint(&tracker.inertia.velocity(&d.p));
    let inner = -G::coad(&w_tilde, &e.xi.p)
        - G::coad(&e.u, &qdi.coadjoint(&d.p))
        - tracker.gains.damping(&e.u)
        - tracker.gains.potential_gradient(&e.xi.q);
    d.w + d.q.coadjoint(&inner)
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
    let (re, xe, _, _) = se3_error_states(x, d);
    let (we, ve) = se3_error_velocity(x, d, inertia);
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

/// `eq:err_states`: `R_E = R R_dᵀ`, `x_E = x - R_E x_d`, `π_E = R_d(π - π_d) + x_d × R_d(p - p_d)`,
/// `p_E = R_d(p - p_d)`. Returns `(R_E, x_E, π_E, p_E)`.
pub fn se3_error_states<S: Scalar>(
    x: &SE3Cotangent<S>,
    d: &Desired<SE3<S>, 6>,
) -> (Matrix3<S>, Vector3<S>, Vector3<S>, Vector3<S>) {
    let (r, xx) = (x.q.rotation.matrix(), x.q.translation);
    let (rd, xd) = (d.q.rotation.matrix(), d.q.translation);
    let re = r * rd.transpose();
    let (pi, p) = x.p.split();
    let (pid, pd) = d.p.split();
    let rdp = rd * (p - pd);
    (re, xx - re * xd, rd * (pi - pid) + xd.cross(&rdp), rdp)
}

/// `(ω_E, v_E)` of `eq:err_inputs`: `ω_E = R_d(ω - ω_d)`, `v_E = x_d × ω_E + R_d(v - v_d)`.
pub fn se3_error_velocity<S: Scalar>(
    x: &SE3Cotangent<S>,
    d: &Desired<SE3<S>, 6>,
    inertia: &Inertia<S, 6>,
) -> (Vector3<S>, Vector3<S>) {
    let (w, v) = inertia.velocity(&x.p).split();
    let (wd, vd) = inertia.velocity(&d.p).split();
    let (rd, xd) = (d.q.rotation.matrix(), d.q.translation);
    let we = rd * (w - wd);
    (we, xd.cross(&we) + rd * (v - vd))
}

/// The corrected `eq:err_inputs`:
/// `τ_E = -ω_E × R_d π_d - (R_d(v - v_d)) × R_d p_d + R_d(τ - τ_d) + x_d × f_E`,
/// `f_E = -ω_E × R_d p_d + R_d(f - f_d)`. The printed form omits `x_d × f_E`.
pub fn se3_error_input<S: Scalar>(
    x: &SE3Cotangent<S>,
    d: &Desired<SE3<S>, 6>,
    inertia: &Inertia<S, 6>,
    w: &Wrench<S, 6>,
) -> Wrench<S, 6> {
    let (we, _) = se3_error_velocity(x, d, inertia);
    let (_, v) = inertia.velocity(&x.p).split();
    let (_, vd) = inertia.velocity(&d.p).split();
    let (rd, xd) = (d.q.rotation.matrix(), d.q.translation);
    let (pid, pd) = d.p.split();
    let (tau, f) = w.split();
    let (taud, fd) = d.w.split();
    let rpd = rd * pd;
    let fe = -we.cross(&rpd) + rd * (f - fd);
    let te =
        -we.cross(&(rd * pid)) - (rd * (v - vd)).cross(&rpd) + rd * (tau - taud) + xd.cross(&fe);
    Wrench::join(te, fe)
}
