//! Gravity and buoyancy with offset centres: the restoring wrench as the gradient of a potential,
//! its advected-parameter form, and three ways a tracker can treat it (`docs/math.md`,
//! section 11).
//!
//! Frames are `z` down (inertial and body), so gravity is `+e₃` in the inertial frame and
//! `Γ = Rᵀe₃` in the body frame. The weight `W = m g` acts at the centre of gravity `r_g`, the
//! buoyancy `B = ρ g ∇` at the centre of buoyancy `r_b` (body frame, from the body origin):
//!
//! ```text
//! V(R, x) = -W e₃ᵀ(x + R r_g) + B e₃ᵀ(x + R r_b) = (B - W) e₃ᵀx - e₃ᵀR c,   c = W r_g - B r_b
//! W_rest(Q) = -∇V(Q) = (c × Γ, (W - B) Γ)                                    (eq:restoring)
//! Ṗ = ad*_U P + W_rest(Q) + W,   Γ̇ = Γ × ω                                   (advected form)
//! ```
//!
//! `∇V` is the left-trivialised gradient (`d/dt V(Q) = ⟨∇V(Q), U⟩` when `Q̇ = Q U^∧`), so the
//! plant stays Lie–Poisson with a potential: `H + V` is conserved without input. In Fossen's
//! notation `W_rest` is `-g(η)` with the blocks swapped (rotation first).
//!
//! The laws ([`RestoringLaw`]), added to a tracker's wrench:
//!
//! * `Ignore`: nothing; the theorem does not hold.
//! * `Compensate`: `-W_rest(Q)` at the measured attitude; the closed loop is the paper's, and
//!   `L̇_E = -U_Eᵀ K_d U_E` holds unchanged.
//! * `Credit`: `-W_rest(Q) - Ad*_{Q_d} ∇Ṽ(Q_E)` with the error potential
//!   `Ṽ(Q_E) = c₃ (1 - e₃ᵀ R_E e₃)` (`c₃ = e₃ᵀc ≥ 0`: the centre of gravity below the centre
//!   of buoyancy); `L_E + Ṽ` has `L̇ = -U_Eᵀ K_d U_E`. On a level trajectory (`R_d e₃ = e₃`)
//!   with `c = c₃ e₃` its torque cancels nothing: the restoring moment itself supplies the
//!   roll and pitch stiffness `c₃`, and the law only compensates the net buoyancy `(W - B) Γ`.

use crate::tracking_error::Desired;
use crate::validation::{ParameterError, finite, non_negative};
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, Scalar, Twist, Wrench, skew_part_vee};

/// Weight and buoyancy with their centres, in a `z`-down body frame.
///
/// ```
/// use kirchhoff_dynamics::restoring::Restoring;
/// use kirchhoff_dynamics::vehicle::bluerov2;
/// use kirchhoff_lie::{LieGroup, SE3};
/// let r = bluerov2::restoring();
/// // upright at rest: only the net buoyancy, 2 N upwards (-z)
/// let w = r.wrench(&SE3::identity());
/// assert!((w.0[5] + 2.0).abs() < 1e-12 && w.0.rows(0, 5).norm() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        deny_unknown_fields,
        default,
        bound = "S: serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct Restoring<S: Scalar> {
    /// The weight `W = m g` (N).
    pub weight: S,
    /// The buoyancy `B = ρ g ∇` (N).
    pub buoyancy: S,
    /// The centre of gravity `r_g` (m, body frame, `z` down). Files written before the spelling
    /// was settled say `center_of_gravity`, which is read too.
    #[cfg_attr(
        feature = "serde",
        serde(with = "crate::serde_matrix::list", alias = "center_of_gravity")
    )]
    pub centre_of_gravity: Vector3<S>,
    /// The centre of buoyancy `r_b` (m, body frame, `z` down); `center_of_buoyancy` is read too.
    #[cfg_attr(
        feature = "serde",
        serde(with = "crate::serde_matrix::list", alias = "center_of_buoyancy")
    )]
    pub centre_of_buoyancy: Vector3<S>,
}

