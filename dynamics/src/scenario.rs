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
//! The initial wrench exceeds the thrusters' limits (the perturbation is a 4.8 rad rotation);
//! the summary reports it.

use crate::controller::{SE3Tracker, Tracker};
use crate::gains::SE3Gains;
use crate::inertia::Inertia;
use crate::model::{Kirchhoff, LiePoisson, ModelTerms};
use crate::sim::{
    AdaptiveSettings, AdaptiveStats, ClosedLoop, Divergence, Flow, IntegrationError, Sample,
    StepSettings, simulate, simulate_adaptive,
};
use crate::trajectory::{Helix, Trajectory};
use crate::validation::{ParameterError, finite};
use crate::vehicle;
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6, Vector3};
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, SO3, Twist};

type M3 = [[f64; 3]; 3];

fn mat(a: &M3) -> Matrix3<f64> {
    Matrix3::from_fn(|r, c| a[r][c])
}
fn diag(a: f64, b: f64, c: f64) -> M3 {
    [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]]
}

/// The vehicle's inertia blocks, row-major.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct VehicleParams {
    /// `J` (kg m²).
    pub j: M3,
    /// `D` (kg m).
    pub d: M3,
    /// `M` (kg).
    pub m: M3,
}

/// The controller gains, row-major.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct GainParams {
    /// `K^R_p`.
    pub k_rp: M3,
    /// `K^R_d`.
    pub k_rd: M3,
    /// `K^x_p`.
    pub k_xp: M3,
    /// `K^x_d`.
    pub k_xd: M3,
}

/// The helix.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct HelixParams {
    /// Radius (m).
    pub radius: f64,
    /// Angular rate (rad/s).
    pub rate: f64,
    /// Rate of `x_d3` (m/s; z is down).
    pub climb_rate: f64,
    /// Heading offset (rad); π/2 points surge along the tangent.
    pub heading_offset: f64,
}

/// The initial perturbation from the desired state at `t = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct Perturbation {
    /// Added to `x_d(0)` (m).
    pub position: [f64; 3],
    /// `R₀ = R_d(0) exp(rotation^×)` (rad).
    pub rotation: [f64; 3],
    /// The initial body momentum `(π, p)`; zero is at rest.
    pub momentum: [f64; 6],
}

/// Integration settings.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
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

/// Integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "lowercase")
)]
pub enum Method {
    /// RKMK4, fixed step (`dexp⁻¹` truncated to the terms that keep order 4).
    Rkmk4,
    /// RKMK with the Dormand–Prince 5(4) pair, error-controlled
    /// ([`simulate_adaptive`]).
    Rkmk45,
}

/// Extra model terms (all zero: the paper's ideal fluid).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct ModelTermParams {
    /// Linear damping, rotation first.
    pub linear_damping: [f64; 6],
    /// Quadratic damping, rotation first.
    pub quadratic_damping: [f64; 6],
    /// Inertial current (m/s).
    pub current: [f64; 3],
    /// Inertial disturbance force (N).
    pub disturbance_force: [f64; 3],
    /// Inertial disturbance torque (N m).
    pub disturbance_torque: [f64; 3],
}

/// Every parameter of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct Scenario {
    /// The vehicle.
    pub vehicle: VehicleParams,
    /// The gains.
    pub gains: GainParams,
    /// The reference helix.
    pub helix: HelixParams,
    /// The initial condition.
    pub perturbation: Perturbation,
    /// The integrator.
    pub integrator: IntegratorParams,
    /// Extra model terms.
    pub model_terms: ModelTermParams,
}

impl Default for Scenario {
    fn default() -> Self {
        Self::paper()
    }
}

