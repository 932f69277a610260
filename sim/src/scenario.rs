//! The paper's simulation study (`sec:simulation`) with every parameter in one place.
//!
//! The paper gives the vehicle, the helix radius (2 m) and the perturbation
//! `x₀' = x₀ + (1.0, 1.5, 0.8)`, `R₀' = R₀ exp((1.5, 4.5, 0.6)^×)`; the rest is chosen here and
//! written to the run's manifest. Defaults ([`Scenario::paper`]): helix rate 0.2 rad/s, vertical
//! rate 0.05 m/s, heading along the tangent; the vehicle starts at rest; RKMK4 at 1 kHz for 30 s;
//! ideal fluid (no damping, current or disturbance); gains `K^R_p = 400 I`, `K^R_d = 20 I`,
//! `K^x_p = 20 I`, `K^x_d = 40 I`.
//!
//! Why such a large `K^R_p`: the error is measured in the inertial frame, so a rotational error
//! about the inertial origin moves the vehicle's mass on a lever arm `|x_d| ≥ 2 m`; its effective
//! inertia is about `J + M |x_d|² ≈ 70 kg m²`, not `J = 0.28`. The lever arm also makes the loop
//! stiff: an explicit step needs roughly `h < 2.8 J/(K^x_d |x_d|²)` (about 4 ms here at 30 s).
//! The initial wrench exceeds the thrusters' limits (the perturbation's rotation vector has
//! norm 4.8 rad: 1.5 rad about the opposite axis); the summary reports it.

use kirchhoff_dynamics::body_frame::ErrorFrame;
use kirchhoff_dynamics::certified::Hypotheses;
use kirchhoff_dynamics::closed_loop::{
    AdaptiveSettings, AdaptiveStats, ClosedLoop, Divergence, Flow, IntegrationError, Sample,
    StepSettings, simulate_adaptive, simulate_with,
};
use kirchhoff_dynamics::controller::{SE3Tracker, Tracker};
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::model::{Kirchhoff, LiePoisson, ModelTerms};
use kirchhoff_dynamics::restoring::{Restoring, RestoringFeedback, RestoringLaw, SE3Controller};
use kirchhoff_dynamics::trajectory::{Helix, HelixTrajectory, Trajectory};
use kirchhoff_dynamics::validation::{ParameterError, current_needs_damping, finite};
use kirchhoff_dynamics::vehicle;
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6, Vector3};
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, SO3, Twist};

/// The initial perturbation from the desired state at `t = 0`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Perturbation {
    /// Added to `x_d(0)` (m).
    pub position: [f64; 3],
    /// `R₀ = R_d(0) exp(rotation^×)` (rad).
    pub rotation: [f64; 3],
    /// The initial body momentum `(π, p)`; zero is at rest.
    pub momentum: [f64; 6],
}

/// Integration settings.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IntegratorParams {
    /// The method: `"rkmk4"` (fixed step) or `"rkmk45"` (error-controlled).
    pub method: Method,
    /// Step (s); for `rkmk45` the first step tried.
    pub step: f64,
    /// Horizon (s).
    pub horizon: f64,
    /// Record every n-th step (for `rkmk45`: every `step · output_every` seconds, the same
    /// times).
    pub output_every: usize,
    /// Relative tolerance of `rkmk45` (on the momenta).
    pub rtol: f64,
    /// Absolute tolerance of `rkmk45`.
    pub atol: f64,
    /// A run has diverged when `L_E` passes `divergence_growth · max(L_E(0),
    /// divergence_floor)` ([`Divergence`]).
    pub divergence_growth: f64,
    /// See `divergence_growth` (J).
    pub divergence_floor: f64,
}

impl IntegratorParams {
    /// RKMK4 with the given step, horizon and output interval; the tolerances of `rkmk45`
    /// (`rtol = 1e-7`, `atol = 1e-9`) and the divergence bound (`1e3`, `1 J`) at their defaults.
    pub fn rkmk4(step: f64, horizon: f64, output_every: usize) -> Self {
        Self {
            method: Method::Rkmk4,
            step,
            horizon,
            output_every,
            rtol: 1e-7,
            atol: 1e-9,
            divergence_growth: 1e3,
            divergence_floor: 1.0,
        }
    }