impl<S: Scalar> Default for Restoring<S> {
    /// No weight and no buoyancy (the paper's model).
    fn default() -> Self {
        Self {
            weight: S::zero(),
            buoyancy: S::zero(),
            centre_of_gravity: Vector3::zeros(),
            centre_of_buoyancy: Vector3::zeros(),
        }
    }
}

/// `Γ = Rᵀ e₃`: gravity's direction in the body frame (the third row of `R`).
#[inline]
pub fn gravity_direction<S: Scalar>(q: &SE3<S>) -> Vector3<S> {
    let r = q.rotation.matrix();
    Vector3::new(r[(2, 0)], r[(2, 1)], r[(2, 2)])
}

impl<S: Scalar> Restoring<S> {
    /// Whether there is neither weight nor buoyancy (whatever the centres): no wrench.
    pub fn is_zero(&self) -> bool {
        self.weight == S::zero() && self.buoyancy == S::zero()
    }

    /// `c = W r_g - B r_b` (N m): the restoring moment is `c × Γ`.
    #[inline]
    pub fn moment_vector(&self) -> Vector3<S> {
        self.centre_of_gravity * self.weight - self.centre_of_buoyancy * self.buoyancy
    }

    /// `V(R, x) = (B - W) e₃ᵀx - e₃ᵀ R c` (J), zero at the identity.
    #[inline]
    pub fn potential(&self, q: &SE3<S>) -> S {
        (self.buoyancy - self.weight) * q.translation[2]
            - gravity_direction(q).dot(&self.moment_vector())
    }

    /// `(c × Γ, (W - B) Γ)` for a gravity direction `Γ` in the body frame (the advected form).
    #[inline]
    pub fn wrench_at(&self, gamma: &Vector3<S>) -> Wrench<S, 6> {
        Wrench::join(
            self.moment_vector().cross(gamma),
            gamma * (self.weight - self.buoyancy),
        )
    }

    /// `W_rest(Q) = -∇V(Q)` (`eq:restoring`), body frame.
    #[inline]
    pub fn wrench(&self, q: &SE3<S>) -> Wrench<S, 6> {
        self.wrench_at(&gravity_direction(q))
    }

    /// `c₃ = e₃ᵀ c`, the roll and pitch stiffness of the restoring moment at upright (N m/rad).
    #[inline]
    pub fn righting_stiffness(&self) -> S {
        self.moment_vector()[2]
    }

    /// The credited error potential `Ṽ(Q_E) = c₃ (1 - e₃ᵀ R_E e₃) = ½ tr(K_c (I - R_E))`,
    /// `K_c = 2 c₃ e₃e₃ᵀ`, evaluated without cancellation near `R_E = I`.
    pub fn credited_potential(&self, q_e: &SE3<S>) -> S {
        crate::controller::half_trace_potential(&self.credited_gains(), q_e.rotation.matrix())
    }

    /// `∇Ṽ(Q_E) = (ℙ_so(3)(K_c R_E)^∨, 0)`.
    pub fn credited_gradient(&self, q_e: &SE3<S>) -> Momentum<S, 6> {
        Momentum::join(
            skew_part_vee(&(self.credited_gains() * q_e.rotation.matrix())),
            Vector3::zeros(),
        )
    }

    fn credited_gains(&self) -> Matrix3<S> {
        let k = self.righting_stiffness() * S::two();
        let z = S::zero();
        Matrix3::new(z, z, z, z, z, z, z, z, k)
    }
}

impl Restoring<f64> {
    /// Checks the parameters: finite, weight and buoyancy non-negative, and `c = W r_g - B r_b`
    /// finite (so the wrench and the potential are).
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the field when a
    /// weight, buoyancy or centre is not finite, or a weight or buoyancy is negative.
    pub fn check(&self) -> Result<(), ParameterError> {
        non_negative("restoring.weight", self.weight)?;
        non_negative("restoring.buoyancy", self.buoyancy)?;
        finite(
            "restoring.centre_of_gravity",
            self.centre_of_gravity.as_slice(),
        )?;
        finite(
            "restoring.centre_of_buoyancy",
            self.centre_of_buoyancy.as_slice(),
        )?;
        let c = self.moment_vector();
        if let Some(&v) = c.iter().find(|v| !v.is_finite()) {
            return Err(ParameterError::OutOfRange {
                what: "restoring",
                value: v,
                requirement: "small enough that W r_g - B r_b is finite",
            });
        }
        Ok(())
    }
}

