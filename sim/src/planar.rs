//! The planar scenario: CyberShip II on `SE(2) ⋉ se(2)*` tracking a figure-eight with the same
//! generic tracker as the submersible (`kirchhoff simulate --scenario cybership2-figure-eight`).
//!
//! Every parameter is a library type: the vessel's [`Inertia`] (read as its matrix, validated),
//! [`SE2Gains`], the [`FigureEight`] curve (its `U_d`, `P_d`, `W_d` by dual numbers), the
//! initial perturbation, the integrator ([`IntegratorParams`], shared with the SE(3) scenario)
//! and optional [`PlanarTerms`]. Defaults ([`PlanarScenario::cybership2`]): a 4 m × 2 m eight
//! at 0.05 rad/s (a loop in about 126 s), gains `k^R_p = 20`, `k^R_d = 10`, `K^x_p = 10 I`,
//! `K^x_d = 20 I`, start 1 m ahead and 1.5 m to port with the heading 2.5 rad off, at rest;
//! RKMK4 at 100 Hz for 160 s; ideal fluid.

use crate::scenario::IntegratorParams;
use kirchhoff_dynamics::closed_loop::{
    AdaptiveSettings, AdaptiveStats, ClosedLoop, Flow, IntegrationError, Sample, StepSettings,
    simulate_with,
};
use kirchhoff_dynamics::controller::{SE2Tracker, Tracker};
use kirchhoff_dynamics::gains::SE2Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::model::{LiePoisson, PlanarTerms, PlanarVessel};
use kirchhoff_dynamics::trajectory::{CurveTrajectory, FigureEight, Trajectory};
use kirchhoff_dynamics::validation::{ParameterError, current_needs_damping, finite};
use kirchhoff_dynamics::vehicle::cybership2;
use kirchhoff_lie::nalgebra::{Matrix2, Vector2};
use kirchhoff_lie::{LieGroup, Momentum, SE2, SE2Cotangent, SO2};

/// The initial perturbation from the desired state at `t = 0`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanarPerturbation {
    /// In the desired body frame: `x₀ = x_d + R_d position` (m).
    pub position: [f64; 2],
    /// `ψ₀ = ψ_d + heading` (rad).
    pub heading: f64,
    /// The initial body momentum `(π, p₁, p₂)`; zero is at rest.
    pub momentum: [f64; 3],
}

/// Every parameter of the planar scenario.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanarScenario {
    /// The vessel's inertia, rotation first `(r, u, v)`.
    pub vessel: Inertia<f64, 3>,
    /// The gains (validated by [`build`](Self::build)).
    pub gains: SE2Gains<f64>,
    /// The reference.
    pub figure_eight: FigureEight,
    /// The initial condition.
    pub perturbation: PlanarPerturbation,
    /// The integrator.
    pub integrator: IntegratorParams,
    /// Extra model terms (all zero: an ideal fluid).
    pub model_terms: PlanarTerms<f64>,
}

impl Default for PlanarScenario {
    fn default() -> Self {
        Self::cybership2()
    }
}

impl PlanarScenario {
    /// Whether the certificate's hypotheses hold: the plant is the controller's model (no
    /// damping, current or disturbance), and the figure-eight's lever arm is bounded.
    pub fn hypotheses(&self) -> kirchhoff_dynamics::certified::Hypotheses {
        use kirchhoff_dynamics::trajectory::Curve;
        kirchhoff_dynamics::certified::Hypotheses::of(
            self.model_terms.is_zero(),
            kirchhoff_dynamics::body_frame::ErrorFrame::Spatial,
            self.figure_eight.lever_arm_bound(),
        )
    }

    /// CyberShip II along a figure-eight (the module's defaults).
    pub fn cybership2() -> Self {
        Self {
            vessel: cybership2::inertia(),
            gains: SE2Gains {
                k_rp: 20.0,
                k_rd: 10.0,
                k_xp: Matrix2::identity() * 10.0,
                k_xd: Matrix2::identity() * 20.0,
            },
            figure_eight: FigureEight {
                half_length: 2.0,
                half_width: 1.0,
                rate: 0.05,
            },
            perturbation: PlanarPerturbation {
                position: [1.0, -1.5],
                heading: 2.5,
                momentum: [0.0; 3],
            },
            integrator: IntegratorParams::rkmk4(0.01, 160.0, 10),
            model_terms: PlanarTerms::default(),
        }
    }