    /// The validated fixed-step settings (the output times of either method) and, for
    /// `rkmk45`, the error-controlled ones. The tolerances are validated whatever the method,
    /// so that every manifest replays.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the integrator's
    /// field that is not finite or out of its range.
    pub fn settings(&self) -> Result<(StepSettings, Option<AdaptiveSettings>), ParameterError> {
        let i = self;
        let mut settings = StepSettings::new(i.step, i.horizon, i.output_every)?;
        let divergence = Divergence::new(i.divergence_growth, i.divergence_floor)?;
        settings.divergence = divergence;
        let adaptive = match i.method {
            Method::Rkmk4 => {
                AdaptiveSettings::check_tolerances(i.rtol, i.atol)?;
                None
            }
            Method::Rkmk45 => {
                let mut a = AdaptiveSettings::new(
                    i.rtol,
                    i.atol,
                    i.horizon,
                    i.step * i.output_every as f64,
                )?
                .with_steps(i.step, (1e-12 * i.horizon).min(i.step))?;
                a.divergence = divergence;
                Some(a)
            }
        };
        Ok((settings, adaptive))
    }
}

/// Integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// RKMK4, fixed step (`dexp⁻¹` truncated to the terms that keep order 4).
    Rkmk4,
    /// RKMK with the Dormand–Prince 5(4) pair, error-controlled
    /// ([`simulate_adaptive`]).
    Rkmk45,
}

/// The law the controller flies and what it does about weight and buoyancy.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControllerParams {
    /// The error the law measures: `"spatial"` (the paper's, about the inertial origin) or
    /// `"body"` (the body-frame law, no lever arm; [`BodyFrameTracker`](kirchhoff_dynamics::body_frame::BodyFrameTracker)).
    pub frame: ErrorFrame,
    /// `"ignore"`, `"compensate"` (at the measured attitude) or `"credit"` (compensate, keeping
    /// the righting moment as a potential) ([`RestoringLaw`]).
    pub restoring: RestoringLaw,
    /// The weight, buoyancy and centres the controller believes; by default the plant's
    /// (`model_terms.restoring`). Give it to study a controller whose model is wrong.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub restoring_model: Option<Restoring<f64>>,
}

impl Default for ControllerParams {
    /// The paper's law: its error, nothing for weight and buoyancy.
    fn default() -> Self {
        Self {
            frame: ErrorFrame::Spatial,
            restoring: RestoringLaw::Ignore,
            restoring_model: None,
        }
    }
}

impl ControllerParams {
    /// The validated restoring term, with the plant's weight and buoyancy unless
    /// `restoring_model` is given.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] for an invalid restoring
    /// model, or crediting a top-heavy vehicle.
    pub fn feedback(
        &self,
        plant: &ModelTerms<f64>,
    ) -> Result<RestoringFeedback<f64>, ParameterError> {
        RestoringFeedback::new(
            self.restoring,
            self.restoring_model.unwrap_or(plant.restoring),
        )
    }

    /// The controller of a run: the tracker in the chosen frame with the restoring term.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] for an invalid restoring
    /// model, or crediting a top-heavy vehicle.
    pub fn controller(
        &self,
        tracker: &SE3Tracker<f64>,
        plant: &ModelTerms<f64>,
    ) -> Result<SE3Controller, ParameterError> {
        Ok(SE3Controller::new(
            self.frame,
            tracker,
            self.feedback(plant)?,
        ))
    }
}

/// Every parameter of a run.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Scenario {
    /// The vehicle's inertia (validated when read).
    pub vehicle: Inertia<f64, 6>,
    /// The plant's inertia when it is not the one the controller is designed for (`vehicle`):
    /// a model error the controller does not know (sweeps set it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plant_vehicle: Option<Inertia<f64, 6>>,
    /// The gains (validated by [`build`](Self::build)).
    pub gains: SE3Gains<f64>,
    /// The reference helix.
    pub helix: Helix,
    /// The initial condition.
    pub perturbation: Perturbation,
    /// The integrator.
    pub integrator: IntegratorParams,
    /// Extra model terms (all zero: the paper's ideal fluid).
    pub model_terms: ModelTerms<f64>,
    /// The law the controller flies (by default the paper's).
    pub controller: ControllerParams,
}

impl Default for Scenario {
    fn default() -> Self {
        Self::paper()
    }
}