/// The Kirchhoff equations with the restoring wrench in the advected-parameter form: the
/// reduced state is `(P, Γ)`, the gravity direction `Γ = Rᵀe₃` advected by the rotation.
///
/// ```text
/// U = 𝕀⁻¹P,   Ṗ = ad*_U P + (c × Γ, (W - B) Γ) + W,   Γ̇ = Γ × ω
/// ```
///
/// The attitude enters only through `Γ` (the model is symmetric under rotations about the
/// vertical and under translations); `|Γ|` is a Casimir.
#[derive(Clone, Copy, Debug)]
pub struct Advected<S: Scalar> {
    /// The inertia.
    pub inertia: crate::inertia::Inertia<S, 6>,
    /// Weight and buoyancy.
    pub restoring: Restoring<S>,
}

impl<S: Scalar> Advected<S> {
    /// `(U, Ṗ, Γ̇)` at `(P, Γ)` under the input wrench `w`.
    pub fn rates(
        &self,
        p: &Momentum<S, 6>,
        gamma: &Vector3<S>,
        w: &Wrench<S, 6>,
    ) -> (Twist<S, 6>, Momentum<S, 6>, Vector3<S>) {
        let u = self.inertia.velocity(p);
        let pdot = SE3::<S>::coad(&u, p) + self.restoring.wrench_at(gamma) + *w;
        let (omega, _) = u.split();
        (u, pdot, gamma.cross(&omega))
    }
}

/// How a tracker treats the restoring wrench of the model it is given.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum RestoringLaw {
    /// Leave it to the plant (no term added).
    #[default]
    Ignore,
    /// Cancel it at the measured attitude: `-W_rest(Q)`.
    Compensate,
    /// Cancel it but keep the righting moment as the error potential `Ṽ`:
    /// `-W_rest(Q) - Ad*_{Q_d} ∇Ṽ(Q_E)`.
    Credit,
}

/// A restoring law with the model of weight and buoyancy the controller believes (which may
/// differ from the plant's).
///
/// ```
/// use kirchhoff_dynamics::restoring::{RestoringFeedback, RestoringLaw};
/// use kirchhoff_dynamics::trajectory::{Helix, Trajectory};
/// use kirchhoff_dynamics::vehicle::{self, bluerov2};
/// use kirchhoff_lie::{Momentum, SE3Cotangent};
/// let f = RestoringFeedback::new(RestoringLaw::Credit, bluerov2::restoring()).unwrap();
/// let d = Helix { radius: 2.0, rate: 0.2, climb_rate: 0.05, heading_offset: 1.5708 }
///     .trajectory(&vehicle::bluerov2::inertia())
///     .desired(0.0);
/// let x = SE3Cotangent::new(d.q, Momentum::zero());
/// // on the (level) helix the credited law only cancels the net buoyancy: no torque
/// let w = f.wrench(&x, &d);
/// assert!(w.split().0.norm() < 1e-12 && (w.split().1.norm() - 2.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        deny_unknown_fields,
        default,
        bound = "S: serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct RestoringFeedback<S: Scalar> {
    /// The law.
    pub law: RestoringLaw,
    /// The controller's model of weight and buoyancy.
    pub model: Restoring<S>,
}

impl<S: Scalar> Default for RestoringFeedback<S> {
    /// No restoring term (the law `Ignore`, no weight or buoyancy).
    fn default() -> Self {
        Self {
            law: RestoringLaw::Ignore,
            model: Restoring::default(),
        }
    }
}

