//! The paper's future work, proved or refuted exactly over ℚ: gravity and buoyancy with offset
//! centres (`eq:restoring`, the advected form, three restoring laws) and the lever arm in
//! continuous time (the body-frame law `eq:body_law`, `eq:body_lyapunov`, the moving origin,
//! the damping schedule). `docs/math.md`, sections 11 and 12.

use super::common::{prove, prove_on, refute_on};
use kirchhoff_dynamics::body_frame::BodyFrameTracker;
use kirchhoff_dynamics::controller::{SE3Tracker, Tracker, TrackingGains};
use kirchhoff_dynamics::restoring::{
    Advected, Restoring, RestoringFeedback, RestoringLaw, gravity_direction,
};
use kirchhoff_dynamics::tracking_error::{ErrorState, equivariant_error};
use kirchhoff_lie::nalgebra::Vector3;
use kirchhoff_lie::{Dual, SE3, SE3Cotangent, SO3, Scalar, Wrench};
use kirchhoff_proofs::exact::{
    IdentityOn, Point, Space, Spatial, constant, diff, du, lift_pose, lifted, point,
};

/// An SE(3) point with weight and buoyancy at random centres.
pub struct RestoringPoint<S: Scalar> {
    /// State, desired sample, inertia, gains, input.
    pub base: Point<S>,
    /// Weight, buoyancy and their centres.
    pub restoring: Restoring<S>,
}

fn restoring<S: Scalar>(next: &mut impl FnMut() -> S, vertical: bool) -> Restoring<S> {
    let mut centre = || {
        if vertical {
            Vector3::new(S::zero(), S::zero(), next())
        } else {
            Vector3::new(next(), next(), next())
        }
    };
    let (g, b) = (centre(), centre());
    Restoring {
        weight: next(),
        buoyancy: next(),
        centre_of_gravity: g,
        centre_of_buoyancy: b,
    }
}

/// Random points: every parameter of the restoring wrench, any desired attitude.
struct General;
impl Space for General {
    type Point<S: Scalar> = RestoringPoint<S>;
    fn point<S: Scalar>(next: &mut impl FnMut() -> S) -> RestoringPoint<S> {
        RestoringPoint {
            base: point(next),
            restoring: restoring(next, false),
        }
    }
}

/// Level points: the desired attitude a rotation about the vertical (`R_d e₃ = e₃`, the
/// helix's), the centres on the body's `z` axis (`c = c₃ e₃`).
struct Level;
impl Space for Level {
    type Point<S: Scalar> = RestoringPoint<S>;
    fn point<S: Scalar>(next: &mut impl FnMut() -> S) -> RestoringPoint<S> {
        let mut base = point(next);
        base.d.q.rotation = SO3::cayley(&Vector3::new(S::zero(), S::zero(), next()));
        RestoringPoint {
            base,
            restoring: restoring(next, true),
        }
    }
}

fn dual_restoring<S: Scalar>(r: &Restoring<S>) -> Restoring<Dual<S>> {
    Restoring {
        weight: constant(r.weight),
        buoyancy: constant(r.buoyancy),
        centre_of_gravity: r.centre_of_gravity.map(constant),
        centre_of_buoyancy: r.centre_of_buoyancy.map(constant),
    }
}

fn tracker<S: Scalar>(p: &Point<S>) -> SE3Tracker<S> {
    Tracker::new(p.inertia, p.gains)
}

/// `eq:restoring`: `d/dt V(Q) = -⟨W_rest(Q), U⟩` along any `Q̇ = Q U^∧`, so `W_rest = -∇V`.
struct RestoringIsGradient;
impl IdentityOn<General> for RestoringIsGradient {
    fn residual<S: Scalar>(p: &RestoringPoint<S>) -> Vec<S> {
        let x = &p.base.x;
        let u = p.base.inertia.velocity(&p.base.w);
        let vdot = dual_restoring(&p.restoring)
            .potential(&lift_pose(&x.q, &u))
            .du;
        vec![vdot + p.restoring.wrench(&x.q).pair(&u)]
    }
}

/// The plant with the potential is Lie–Poisson with energy `H + V`: `d/dt (H + V) = ⟨W, U⟩`
/// under an input `W` (conserved without input).
struct EnergyWithPotential;
impl IdentityOn<General> for EnergyWithPotential {
    fn residual<S: Scalar>(p: &RestoringPoint<S>) -> Vec<S> {
        let b = &p.base;
        let (xl, _) = lifted(&b.x, &b.d, &(b.w + p.restoring.wrench(&b.x.q)), &b.inertia);
        let (inertia, _) = b.dual_parts();
        let e = inertia.energy(&xl.p) + dual_restoring(&p.restoring).potential(&xl.q);
        vec![e.du - b.w.pair(&b.inertia.velocity(&b.x.p))]
    }
}