impl Scenario {
    /// The paper's study with this project's choices for what the paper leaves open.
    pub fn paper() -> Self {
        let k = |v: f64| Matrix3::identity() * v;
        Self {
            vehicle: vehicle::bluerov2::inertia(),
            plant_vehicle: None,
            gains: SE3Gains {
                k_rp: k(400.0),
                k_rd: k(20.0),
                k_xp: k(20.0),
                k_xd: k(40.0),
            },
            helix: Helix {
                radius: 2.0,
                rate: 0.2,
                climb_rate: 0.05,
                heading_offset: core::f64::consts::FRAC_PI_2,
            },
            perturbation: Perturbation {
                position: [1.0, 1.5, 0.8],
                rotation: [1.5, 4.5, 0.6],
                momentum: [0.0; 6],
            },
            integrator: IntegratorParams::rkmk4(1e-3, 30.0, 10),
            model_terms: ModelTerms::default(),
            controller: ControllerParams::default(),
        }
    }

    /// Whether the theorem covers the run: the plant is the controller's model, or differs from
    /// it only by weight and buoyancy that the controller compensates or credits with the
    /// plant's own parameters (and the plant's inertia is the controller's).
    pub fn theorem_covers(&self) -> bool {
        let t = &self.model_terms;
        let others = ModelTerms {
            restoring: Restoring::default(),
            ..*t
        };
        let restoring_handled = t.restoring.is_zero()
            || (self.controller.restoring != RestoringLaw::Ignore
                && self
                    .controller
                    .restoring_model
                    .is_none_or(|m| m == t.restoring));
        others.is_zero()
            && restoring_handled
            && self.plant_vehicle.is_none_or(|p| p == self.vehicle)
    }

    /// Whether the certificate's hypotheses hold for the run: the theorem covers the plant
    /// ([`theorem_covers`](Self::theorem_covers)), and the law is the body-frame one or the
    /// helix has a bounded lever arm (it is level).
    pub fn hypotheses(&self) -> Hypotheses {
        Hypotheses::of(
            self.theorem_covers(),
            self.controller.frame,
            self.helix.lever_arm_bound(),
        )
    }

    /// Validates every parameter and builds the run.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the first
    /// parameter that is not finite or breaks its rule.
    pub fn build(&self) -> Result<Run, ParameterError> {
        // re-validated: fields may have been set after reading
        let inertia = Inertia::new(*self.vehicle.matrix())?;
        let plant_inertia = match &self.plant_vehicle {
            Some(p) => Inertia::new(*p.matrix())?,
            None => inertia,
        };
        let g = &self.gains;
        let gains = SE3Gains::new(g.k_rp, g.k_rd, g.k_xp, g.k_xd)?;
        let h = &self.helix;
        for (what, value) in [
            ("helix.radius", h.radius),
            ("helix.rate", h.rate),
            ("helix.climb_rate", h.climb_rate),
            ("helix.heading_offset", h.heading_offset),
        ] {
            finite(what, &[value])?;
        }
        let (settings, adaptive) = self.integrator.settings()?;
        let p = &self.perturbation;
        let t = &self.model_terms;
        for (what, v) in [
            ("perturbation.position", &p.position[..]),
            ("perturbation.rotation", &p.rotation[..]),
            ("perturbation.momentum", &p.momentum[..]),
            ("model_terms.linear_damping", &t.linear_damping[..]),
            ("model_terms.quadratic_damping", &t.quadratic_damping[..]),
            ("model_terms.current", t.current.as_slice()),
            (
                "model_terms.disturbance_force",
                t.disturbance_force.as_slice(),
            ),
            (
                "model_terms.disturbance_torque",
                t.disturbance_torque.as_slice(),
            ),
        ] {
            finite(what, v)?;
        }
        for (what, c) in [
            ("model_terms.linear_damping", &t.linear_damping),
            ("model_terms.quadratic_damping", &t.quadratic_damping),
        ] {
            if let Some(&neg) = c.iter().find(|x| **x < 0.0) {
                return Err(ParameterError::OutOfRange {
                    what,
                    value: neg,
                    requirement: "non-negative",
                });
            }
        }
        current_needs_damping(
            t.linear_damping.iter().chain(&t.quadratic_damping),
            t.current.as_slice(),
        )?;
        t.restoring.check()?;
        let helix = h.trajectory(&inertia);
        let d0 = helix.desired(0.0);
        let q0 = SE3::new(
            d0.q.rotation
                .compose(&SO3::exp(&Twist(Vector3::from(p.rotation)))),
            d0.q.translation + Vector3::from(p.position),
        );
        let x0 = SE3Cotangent::new(q0, Momentum::from_fn(|k| p.momentum[k]));
        let terms = *t;
        let tracker = Tracker { inertia, gains };
        Ok(Run {
            plant: Kirchhoff {
                ideal: LiePoisson::new(plant_inertia),
                terms: (!terms.is_zero()).then_some(terms),
            },
            tracker,
            controller: self.controller.controller(&tracker, &terms)?,
            helix,
            x0,
            settings,
            adaptive,
        })
    }
}

