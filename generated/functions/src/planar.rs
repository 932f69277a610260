//! The planar vessel's tracking law on SE(2) and its Jacobian: a second client of the public
//! API, written exactly as a user's crate would (only public items of `kirchhoff-codegen` and
//! `kirchhoff-dynamics`).
//!
//! The Jacobian is with respect to the state `(Q, P) ∈ SE(2) ⋉ se(2)*`: its columns are
//! `(δθ, δv₁, δv₂)`, the right perturbation `Q exp(δξ)` (body frame, rotation first), then the
//! momentum `(π, p₁, p₂)`.

use kirchhoff_codegen::types::{Matrix2, Matrix3, Momentum, SE2, SE2Cotangent, Wrench};
use kirchhoff_codegen::{Body, Function, arguments};
use kirchhoff_dynamics::controller::{SE2Tracker, Tracker};
use kirchhoff_dynamics::gains::SE2Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_lie::Scalar;

arguments! {
    /// The arguments of the planar tracking law: the state, the desired state and feed-forward,
    /// the inverse inertia and the gains.
    pub struct PlanarArgs {
        /// The state `(Q, P)`: pose in the plane, body momentum `(π, p₁, p₂)`.
        x: SE2Cotangent,
        /// The desired pose `Q_d`.
        q_d: SE2,
        /// The desired momentum `P_d`.
        p_d: Momentum<3>,
        /// The feed-forward wrench `W_d = Ṗ_d - ad*_{U_d} P_d` (yaw moment, surge and sway force).
        w_d: Momentum<3>,
        /// Inverse inertia `𝕀⁻¹` (yaw first; symmetric positive definite).
        i_inv: Matrix3,
        /// Heading stiffness `k^R_p` (positive).
        k_rp: Scalar,
        /// Heading damping `k^R_d` (positive).
        k_rd: Scalar,
        /// Position stiffness `K^x_p` (symmetric positive definite).
        k_xp: Matrix2,
        /// Position damping `K^x_d` (symmetric positive definite).
        k_xd: Matrix2,
    }
}

impl<S: Scalar> PlanarArgs<S> {
    /// The library values: state, desired sample, tracker.
    pub fn values(&self) -> (SE2Cotangent<S>, Desired<SE2<S>, 3>, SE2Tracker<S>) {
        let d = Desired {
            q: self.q_d,
            p: self.p_d,
            w: self.w_d,
        };
        let gains = SE2Gains {
            k_rp: self.k_rp,
            k_rd: self.k_rd,
            k_xp: self.k_xp,
            k_xd: self.k_xd,
        };
        // the law reads only 𝕀⁻¹
        let inertia = Inertia::from_parts_unchecked(Matrix3::zeros(), self.i_inv);
        (self.x, d, Tracker::new(inertia, gains))
    }
}

/// The planar law `W` ([`Tracker::wrench`] on SE(2)).
pub struct PlanarLaw;
impl Body for PlanarLaw {
    type Args<S: Scalar> = PlanarArgs<S>;
    type Output<S: Scalar> = Wrench<S, 3>;
    fn eval<S: Scalar>(a: &PlanarArgs<S>) -> Wrench<S, 3> {
        let (x, d, tracker) = a.values();
        tracker.wrench(&x, &d)
    }
}

/// The planar functions.
pub fn all() -> Vec<Function> {
    vec![
        Function::new::<PlanarLaw>(
            "planar_law",
            "The planar tracking law `W = (τ, f₁, f₂)` on SE(2) (the coordinate-free law of \
             `docs/math.md`, section 6, for a surface vessel).",
        ),
        Function::new::<PlanarLaw>(
            "planar_law_jacobian",
            "The planar tracking law `W` and its 3x6 Jacobian with respect to the state \
             `(Q, P)`: `(δθ, δv₁, δv₂)` on the right, then the momentum.",
        )
        .jacobian(&["x"]),
    ]
}

/// The arguments of the planar law at a state, desired sample and controller (for tests and
/// the embedded run; `PlanarArgs::storage` gives the generated struct's entries).
pub fn planar_args(
    x: &SE2Cotangent<f64>,
    d: &Desired<SE2<f64>, 3>,
    tracker: &SE2Tracker<f64>,
) -> PlanarArgs<f64> {
    let g = &tracker.gains;
    PlanarArgs {
        x: *x,
        q_d: d.q,
        p_d: d.p,
        w_d: d.w,
        i_inv: *tracker.inertia.inverse(),
        k_rp: g.k_rp,
        k_rd: g.k_rd,
        k_xp: g.k_xp,
        k_xd: g.k_xd,
    }
}