    /// Validates every parameter and builds the run.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the first
    /// parameter that is not finite or breaks its rule.
    pub fn build(&self) -> Result<PlanarRun, ParameterError> {
        let inertia = Inertia::new(*self.vessel.matrix())?;
        let g = &self.gains;
        let gains = SE2Gains::new(g.k_rp, g.k_rd, g.k_xp, g.k_xd)?;
        let e = &self.figure_eight;
        for (what, v) in [
            ("figure_eight.half_length", e.half_length),
            ("figure_eight.half_width", e.half_width),
            ("figure_eight.rate", e.rate),
        ] {
            finite(what, &[v])?;
        }
        let (settings, adaptive) = self.integrator.settings()?;
        let p = &self.perturbation;
        let t = &self.model_terms;
        for (what, v) in [
            ("perturbation.position", &p.position[..]),
            ("perturbation.heading", &[p.heading][..]),
            ("perturbation.momentum", &p.momentum[..]),
            ("model_terms.linear_damping", t.linear_damping.as_slice()),
            ("model_terms.quadratic_damping", &t.quadratic_damping[..]),
            ("model_terms.current", t.current.as_slice()),
            (
                "model_terms.disturbance_force",
                t.disturbance_force.as_slice(),
            ),
            (
                "model_terms.disturbance_torque",
                &[t.disturbance_torque][..],
            ),
        ] {
            finite(what, v)?;
        }
        if let Some(&neg) = t.quadratic_damping.iter().find(|x| **x < 0.0) {
            return Err(ParameterError::OutOfRange {
                what: "model_terms.quadratic_damping",
                value: neg,
                requirement: "non-negative",
            });
        }
        // the damping dissipates when its symmetric part is positive semidefinite (Fossen's D
        // need not be symmetric); the SE(3) scenario's diagonal damping is non-negative likewise
        let sym = (t.linear_damping + t.linear_damping.transpose()) * 0.5;
        let lowest = kirchhoff_dynamics::validation::symmetric_eigenvalues(&sym)
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        let scale = sym.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if lowest < -1e-12 * scale {
            return Err(ParameterError::OutOfRange {
                what: "model_terms.linear_damping",
                value: lowest,
                requirement: "a symmetric part that is positive semidefinite (the lowest \
                              eigenvalue is given): the damping must dissipate",
            });
        }
        current_needs_damping(
            t.linear_damping.iter().chain(&t.quadratic_damping),
            t.current.as_slice(),
        )?;
        let reference = CurveTrajectory::new(*e, inertia);
        let d0 = reference.desired(0.0);
        let q0 = d0.q.compose(&SE2::new(
            SO2::from_angle(p.heading),
            Vector2::from(p.position),
        ));
        Ok(PlanarRun {
            plant: PlanarVessel {
                ideal: LiePoisson::new(inertia),
                terms: (!t.is_zero()).then_some(*t),
            },
            tracker: Tracker::new(inertia, gains),
            reference,
            x0: SE2Cotangent::new(q0, Momentum::from_fn(|k| p.momentum[k])),
            settings,
            adaptive,
        })
    }
}

/// One output sample of the planar scenario.
pub type SE2Sample = Sample<SE2<f64>, 3>;

/// A validated, ready-to-run planar scenario.
#[derive(Clone, Copy, Debug)]
pub struct PlanarRun {
    /// The simulated vessel.
    pub plant: PlanarVessel<f64>,
    /// The controller (designed for the ideal model).
    pub tracker: SE2Tracker<f64>,
    /// The reference.
    pub reference: CurveTrajectory<FigureEight, 3>,
    /// The initial state.
    pub x0: SE2Cotangent<f64>,
    /// The integration settings (fixed step, and the output times of either method).
    pub settings: StepSettings,
    /// Set for the error-controlled method.
    pub adaptive: Option<AdaptiveSettings>,
}

impl PlanarRun {
    /// Simulates with the scenario's method, calling `record` at every output sample (as
    /// [`Run::simulate`](crate::scenario::Run::simulate)).
    ///
    /// # Errors
    ///
    /// [`IntegrationError`] when the run stops
    /// before its horizon (a non-finite state or reference, a divergence, the error control giving
    /// up).
    pub fn simulate<F: Flow>(
        &self,
        record: impl FnMut(&SE2Sample) -> F,
    ) -> Result<(SE2Cotangent<f64>, Option<AdaptiveStats>), IntegrationError> {
        let cl = ClosedLoop::new(&self.plant, &self.tracker, &self.reference);
        simulate_with(&cl, self.x0, &self.settings, self.adaptive.as_ref(), record)
    }

    /// Simulates and keeps every output sample.
    ///
    /// # Errors
    ///
    /// [`IntegrationError`] when the run stops
    /// before its horizon.
    pub fn samples(&self) -> Result<Vec<SE2Sample>, IntegrationError> {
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
}