#[test]
fn eq_restoring_exact() {
    prove_on::<General, RestoringIsGradient>("eq:restoring: W_rest = -∇V", 60);
    prove_on::<General, EnergyWithPotential>("d/dt (H + V) = ⟨W, U⟩", 61);
}

/// `Γ = Rᵀe₃` at the point's attitude, and the advected form of its plant.
fn advected<S: Scalar>(p: &RestoringPoint<S>) -> (Vector3<S>, Advected<S>) {
    let advected = Advected {
        inertia: p.base.inertia,
        restoring: p.restoring,
    };
    (gravity_direction(&p.base.x.q), advected)
}

/// The advected-parameter form equals the direct one: its `Ṗ` is the plant's along the motion,
/// and `Γ = Rᵀe₃` moves by `Γ̇ = Γ × ω`.
struct AdvectedForm;
impl IdentityOn<General> for AdvectedForm {
    fn residual<S: Scalar>(p: &RestoringPoint<S>) -> Vec<S> {
        let b = &p.base;
        let (gamma, advected) = advected(p);
        let (u, pdot, gdot) = advected.rates(&b.x.p, &gamma, &b.w);
        let (xl, _) = lifted(&b.x, &b.d, &(b.w + p.restoring.wrench(&b.x.q)), &b.inertia);
        let mut r = diff(pdot.0.as_slice(), &du(xl.p.0.as_slice()));
        r.extend(diff(
            gdot.as_slice(),
            &du(gravity_direction(&xl.q).as_slice()),
        ));
        r.extend(diff(
            u.0.as_slice(),
            b.inertia.velocity(&b.x.p).0.as_slice(),
        ));
        // the potential through Γ alone (and the height)
        let v = (p.restoring.buoyancy - p.restoring.weight) * b.x.q.translation[2]
            - gamma.dot(&p.restoring.moment_vector());
        r.push(v - p.restoring.potential(&b.x.q));
        r
    }
}

/// Without input, the advected form's `p·Γ` moves at `(W - B)|Γ|²`: it is a Casimir of the
/// `se(3) ⋉ ℝ³` bracket only when `W = B`, so for `W ≠ B` the `(P, Γ)` system is not
/// Lie–Poisson on that dual (`docs/math.md`, section 11); and the height moves by `ż = Γ·v`,
/// the advection that makes it Lie–Poisson on `(se(3) ⋉ ℝ⁴)*`.
struct AdvectedMomentumAlongGravity;
impl IdentityOn<General> for AdvectedMomentumAlongGravity {
    fn residual<S: Scalar>(p: &RestoringPoint<S>) -> Vec<S> {
        let b = &p.base;
        let (gamma, advected) = advected(p);
        let (u, pdot, gdot) = advected.rates(&b.x.p, &gamma, &Wrench::zero());
        let (_, lin) = b.x.p.split();
        let (_, lin_dot) = pdot.split();
        let rate = lin_dot.dot(&gamma) + lin.dot(&gdot);
        let (_, v) = u.split();
        let (xl, _) = lifted(&b.x, &b.d, &p.restoring.wrench(&b.x.q), &b.inertia);
        vec![
            rate - (p.restoring.weight - p.restoring.buoyancy) * gamma.dot(&gamma),
            xl.q.translation[2].du - gamma.dot(&v),
        ]
    }
}

#[test]
fn advected_form_exact() {
    prove_on::<General, AdvectedForm>("advected form (P, Γ) = direct form", 62);
    prove_on::<General, AdvectedMomentumAlongGravity>(
        "advected form: d/dt (p·Γ) = (W - B)|Γ|², ż = Γ·v",
        79,
    );
}

/// The controller's term for the restoring wrench.
#[derive(Clone, Copy)]
enum Law {
    /// A [`RestoringLaw`] with the plant's own parameters.
    Feedback(RestoringLaw),
    /// Only the net buoyancy `(W - B) Γ` cancelled, the restoring moment left to act.
    ForceOnly,
}

fn law_term<S: Scalar>(law: Law, p: &RestoringPoint<S>) -> Wrench<S, 6> {
    let b = &p.base;
    match law {
        Law::Feedback(l) => RestoringFeedback {
            law: l,
            model: p.restoring,
        }
        .wrench(&b.x, &b.d),
        Law::ForceOnly => {
            let gamma = gravity_direction(&b.x.q);
            Wrench::join(
                Vector3::zeros(),
                -gamma * (p.restoring.weight - p.restoring.buoyancy),
            )
        }
    }
}