impl RestoringFeedback<f64> {
    /// A validated feedback: the model's parameters are checked, and `Credit` needs
    /// `c₃ = e₃ᵀ(W r_g - B r_b) ≥ 0` (the centre of gravity below the centre of buoyancy),
    /// without which `Ṽ` has a maximum at the identity.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] for an invalid model, or
    /// crediting a top-heavy vehicle (`c₃ < 0`).
    pub fn new(law: RestoringLaw, model: Restoring<f64>) -> Result<Self, ParameterError> {
        model.check()?;
        if law == RestoringLaw::Credit && model.righting_stiffness() < 0.0 {
            return Err(ParameterError::OutOfRange {
                what: "restoring.centre_of_gravity",
                value: model.righting_stiffness(),
                requirement: "below the centre of buoyancy for the credit law: \
                              e3·(W r_g - B r_b) >= 0",
            });
        }
        Ok(Self { law, model })
    }
}

impl<S: Scalar> RestoringFeedback<S> {
    /// The term added to a tracker's wrench at state `x` and desired sample `d`.
    pub fn wrench(&self, x: &SE3Cotangent<S>, d: &Desired<SE3<S>, 6>) -> Wrench<S, 6> {
        match self.law {
            RestoringLaw::Ignore => Wrench::zero(),
            RestoringLaw::Compensate => -self.model.wrench(&x.q),
            RestoringLaw::Credit => {
                let q_e = x.q.compose(&d.q.inverse());
                -self.model.wrench(&x.q) - d.q.coadjoint(&self.model.credited_gradient(&q_e))
            }
        }
    }

    /// The same for the body-frame tracker ([`BodyFrameTracker`](crate::body_frame::BodyFrameTracker)),
    /// whose potential is a function of `E = Q_d⁻¹Q` in the body frame: `Credit` adds
    /// `-W_rest(Q) - ∇Ṽ(E)` (`Ṽ(E) = c₃(1 - e₃ᵀR_E e₃)` equals `V`'s rotational part on a level
    /// trajectory there too).
    pub fn wrench_body(&self, x: &SE3Cotangent<S>, d: &Desired<SE3<S>, 6>) -> Wrench<S, 6> {
        match self.law {
            RestoringLaw::Credit => {
                let e = d.q.inverse().compose(&x.q);
                -self.model.wrench(&x.q) - self.model.credited_gradient(&e)
            }
            _ => self.wrench(x, d),
        }
    }

    /// What the law adds to the Lyapunov function: `Ṽ(Q_E)` for `Credit`, zero otherwise
    /// (for the body-frame tracker, evaluate it at `E`).
    pub fn potential(&self, q_e: &SE3<S>) -> S {
        match self.law {
            RestoringLaw::Credit => self.model.credited_potential(q_e),
            _ => S::zero(),
        }
    }
}

/// A tracker on SE(3) with a restoring term: the paper's
/// ([`SE3Tracker`](crate::controller::SE3Tracker)) or the body-frame one, plus
/// [`RestoringFeedback`]; its certificate adds the credited `Ṽ` for `Credit`.
#[derive(Clone, Copy, Debug)]
pub struct WithRestoring<C, S: Scalar> {
    /// The tracker.
    pub tracker: C,
    /// Its term for weight and buoyancy.
    pub feedback: RestoringFeedback<S>,
}

/// Which error pose a tracker's potential is a function of, and so where the credited `Ṽ` is
/// evaluated and how its gradient enters: the paper's `Q_E = Q Q_d⁻¹` (gradient through
/// `Ad*_{Q_d}`) or the body-frame `E = Q_d⁻¹ Q` (gradient as it is).
pub trait ErrorPose<S: Scalar>: crate::controller::Controller<SE3<S>, 6> {
    /// The error pose.
    fn error_pose(x: &SE3Cotangent<S>, d: &Desired<SE3<S>, 6>) -> SE3<S>;
    /// The restoring term of `feedback` for this tracker.
    fn restoring_term(
        feedback: &RestoringFeedback<S>,
        x: &SE3Cotangent<S>,
        d: &Desired<SE3<S>, 6>,
    ) -> Wrench<S, 6>;
}

