//! A tracker on the left-invariant (body-frame) error, for any group: no lever arm, whatever the
//! distance from the inertial origin (`docs/math.md`, section 12).
//!
//! The paper's error `Q Q_d⁻¹` is right-invariant: it measures the rotation error about the
//! inertial origin, so its closed loop stiffens like `|x_d|²`. The left-invariant error
//! `E = Q_d⁻¹ Q` is unchanged by a change of inertial origin (a left translation of both `Q`
//! and `Q_d`), and so is everything built from it. With the velocity error `ξ = U - Ad_{E⁻¹}U_d`
//! (`Ė = E ξ^∧`) and the same potential `Φ` and damping `K_d` as the paper's tracker
//! ([`TrackingGains`]):
//!
//! ```text
//! W = -ad*_U P + 𝕀 U̇_r - K_d ξ - ∇Φ(E),   U_r = Ad_{E⁻¹} U_d,
//! U̇_r = Ad_{E⁻¹} U̇_d - ad_ξ U_r,   U̇_d = 𝕀⁻¹(ad*_{U_d} P_d + W_d)        (eq:body_law)
//! L_B = ½ ξᵀ 𝕀 ξ + Φ(E),   L̇_B = -ξᵀ K_d ξ ≤ 0                            (eq:body_lyapunov)
//! ```
//!
//! `L̇_B`: `d/dt ½ξᵀ𝕀ξ = ⟨ξ, ad*_U P + W - 𝕀U̇_r⟩` on the Lie–Poisson plant and
//! `d/dt Φ(E) = ⟨∇Φ(E), ξ⟩`. The kinetic term uses the constant inertia (no time-varying
//! `𝕀̄`), and the law cancels the gyroscopic term `ad*_U P` rather than shaping it. On the
//! trajectory (`E = I`, `ξ = 0`) it is the feed-forward `W_d`.

use crate::controller::{Controller, TrackingGains};
use crate::inertia::Inertia;
use crate::tracking_error::Desired;
use kirchhoff_lie::{Cotangent, LieGroup, Scalar, Twist, Wrench};

/// Which error a tracker measures: the paper's right-invariant `Q Q_d⁻¹` or the body-frame
/// `Q_d⁻¹ Q` of [`BodyFrameTracker`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum ErrorFrame {
    /// The paper's equivariant error about the inertial origin
    /// ([`Tracker`](crate::controller::Tracker)).
    #[default]
    Spatial,
    /// The left-invariant error, independent of the origin ([`BodyFrameTracker`]).
    Body,
}

/// The body-frame tracker: inertia and gains, as [`Tracker`](crate::controller::Tracker).
///
/// ```
/// use kirchhoff_dynamics::body_frame::BodyFrameTracker;
/// use kirchhoff_dynamics::gains::SE3Gains;
/// use kirchhoff_dynamics::trajectory::{Helix, Trajectory};
/// use kirchhoff_dynamics::vehicle;
/// use kirchhoff_lie::nalgebra::Matrix3;
/// use kirchhoff_lie::{Momentum, SE3Cotangent};
/// let k = |v: f64| Matrix3::identity() * v;
/// let tracker = BodyFrameTracker::new(
///     vehicle::bluerov2::inertia(),
///     SE3Gains::new(k(20.0), k(4.0), k(20.0), k(40.0)).unwrap(),
/// );
/// let helix = Helix { radius: 2.0, rate: 0.2, climb_rate: 0.05, heading_offset: 1.5708 }
///     .trajectory(&vehicle::bluerov2::inertia());
/// let d = helix.desired(3.0);
/// // on the trajectory the law is the feed-forward
/// let on = tracker.wrench(&d.state(), &d);
/// assert!((on - d.w).0.norm() < 1e-12);
/// let e = tracker.error(&SE3Cotangent::new(d.q, Momentum::zero()), &d);
/// assert!(tracker.lyapunov(&e) > 0.0 && tracker.dissipation(&e) > 0.0);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct BodyFrameTracker<G: LieGroup<N>, const N: usize, K> {
    /// The inertia of the model the controller is designed for.
    pub inertia: Inertia<G::Scalar, N>,
    /// The gains (the potential `Φ` and damping `K_d` of [`TrackingGains`]).
    pub gains: K,
}

/// The left-invariant error: `E = Q_d⁻¹ Q` and `ξ = U - Ad_{E⁻¹} U_d`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyError<G: LieGroup<N>, const N: usize> {
    /// `E = Q_d⁻¹ Q`.
    pub e: G,
    /// `ξ = U - Ad_{E⁻¹} U_d`, with `Ė = E ξ^∧`.
    pub xi: Twist<G::Scalar, N>,
}

impl<G: LieGroup<N>, const N: usize, K: TrackingGains<G, N>> BodyFrameTracker<G, N, K> {
    /// The tracker for a model with inertia `𝕀` and gains `K`.
    pub fn new(inertia: Inertia<G::Scalar, N>, gains: K) -> Self {
        Self { inertia, gains }
    }

    /// The error at state `x` and desired sample `d`.
    #[inline]
    pub fn error(&self, x: &Cotangent<G, N>, d: &Desired<G, N>) -> BodyError<G, N> {
        let e = d.q.inverse().compose(&x.q);
        let u_r = e.inverse().adjoint(&self.inertia.velocity(&d.p));
        BodyError {
            e,
            xi: self.inertia.velocity(&x.p) - u_r,
        }
    }

    /// The law `eq:body_law`.
    #[inline]
    pub fn wrench(&self, x: &Cotangent<G, N>, d: &Desired<G, N>) -> Wrench<G::Scalar, N> {
        let u = self.inertia.velocity(&x.p);
        let u_d = self.inertia.velocity(&d.p);
        let ud_dot = self.inertia.velocity(&(G::coad(&u_d, &d.p) + d.w));
        let e_inv = x.q.inverse().compose(&d.q);
        let u_r = e_inv.adjoint(&u_d);
        let xi = u - u_r;
        let ur_dot = e_inv.adjoint(&ud_dot) - G::bracket(&xi, &u_r);
        let e = e_inv.inverse();
        self.inertia.momentum(&ur_dot)
            - G::coad(&u, &x.p)
            - self.gains.damping(&xi)
            - self.gains.potential_gradient(&e)
    }

    /// `L_B = ½ ξᵀ 𝕀 ξ + Φ(E)` (`eq:body_lyapunov`).
    #[inline]
    pub fn lyapunov(&self, err: &BodyError<G, N>) -> G::Scalar {
        self.inertia.momentum(&err.xi).pair(&err.xi) * <G::Scalar as Scalar>::half()
            + self.gains.potential(&err.e)
    }

    /// `ξᵀ K_d ξ`, so that `L̇_B = -dissipation`.
    #[inline]
    pub fn dissipation(&self, err: &BodyError<G, N>) -> G::Scalar {
        self.gains.damping(&err.xi).pair(&err.xi)
    }
}

impl<G: LieGroup<N>, const N: usize, K: TrackingGains<G, N>> Controller<G, N>
    for BodyFrameTracker<G, N, K>
{
    #[inline]
    fn wrench(&self, x: &Cotangent<G, N>, d: &Desired<G, N>) -> Wrench<G::Scalar, N> {
        BodyFrameTracker::wrench(self, x, d)
    }
    /// `(L_B, ξᵀ K_d ξ)`.
    fn certificate(&self, x: &Cotangent<G, N>, d: &Desired<G, N>) -> (G::Scalar, G::Scalar) {
        let e = self.error(x, d);
        (self.lyapunov(&e), self.dissipation(&e))
    }
}