/// `L̇ + U_Eᵀ K_d U_E` of `L = L_E + Ṽ(Q_E)` (with `Ṽ` the credited potential when `credit`)
/// along the plant with the potential under the paper's law plus `law`.
fn restoring_residual<S: Scalar>(p: &RestoringPoint<S>, law: Law, credit: bool) -> S {
    let b = &p.base;
    let t = tracker(b);
    let w = t.wrench(&b.x, &b.d) + law_term(law, p);
    let (xl, dl) = b.lifted(&(w + p.restoring.wrench(&b.x.q)));
    let (inertia, gains) = b.dual_parts();
    let td = Tracker::new(inertia, gains);
    let el: ErrorState<SE3<Dual<S>>, 6> = equivariant_error(&xl, &dl, &inertia);
    let credited = RestoringFeedback {
        law: RestoringLaw::Credit,
        model: dual_restoring(&p.restoring),
    };
    let mut l = td.lyapunov(&el);
    if credit {
        l += credited.potential(&el.xi.q);
    }
    l.du + t.dissipation(&equivariant_error(&b.x, &b.d, &b.inertia))
}

/// An identity on restoring points, for both spaces (general and level).
macro_rules! restoring_identity {
    ($($(#[$doc:meta])* $name:ident => |$p:ident| $body:expr;)*) => {$(
        $(#[$doc])*
        struct $name;
        impl IdentityOn<General> for $name {
            fn residual<S: Scalar>($p: &RestoringPoint<S>) -> Vec<S> {
                $body
            }
        }
        impl IdentityOn<Level> for $name {
            fn residual<S: Scalar>($p: &RestoringPoint<S>) -> Vec<S> {
                $body
            }
        }
    )*};
}

restoring_identity! {
    /// Restoring forces ignored: `L_E` is no longer a Lyapunov function.
    Ignored => |p| vec![restoring_residual(p, Law::Feedback(RestoringLaw::Ignore), false)];
    /// (a) Compensated at the measured attitude: `L̇_E = -U_Eᵀ K_d U_E`, the theorem unchanged.
    Compensated => |p| vec![restoring_residual(p, Law::Feedback(RestoringLaw::Compensate), false)];
    /// (b) Credited: `L = L_E + Ṽ(Q_E)` has `L̇ = -U_Eᵀ K_d U_E`, on any trajectory.
    Credited => |p| vec![restoring_residual(p, Law::Feedback(RestoringLaw::Credit), true)];
    /// (b') The restoring moment left uncancelled (only `(W - B)Γ` compensated), with
    /// `L = L_E + Ṽ`: exact on a level trajectory with `c = c₃e₃`, false otherwise.
    MomentUncancelled => |p| vec![restoring_residual(p, Law::ForceOnly, true)];
    /// On a level trajectory with `c = c₃e₃` the credited law is (b'): it cancels no torque.
    CreditCancelsNoTorque => |p| diff(
        law_term(Law::Feedback(RestoringLaw::Credit), p).0.as_slice(),
        law_term(Law::ForceOnly, p).0.as_slice(),
    );
}

#[test]
fn restoring_laws_exact() {
    refute_on::<General, Ignored>("restoring ignored: L̇_E = -dissipation", 63);
    prove_on::<General, Compensated>("(a) compensated: L̇_E = -dissipation", 64);
    prove_on::<General, Credited>("(b) credited: d/dt (L_E + Ṽ) = -dissipation", 65);
    prove_on::<Level, MomentUncancelled>(
        "(b') moment uncancelled, level trajectory: d/dt (L_E + Ṽ) = -dissipation",
        66,
    );
    refute_on::<General, MomentUncancelled>(
        "(b') moment uncancelled, any trajectory: d/dt (L_E + Ṽ) = -dissipation",
        67,
    );
    prove_on::<Level, CreditCancelsNoTorque>("(b) = (b') on a level trajectory", 68);
    refute_on::<General, CreditCancelsNoTorque>("(b) = (b') on any trajectory", 69);
}

/// `eq:body_lyapunov`: along the ideal plant under the body-frame law `eq:body_law`,
/// `L̇_B = -ξᵀ K_d ξ`.
struct BodyTheorem;
impl kirchhoff_proofs::exact::Identity for BodyTheorem {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let t = BodyFrameTracker::new(p.inertia, p.gains);
        let (xl, dl) = p.lifted(&t.wrench(&p.x, &p.d));
        let (inertia, gains) = p.dual_parts();
        let td = BodyFrameTracker::new(inertia, gains);
        let ldot = td.lyapunov(&td.error(&xl, &dl)).du;
        vec![ldot + t.dissipation(&t.error(&p.x, &p.d))]
    }
}

/// The body-frame closed loop's error system is autonomous: along the ideal plant under
/// `eq:body_law`, `𝕀 ξ̇ = -K_d ξ - ∇Φ(E)` (with `Ė = E ξ^∧`), whatever the desired sample. No
/// `Q_d`, `U_d` or lever arm enters it, so LaSalle's principle gives convergence from
/// `{L_B < c*}` on any trajectory (`docs/math.md`, section 13).
struct BodyAutonomous;
impl kirchhoff_proofs::exact::Identity for BodyAutonomous {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let t = BodyFrameTracker::new(p.inertia, p.gains);
        let (xl, dl) = p.lifted(&t.wrench(&p.x, &p.d));
        let (inertia, gains) = p.dual_parts();
        let td = BodyFrameTracker::new(inertia, gains);
        let xi_dot = kirchhoff_lie::Twist::<S, 6>::from_fn(|i| td.error(&xl, &dl).xi.get(i).du);
        let e = t.error(&p.x, &p.d);
        let r =
            p.inertia.momentum(&xi_dot) + p.gains.damping(&e.xi) + p.gains.potential_gradient(&e.e);
        r.0.iter().copied().collect()
    }
}