impl<S: Scalar, K: crate::controller::TrackingGains<SE3<S>, 6>> ErrorPose<S>
    for crate::controller::Tracker<SE3<S>, 6, K>
{
    fn error_pose(x: &SE3Cotangent<S>, d: &Desired<SE3<S>, 6>) -> SE3<S> {
        x.q.compose(&d.q.inverse())
    }
    fn restoring_term(
        feedback: &RestoringFeedback<S>,
        x: &SE3Cotangent<S>,
        d: &Desired<SE3<S>, 6>,
    ) -> Wrench<S, 6> {
        feedback.wrench(x, d)
    }
}

impl<S: Scalar, K: crate::controller::TrackingGains<SE3<S>, 6>> ErrorPose<S>
    for crate::body_frame::BodyFrameTracker<SE3<S>, 6, K>
{
    fn error_pose(x: &SE3Cotangent<S>, d: &Desired<SE3<S>, 6>) -> SE3<S> {
        d.q.inverse().compose(&x.q)
    }
    fn restoring_term(
        feedback: &RestoringFeedback<S>,
        x: &SE3Cotangent<S>,
        d: &Desired<SE3<S>, 6>,
    ) -> Wrench<S, 6> {
        feedback.wrench_body(x, d)
    }
}

impl<S: Scalar, C: ErrorPose<S>> crate::controller::Controller<SE3<S>, 6> for WithRestoring<C, S> {
    fn wrench(&self, x: &SE3Cotangent<S>, d: &Desired<SE3<S>, 6>) -> Wrench<S, 6> {
        // the tracker's wrench itself when nothing is added (no `+ 0` to change a `-0`)
        match self.feedback.law {
            RestoringLaw::Ignore => self.tracker.wrench(x, d),
            _ => self.tracker.wrench(x, d) + C::restoring_term(&self.feedback, x, d),
        }
    }
    /// The tracker's `(L, D)`, with the credited `Ṽ` added to `L` for `Credit`.
    fn certificate(&self, x: &SE3Cotangent<S>, d: &Desired<SE3<S>, 6>) -> (S, S) {
        let (l, diss) = self.tracker.certificate(x, d);
        match self.feedback.law {
            RestoringLaw::Credit => (l + self.feedback.potential(&C::error_pose(x, d)), diss),
            _ => (l, diss),
        }
    }
}

/// An SE(3) tracker in either frame with its restoring term: what a scenario or a sampled loop
/// flies ([`ErrorFrame`](crate::body_frame::ErrorFrame) picks the tracker; both take the same
/// inertia and gains).
#[derive(Clone, Copy, Debug)]
pub enum SE3Controller {
    /// The paper's error.
    Spatial(WithRestoring<crate::controller::SE3Tracker<f64>, f64>),
    /// The body-frame error.
    Body(
        WithRestoring<
            crate::body_frame::BodyFrameTracker<SE3<f64>, 6, crate::gains::SE3Gains<f64>>,
            f64,
        >,
    ),
}

impl SE3Controller {
    /// The tracker's inertia and gains in `frame`, with `feedback`.
    pub fn new(
        frame: crate::body_frame::ErrorFrame,
        tracker: &crate::controller::SE3Tracker<f64>,
        feedback: RestoringFeedback<f64>,
    ) -> Self {
        match frame {
            crate::body_frame::ErrorFrame::Spatial => Self::Spatial(WithRestoring {
                tracker: *tracker,
                feedback,
            }),
            crate::body_frame::ErrorFrame::Body => Self::Body(WithRestoring {
                tracker: crate::body_frame::BodyFrameTracker::new(tracker.inertia, tracker.gains),
                feedback,
            }),
        }
    }
}

impl crate::controller::Controller<SE3<f64>, 6> for SE3Controller {
    #[inline]
    fn wrench(&self, x: &SE3Cotangent<f64>, d: &Desired<SE3<f64>, 6>) -> Wrench<f64, 6> {
        match self {
            Self::Spatial(c) => c.wrench(x, d),
            Self::Body(c) => c.wrench(x, d),
        }
    }
    fn certificate(&self, x: &SE3Cotangent<f64>, d: &Desired<SE3<f64>, 6>) -> (f64, f64) {
        match self {
            Self::Spatial(c) => c.certificate(x, d),
            Self::Body(c) => c.certificate(x, d),
        }
    }
}