/// A validated, ready-to-run scenario.
#[derive(Clone, Copy, Debug)]
pub struct Run {
    /// The simulated vehicle.
    pub plant: Kirchhoff<f64>,
    /// The paper's tracker (designed for the ideal model).
    pub tracker: SE3Tracker<f64>,
    /// What flies: the tracker in the scenario's frame with its restoring term.
    pub controller: SE3Controller,
    /// The reference.
    pub helix: HelixTrajectory,
    /// The initial state.
    pub x0: SE3Cotangent<f64>,
    /// The integration settings (fixed step, and the output times of either method).
    pub settings: StepSettings,
    /// Set for the error-controlled method.
    pub adaptive: Option<AdaptiveSettings>,
}

/// One output sample of the SE(3) scenario.
pub type SE3Sample = Sample<SE3<f64>, 6>;

impl Run {
    /// Simulates with the scenario's method, calling `record` at every output sample (return
    /// `()`, or a [`ControlFlow`](core::ops::ControlFlow) to stop early); returns the state at
    /// the horizon and, for the error-controlled method, its step statistics. Fails when the
    /// run diverges ([`Divergence`]), the error control gives up, or `record` breaks; the
    /// samples recorded until then are valid.
    ///
    /// # Errors
    ///
    /// [`IntegrationError`] when the run stops
    /// before its horizon (a non-finite state or reference, a divergence, the error control giving
    /// up).
    pub fn simulate<F: Flow>(
        &self,
        record: impl FnMut(&SE3Sample) -> F,
    ) -> Result<(SE3Cotangent<f64>, Option<AdaptiveStats>), IntegrationError> {
        simulate_with(
            &self.closed_loop(),
            self.x0,
            &self.settings,
            self.adaptive.as_ref(),
            record,
        )
    }

    /// Simulates with the error-controlled RKMK 5(4) and the given settings, whatever the
    /// scenario's method, calling `record` at every output sample.
    ///
    /// # Errors
    ///
    /// [`IntegrationError`] when the run stops
    /// before its horizon.
    pub fn simulate_adaptive<F: Flow>(
        &self,
        adaptive: &AdaptiveSettings,
        record: impl FnMut(&SE3Sample) -> F,
    ) -> Result<(SE3Cotangent<f64>, AdaptiveStats), IntegrationError> {
        simulate_adaptive(&self.closed_loop(), self.x0, adaptive, record)
    }

    fn closed_loop(
        &self,
    ) -> ClosedLoop<'_, Kirchhoff<f64>, SE3Controller, HelixTrajectory, SE3<f64>, 6> {
        ClosedLoop::new(&self.plant, &self.controller, &self.helix)
    }

    /// Simulates and keeps every output sample.
    ///
    /// # Errors
    ///
    /// [`IntegrationError`] when the run stops
    /// before its horizon.
    pub fn samples(&self) -> Result<Vec<SE3Sample>, IntegrationError> {
        let mut v = Vec::with_capacity(self.expected_samples());
        self.simulate(|s| v.push(*s))?;
        Ok(v)
    }

    /// The number of samples a complete run records.
    pub fn expected_samples(&self) -> usize {
        match &self.adaptive {
            None => self.settings.samples(),
            Some(a) => a.samples(),
        }
    }

    /// The full 6x6 inertia.
    pub fn inertia_matrix(&self) -> Matrix6<f64> {
        *self.tracker.inertia.matrix()
    }
}

macro_rules! default_from_paper {
    ($($t:ident => $f:ident),*) => {$(
        impl Default for $t {
            fn default() -> Self {
                Scenario::paper().$f
            }
        }
    )*};
}
default_from_paper!(Perturbation => perturbation, IntegratorParams => integrator);