/// On the trajectory the body-frame law is the feed-forward `W_d`, and `L_B = 0`.
struct BodyOnTrajectory;
impl kirchhoff_proofs::exact::Identity for BodyOnTrajectory {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let t = BodyFrameTracker::new(p.inertia, p.gains);
        let on = p.d.state();
        let mut r = diff(t.wrench(&on, &p.d).0.as_slice(), p.d.w.0.as_slice());
        r.push(t.lyapunov(&t.error(&on, &p.d)));
        r
    }
}

/// Both poses translated by `-c` (a change of inertial origin).
fn shifted<S: Scalar>(x: &SE3Cotangent<S>, c: &Vector3<S>) -> SE3Cotangent<S> {
    let mut y = *x;
    y.q.translation -= c;
    y
}

fn shifted_desired<S: Scalar>(
    d: &kirchhoff_dynamics::tracking_error::Desired<SE3<S>, 6>,
    c: &Vector3<S>,
) -> kirchhoff_dynamics::tracking_error::Desired<SE3<S>, 6> {
    let mut e = *d;
    e.q.translation -= c;
    e
}

/// A change of inertial origin leaves the law unchanged: exact for the body-frame law, false
/// for the paper's (`PAPER`), whose error carries the lever arm.
struct OriginInvariant<const PAPER: bool>;
impl<const PAPER: bool> kirchhoff_proofs::exact::Identity for OriginInvariant<PAPER> {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let c = p.y.q.translation;
        let (xs, ds) = (shifted(&p.x, &c), shifted_desired(&p.d, &c));
        let (a, b) = if PAPER {
            let t = tracker(p);
            (t.wrench(&p.x, &p.d), t.wrench(&xs, &ds))
        } else {
            let t = BodyFrameTracker::new(p.inertia, p.gains);
            (t.wrench(&p.x, &p.d), t.wrench(&xs, &ds))
        };
        diff(a.0.as_slice(), b.0.as_slice())
    }
}

/// The origin moving with the desired position, `c(t) = x_d(t)`: the paper's law on the
/// states about `c(t)` and its `L_c`, whose derivative has the extra term `∂L_c/∂c · ẋ_d`.
struct MovingOrigin;
impl kirchhoff_proofs::exact::Identity for MovingOrigin {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let t = tracker(p);
        let c = p.d.q.translation;
        let (xs, ds) = (shifted(&p.x, &c), shifted_desired(&p.d, &c));
        // the body-frame wrench and momenta do not depend on the origin
        let (xl, dl) = p.lifted(&t.wrench(&xs, &ds));
        let cl = dl.q.translation;
        let (inertia, gains) = p.dual_parts();
        let td = Tracker::new(inertia, gains);
        let el = equivariant_error(&shifted(&xl, &cl), &shifted_desired(&dl, &cl), &inertia);
        let diss = t.dissipation(&equivariant_error(&xs, &ds, &p.inertia));
        vec![td.lyapunov(&el).du + diss]
    }
}