impl Scenario {
    /// The paper's study with this project's choices for what the paper leaves open.
    pub fn paper() -> Self {
        let d = vehicle::D_VECTOR[2];
        Self {
            vehicle: VehicleParams {
                j: diag(vehicle::J, vehicle::J, vehicle::J),
                d: [[0.0, -d, 0.0], [d, 0.0, 0.0], [0.0, 0.0, 0.0]],
                m: diag(vehicle::M[0], vehicle::M[1], vehicle::M[2]),
            },
            gains: GainParams {
                k_rp: diag(400.0, 400.0, 400.0),
                k_rd: diag(20.0, 20.0, 20.0),
                k_xp: diag(20.0, 20.0, 20.0),
                k_xd: diag(40.0, 40.0, 40.0),
            },
            helix: HelixParams {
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
            integrator: IntegratorParams {
                method: Method::Rkmk4,
                step: 1e-3,
                horizon: 30.0,
                output_every: 10,
                rtol: 1e-7,
                atol: 1e-9,
                divergence_growth: 1e3,
                divergence_floor: 1.0,
            },
            model_terms: ModelTermParams {
                linear_damping: [0.0; 6],
                quadratic_damping: [0.0; 6],
                current: [0.0; 3],
                disturbance_force: [0.0; 3],
                disturbance_torque: [0.0; 3],
            },
        }
    }

    /// Validates every parameter and builds the run.
    pub fn build(&self) -> Result<Run, ParameterError> {
        let v = &self.vehicle;
        let inertia = Inertia::from_blocks(mat(&v.j), mat(&v.d), mat(&v.m))?;
        let g = &self.gains;
        let gains = SE3Gains::new(mat(&g.k_rp), mat(&g.k_rd), mat(&g.k_xp), mat(&g.k_xd))?;
        let h = &self.helix;
        for (what, value) in [
            ("helix.radius", h.radius),
            ("helix.rate", h.rate),
            ("helix.climb_rate", h.climb_rate),
            ("helix.heading_offset", h.heading_offset),
        ] {
            finite(what, &[value])?;
        }
        let i = &self.integrator;
        let mut settings = StepSettings::new(i.step, i.horizon, i.output_every)?;
        let divergence = Divergence::new(i.divergence_growth, i.divergence_floor)?;
        settings.divergence = divergence;
        let adaptive =
            AdaptiveSettings::new(i.rtol, i.atol, i.horizon, i.step * i.output_every as f64)
                .and_then(|a| a.with_steps(i.step, (1e-12 * i.horizon).min(i.step)))
                .map(|mut a| {
                    a.divergence = divergence;
                    a
                });
        let adaptive = match i.method {
            // the tolerances are validated whatever the method, so that every manifest replays
            Method::Rkmk4 => {
                AdaptiveSettings::new(i.rtol, i.atol, 1.0, 1.0)?;
                None
            }
            Method::Rkmk45 => Some(adaptive?),
        };
        let p = &self.perturbation;
        let t = &self.model_terms;
        for (what, v) in [
            ("perturbation.position", &p.position[..]),
            ("perturbation.rotation", &p.rotation[..]),
            ("perturbation.momentum", &p.momentum[..]),
            ("model_terms.linear_damping", &t.linear_damping[..]),
            ("model_terms.quadratic_damping", &t.quadratic_damping[..]),
            ("model_terms.current", &t.current[..]),
            ("model_terms.disturbance_force", &t.disturbance_force[..]),
            ("model_terms.disturbance_torque", &t.disturbance_torque[..]),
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
        let damped = t
            .linear_damping
            .iter()
            .chain(&t.quadratic_damping)
            .any(|c| *c != 0.0);
        if !damped && t.current.iter().any(|c| *c != 0.0) {
            return Err(ParameterError::Inconsistent {
                what: "model_terms.current",
                reason: "a current acts on the vehicle only through the damping (in an ideal \
                         fluid a uniform current exerts no force); set linear_damping or \
                         quadratic_damping as well (for example --wu-damping)",
            });
        }
        let helix = Helix::new(h.radius, h.rate, h.climb_rate, h.heading_offset, &inertia);
        let d0 = helix.desired(0.0);
        let q0 = SE3::new(
            d0.q.rotation
                .compose(&SO3::exp(&Twist(Vector3::from(p.rotation)))),
            d0.q.translation + Vector3::from(p.position),
        );
        let x0 = SE3Cotangent::new(q0, Momentum::from_fn(|k| p.momentum[k]));
        let terms = ModelTerms {
            linear_damping: t.linear_damping,
            quadratic_damping: t.quadratic_damping,
            current: Vector3::from(t.current),
            disturbance_force: Vector3::from(t.disturbance_force),
            disturbance_torque: Vector3::from(t.disturbance_torque),
        };
        Ok(Run {
            plant: Kirchhoff {
                ideal: LiePoisson::new(inertia),
                terms: (!terms.is_zero()).then_some(terms),
            },
            tracker: Tracker { inertia, gains },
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
    /// The controller (designed for the ideal model).
    pub tracker: SE3Tracker<f64>,
    /// The reference.
    pub helix: Helix,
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
    pub fn simulate<F: Flow>(
        &self,
        record: impl FnMut(&SE3Sample) -> F,
    ) -> Result<(SE3Cotangent<f64>, Option<AdaptiveStats>), IntegrationError> {
        match &self.adaptive {
            None => Ok((
                simulate(&self.closed_loop(), self.x0, &self.settings, record)?,
                None,
            )),
            Some(a) => self
                .simulate_adaptive(a, record)
                .map(|(x, st)| (x, Some(st))),
        }
    }

    /// Simulates with the error-controlled RKMK 5(4) and the given settings, whatever the
    /// scenario's method, calling `record` at every output sample.
    pub fn simulate_adaptive<F: Flow>(
        &self,
        adaptive: &AdaptiveSettings,
        record: impl FnMut(&SE3Sample) -> F,
    ) -> Result<(SE3Cotangent<f64>, AdaptiveStats), IntegrationError> {
        simulate_adaptive(&self.closed_loop(), self.x0, adaptive, record)
    }

    fn closed_loop(&self) -> ClosedLoop<'_, Kirchhoff<f64>, SE3Gains<f64>, Helix, SE3<f64>, 6> {
        ClosedLoop {
            plant: &self.plant,
            tracker: &self.tracker,
            trajectory: &self.helix,
        }
    }

    /// Simulates and keeps every output sample.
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
default_from_paper!(VehicleParams => vehicle, GainParams => gains, HelixParams => helix, Perturbation => perturbation, IntegratorParams => integrator, ModelTermParams => model_terms);