/// A damping gain scheduled on the distance from the origin, `K^x_d / (1 + |x_d|²)`: the
/// damping enters `L̇_E` only through the dissipation, so the theorem holds with `K_d(t)`.
struct DampingSchedule;
impl kirchhoff_proofs::exact::Identity for DampingSchedule {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let xd = p.d.q.translation;
        let s = S::one() / (S::one() + xd.dot(&xd));
        let mut q = *p;
        q.gains.k_xd = p.gains.k_xd * s;
        let t = tracker(&q);
        let (xl, dl) = q.lifted(&t.wrench(&q.x, &q.d));
        let (inertia, gains) = q.dual_parts();
        let td = Tracker::new(inertia, gains);
        let ldot = td.lyapunov(&equivariant_error(&xl, &dl, &inertia)).du;
        vec![ldot + t.dissipation(&equivariant_error(&q.x, &q.d, &q.inertia))]
    }
}

#[test]
fn lever_arm_candidates_exact() {
    prove::<BodyTheorem>("eq:body_law, eq:body_lyapunov: L̇_B = -ξᵀ K_d ξ", 70);
    prove::<BodyOnTrajectory>("eq:body_law on the trajectory: W = W_d, L_B = 0", 71);
    prove::<BodyAutonomous>(
        "eq:body_law: the error system 𝕀ξ̇ = -K_d ξ - ∇Φ(E) is autonomous",
        78,
    );
    prove::<OriginInvariant<false>>("body-frame law: independent of the inertial origin", 72);
    refute_on::<Spatial, OriginInvariant<true>>(
        "the paper's law independent of the inertial origin",
        73,
    );
    refute_on::<Spatial, MovingOrigin>("origin moving with x_d: L̇_c = -dissipation", 74);
    prove::<DampingSchedule>("damping scheduled on |x_d|: L̇_E = -dissipation", 75);
}

/// The body-frame law with the credited restoring potential: along the plant with the
/// potential, `d/dt (L_B + Ṽ(E)) = -ξᵀ K_d ξ`.
struct BodyCredited;
impl IdentityOn<General> for BodyCredited {
    fn residual<S: Scalar>(p: &RestoringPoint<S>) -> Vec<S> {
        let b = &p.base;
        let t = BodyFrameTracker::new(b.inertia, b.gains);
        let feedback = RestoringFeedback {
            law: RestoringLaw::Credit,
            model: p.restoring,
        };
        let w = t.wrench(&b.x, &b.d) + feedback.wrench_body(&b.x, &b.d);
        let (xl, dl) = b.lifted(&(w + p.restoring.wrench(&b.x.q)));
        let (inertia, gains) = b.dual_parts();
        let td = BodyFrameTracker::new(inertia, gains);
        let el = td.error(&xl, &dl);
        let fd = RestoringFeedback {
            law: RestoringLaw::Credit,
            model: dual_restoring(&p.restoring),
        };
        let l = td.lyapunov(&el) + fd.potential(&el.e);
        vec![l.du + t.dissipation(&t.error(&b.x, &b.d))]
    }
}

#[test]
fn body_frame_law_with_restoring_exact() {
    prove_on::<General, BodyCredited>("body-frame law, credited: d/dt (L_B + Ṽ) = -ξᵀ K_d ξ", 76);
}

/// What crediting amounts to: (b) with `K^R_p - K_c` (`K_c = 2c₃ e₃e₃ᵀ`) is the same wrench as
/// (a) with `K^R_p`, at every state; the righting moment can only stand in for potential gain.
struct CreditIsRetunedCompensation;
impl IdentityOn<General> for CreditIsRetunedCompensation {
    fn residual<S: Scalar>(p: &RestoringPoint<S>) -> Vec<S> {
        let b = &p.base;
        let compensate = RestoringFeedback {
            law: RestoringLaw::Compensate,
            model: p.restoring,
        };
        let credit = RestoringFeedback {
            law: RestoringLaw::Credit,
            model: p.restoring,
        };
        let a = tracker(b).wrench(&b.x, &b.d) + compensate.wrench(&b.x, &b.d);
        let mut retuned = *b;
        retuned.gains.k_rp[(2, 2)] -= p.restoring.righting_stiffness() * S::two();
        let c = tracker(&retuned).wrench(&b.x, &b.d) + credit.wrench(&b.x, &b.d);
        diff(a.0.as_slice(), c.0.as_slice())
    }
}

#[test]
fn credit_is_compensation_with_retuned_gains_exact() {
    prove_on::<General, CreditIsRetunedCompensation>("(b) with K^R_p - K_c = (a) with K^R_p", 77);
}
