//! The scenario `bluerov2-realistic`: the paper's vehicle and helix flown the way a real
//! BlueROV2 Heavy would be — Wu's damping and a current the controller does not model, eight
//! saturating T200 thrusters with a first-order response behind the saturation-aware
//! allocation, control at 100 Hz with measurement noise, the disturbance observer and the
//! origin re-anchored at every sample ([`kirchhoff_dynamics::sampled`]). The theorem covers none of this
//! (saturation, sampling, delay, noise, re-anchoring and unmodelled damping are outside it);
//! what the run shows is measured.

use crate::scenario::{
    ControllerParams, IntegratorParams, Method, Perturbation, SE3Sample, Scenario,
};
use kirchhoff_dynamics::allocation::{Allocator, BoxLeastSquares, PseudoInverse};
use kirchhoff_dynamics::closed_loop::{Divergence, Flow, IntegrationError, Sample};
use kirchhoff_dynamics::controller::SE3Tracker;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::model::{Kirchhoff, ModelTerms};
use kirchhoff_dynamics::restoring::RestoringLaw;
use kirchhoff_dynamics::sampled::{Noise, SampledLoop, SampledSample, SampledSettings};
use kirchhoff_dynamics::tracking_error::equivariant_error;
use kirchhoff_dynamics::trajectory::{Helix, HelixTrajectory};
use kirchhoff_dynamics::validation::{ParameterError, finite, non_negative, positive};
use kirchhoff_dynamics::vehicle::bluerov2;
use kirchhoff_dynamics::vehicle::thrusters::{Thruster, Thrusters};
use kirchhoff_lie::nalgebra::Vector3;
use kirchhoff_lie::{LieGroup, SE3Cotangent, Wrench};

/// The eight thrusters: where they sit and push, their limits and response (the limits and
/// response the same for all eight).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrusterParams {
    /// Largest forward thrust (N).
    pub max_forward: f64,
    /// Largest reverse thrust (N, positive).
    pub max_reverse: f64,
    /// First-order time constant (s); `0` for none.
    pub time_constant: f64,
    /// Deadband of the command (N).
    pub deadband: f64,
    /// T1..T8, in the body frame (`x` forward, `y` starboard, `z` down); by default the
    /// Heavy's ([`bluerov2::thrusters`]). They must be able to produce every wrench direction
    /// ([`Thrusters::full_rank`]).
    #[serde(default = "heavy_layout")]
    pub layout: [ThrusterPlacement; 8],
}

/// Where a thruster sits and where its positive (forward) thrust pushes.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThrusterPlacement {
    /// Position (m).
    pub position: [f64; 3],
    /// Direction of positive thrust (normalised when the scenario is built; not zero).
    pub direction: [f64; 3],
}

/// The Heavy's placement of T1..T8 ([`bluerov2::thrusters`]).
pub fn heavy_layout() -> [ThrusterPlacement; 8] {
    bluerov2::thrusters().thrusters.map(|t| ThrusterPlacement {
        position: t.position,
        direction: t.direction,
    })
}

/// The largest thruster coordinate accepted (m): `B Bᵀ` of the allocation matrix stays finite.
const MAX_POSITION: f64 = 1e100;

/// The parameter names of the eight placements (for errors).
const POSITIONS: [&str; 8] = [
    "thrusters.layout[0].position",
    "thrusters.layout[1].position",
    "thrusters.layout[2].position",
    "thrusters.layout[3].position",
    "thrusters.layout[4].position",
    "thrusters.layout[5].position",
    "thrusters.layout[6].position",
    "thrusters.layout[7].position",
];
/// See [`POSITIONS`].
const DIRECTIONS: [&str; 8] = [
    "thrusters.layout[0].direction",
    "thrusters.layout[1].direction",
    "thrusters.layout[2].direction",
    "thrusters.layout[3].direction",
    "thrusters.layout[4].direction",
    "thrusters.layout[5].direction",
    "thrusters.layout[6].direction",
    "thrusters.layout[7].direction",
];

impl ThrusterParams {
    /// The validated thrusters: limits positive, response non-negative, positions and
    /// directions finite, directions not zero (normalised), and every wrench direction
    /// producible.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] when a thruster's
    /// position or direction is not finite, a direction is zero, or the eight cannot produce every
    /// wrench direction.
    pub fn thrusters(&self) -> Result<Thrusters<8>, ParameterError> {
        positive("thrusters.max_forward", self.max_forward)?;
        positive("thrusters.max_reverse", self.max_reverse)?;
        non_negative("thrusters.time_constant", self.time_constant)?;
        non_negative("thrusters.deadband", self.deadband)?;
        let mut thrusters = [Thruster {
            position: [0.0; 3],
            direction: [1.0, 0.0, 0.0],
            max_forward: self.max_forward,
            max_reverse: self.max_reverse,
        }; 8];
        for (k, (p, th)) in self.layout.iter().zip(&mut thrusters).enumerate() {
            finite(POSITIONS[k], &p.position)?;
            if let Some(&far) = p.position.iter().find(|x| x.abs() > MAX_POSITION) {
                return Err(ParameterError::OutOfRange {
                    what: POSITIONS[k],
                    value: far,
                    requirement: "at most 1e100 m in each coordinate (the allocation matrix \
                                  B Bᵀ must be finite in f64)",
                });
            }
            finite(DIRECTIONS[k], &p.direction)?;
            let d = Vector3::from(p.direction);
            // the scaled norm: no overflow or underflow for any finite direction
            let scale = d.amax();
            if scale == 0.0 {
                return Err(ParameterError::OutOfRange {
                    what: DIRECTIONS[k],
                    value: 0.0,
                    requirement: "not zero",
                });
            }
            th.position = p.position;
            // a direction already of unit length (to rounding) is kept as given
            th.direction = if (d.norm() - 1.0).abs() <= 4.0 * f64::EPSILON {
                p.direction
            } else {
                let d = d / scale;
                (d / d.norm()).into()
            };
        }
        let thrusters = Thrusters {
            thrusters,
            time_constant: self.time_constant,
            deadband: self.deadband,
        };
        thrusters.full_rank()?;
        Ok(thrusters)
    }
}

/// How a wrench becomes thrusts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AllocationMethod {
    /// Weighted box-constrained least squares ([`BoxLeastSquares`]).
    BoxLeastSquares,
    /// The clipped pseudo-inverse ([`PseudoInverse`]).
    PseudoInverse,
}

/// The allocation and its weights.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AllocationParams {
    /// The method.
    pub method: AllocationMethod,
    /// Weight of the torque error (box least squares).
    pub torque_weight: f64,
    /// Weight of the force error (box least squares).
    pub force_weight: f64,
}

/// How the controller samples (the plant step is `integrator.step`, which must divide the
/// control period).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SamplingParams {
    /// Control rate (Hz).
    pub rate: f64,
    /// Measurement delay in plant steps.
    pub delay: usize,
    /// Measurement noise.
    pub noise: Noise,
    /// Seed of the noise.
    pub seed: u64,
    /// Re-anchor the origin at the desired position at every sample.
    pub reanchor: bool,
    /// Bandwidth of the disturbance observer (1/s); `0` turns it off.
    pub observer_gain: f64,
}

/// Every parameter of `bluerov2-realistic`: those of the paper's scenario (the same names and
/// schema) and the thrusters, allocation, sampling and the controller's options. A file gives
/// only what it changes; the rest is [`bluerov2`](Self::bluerov2)'s.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RealisticScenario {
    /// The vehicle's inertia.
    pub vehicle: Inertia<f64, 6>,
    /// The plant's inertia when it is not the controller's (`vehicle`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plant_vehicle: Option<Inertia<f64, 6>>,
    /// The controller's gains.
    pub gains: SE3Gains<f64>,
    /// The helix.
    pub helix: Helix,
    /// The initial perturbation.
    pub perturbation: Perturbation,
    /// The plant's step (`rkmk4` only), the horizon, and every how many control samples a row
    /// is written.
    pub integrator: IntegratorParams,
    /// Damping, current, disturbances (unknown to the controller).
    pub model_terms: ModelTerms<f64>,
    /// The thrusters.
    pub thrusters: ThrusterParams,
    /// The allocation.
    pub allocation: AllocationParams,
    /// The sampling.
    pub sampling: SamplingParams,
    /// The law and its treatment of weight and buoyancy (by default the paper's error,
    /// compensating the plant's restoring wrench).
    pub controller: ControllerParams,
}

impl Default for RealisticScenario {
    fn default() -> Self {
        Self::bluerov2()
    }
}

/// Either allocator.
#[derive(Clone, Copy, Debug)]
// one value per run, copied into nothing: a box would save 500 bytes and cost an indirection
#[allow(clippy::large_enum_variant)]
pub enum AnyAllocator {
    /// Box least squares.
    BoxLeastSquares(BoxLeastSquares<8>),
    /// Clipped pseudo-inverse.
    PseudoInverse(PseudoInverse<8>),
}

impl Allocator<8> for AnyAllocator {
    fn allocate(&self, w: &Wrench<f64, 6>) -> kirchhoff_dynamics::allocation::Allocation<8> {
        match self {
            Self::BoxLeastSquares(a) => a.allocate(w),
            Self::PseudoInverse(a) => a.allocate(w),
        }
    }
}

/// A validated, ready-to-run realistic scenario.
#[derive(Clone, Copy, Debug)]
pub struct RealisticRun {
    /// The vehicle with its damping and current.
    pub plant: Kirchhoff<f64>,
    /// The tracker (designed for the ideal model).
    pub tracker: SE3Tracker<f64>,
    /// The reference.
    pub helix: HelixTrajectory,
    /// The initial state.
    pub x0: SE3Cotangent<f64>,
    /// The thrusters.
    pub thrusters: Thrusters<8>,
    /// The allocation.
    pub allocator: AnyAllocator,
    /// The sampling.
    pub settings: SampledSettings,
    /// Control samples in the run.
    pub samples: usize,
    /// Every how many control samples a row is recorded.
    pub output_every: usize,
    /// When the run counts as diverged (`L_E` about the controller's origin, at the recorded
    /// samples).
    pub divergence: Divergence,
}

/// One recorded sample: the paper's columns (the wrench is what the thrusters give) and the
/// actuators'.
#[derive(Clone, Copy, Debug)]
pub struct RealisticSample {
    /// Time, state, desired state, the applied wrench, `L_E` (about the controller's origin)
    /// and the dissipation.
    pub base: SE3Sample,
    /// What the control sample did: commanded wrench, allocation, thrusts, estimate.
    pub control: SampledSample,
    /// Control samples so far (recorded or not) at which the allocation hit a bound, and all
    /// control samples so far.
    pub saturation: (usize, usize),
}

impl RealisticScenario {
    /// The default: the paper's vehicle, helix and perturbation (a rotation vector of norm
    /// 4.8 rad, which is 1.5 rad about the opposite axis); Wu's
    /// damping and a current of (0.1, 0.05, 0) m/s; T200s at 16 V with a 50 ms response; box
    /// least squares, attitude first; 100 Hz with a 2.5 ms plant step, noise of 1 mrad, 2 mm
    /// and 0.01 kg m/s; the observer at 10 /s; re-anchoring; 60 s, a row every 10 samples
    /// (10 Hz).
    ///
    /// The gains are `K^R_p = 20 I`, `K^R_d = 4 I` (the paper's `K^x_p = 20 I`, `K^x_d = 40 I`):
    /// the paper's `K^R_p = 400 I` offsets the lever arm of a fixed origin, which re-anchoring
    /// removes; with it the attitude loop (about 38 rad/s) is faster than the thrusters' 50 ms
    /// response, and the run oscillates at the thrusters' limits (`docs/studies.md` measures
    /// it).
    pub fn bluerov2() -> Self {
        let paper = Scenario::paper();
        let k = |v: f64| kirchhoff_lie::nalgebra::Matrix3::identity() * v;
        let gains = SE3Gains {
            k_rp: k(20.0),
            k_rd: k(4.0),
            ..paper.gains
        };
        let mut terms = bluerov2::damping();
        terms.current = Vector3::new(0.1, 0.05, 0.0);
        terms.restoring = bluerov2::restoring();
        Self {
            vehicle: paper.vehicle,
            plant_vehicle: None,
            gains,
            helix: paper.helix,
            perturbation: paper.perturbation,
            integrator: IntegratorParams::rkmk4(2.5e-3, 60.0, 10),
            model_terms: terms,
            thrusters: ThrusterParams {
                max_forward: bluerov2::T200_FORWARD_16V,
                max_reverse: bluerov2::T200_REVERSE_16V,
                time_constant: 0.05,
                deadband: 0.0,
                layout: heavy_layout(),
            },
            allocation: AllocationParams {
                method: AllocationMethod::BoxLeastSquares,
                torque_weight: 100.0,
                force_weight: 1.0,
            },
            sampling: SamplingParams {
                rate: 100.0,
                delay: 0,
                noise: Noise {
                    attitude: 1e-3,
                    position: 2e-3,
                    momentum: 1e-2,
                },
                seed: 1,
                reanchor: true,
                observer_gain: 10.0,
            },
            controller: ControllerParams {
                restoring: RestoringLaw::Compensate,
                ..ControllerParams::default()
            },
        }
    }

    /// The paper's part of the scenario.
    pub fn base(&self) -> Scenario {
        Scenario {
            vehicle: self.vehicle,
            plant_vehicle: self.plant_vehicle,
            gains: self.gains,
            helix: self.helix,
            perturbation: self.perturbation,
            integrator: self.integrator,
            model_terms: self.model_terms,
            controller: self.controller,
        }
    }

    /// Validates every parameter and builds the run.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the first
    /// parameter that is not finite or breaks its rule (including a control period that is not a
    /// whole number of plant steps).
    pub fn build(&self) -> Result<RealisticRun, ParameterError> {
        let run = self.base().build()?;
        let i = &self.integrator;
        if i.method != Method::Rkmk4 {
            // the only other method is rkmk45
            return Err(ParameterError::Inconsistent {
                what: "integrator.method",
                reason: "rkmk45 does not apply to the realistic vehicle, whose plant is integrated \
                         in fixed steps between control samples: use rkmk4 (the default)",
            });
        }
        let s = &self.sampling;
        let period = 1.0 / positive("sampling.rate", s.rate)?;
        let ratio = period / i.step;
        let substeps = libm::round(ratio);
        if !(substeps >= 1.0 && (ratio - substeps).abs() <= 1e-9 * ratio) {
            return Err(ParameterError::OutOfRange {
                what: "integrator.step",
                value: i.step,
                requirement: "a whole fraction of the control period 1/sampling.rate",
            });
        }
        // a whole number of control periods: the run ends exactly at the horizon
        let periods = i.horizon * s.rate;
        let samples = libm::round(periods);
        if !(samples >= 1.0 && (periods - samples).abs() <= 1e-9 * periods) {
            return Err(ParameterError::OutOfRange {
                what: "integrator.horizon",
                value: i.horizon,
                requirement: "a whole number (at least one) of control periods 1/sampling.rate",
            });
        }
        let thrusters = self.thrusters.thrusters()?;
        let a = &self.allocation;
        // the weights are checked whichever method flies, so that every manifest replays
        positive("allocation.torque_weight", a.torque_weight)?;
        positive("allocation.force_weight", a.force_weight)?;
        let allocator = match a.method {
            AllocationMethod::BoxLeastSquares => AnyAllocator::BoxLeastSquares(
                BoxLeastSquares::new(thrusters, a.torque_weight, a.force_weight),
            ),
            AllocationMethod::PseudoInverse => {
                AnyAllocator::PseudoInverse(PseudoInverse::new(thrusters)?)
            }
        };
        let settings = SampledSettings {
            rate: s.rate,
            substeps: substeps as usize,
            delay: s.delay,
            noise: s.noise,
            seed: s.seed,
            reanchor: s.reanchor,
            observer_gain: s.observer_gain,
            frame: self.controller.frame,
            restoring: self.controller.feedback(&self.model_terms)?,
        };
        settings.check()?;
        Ok(RealisticRun {
            plant: run.plant,
            tracker: run.tracker,
            helix: run.helix,
            x0: run.x0,
            thrusters,
            allocator,
            settings,
            samples: samples as usize,
            output_every: i.output_every.max(1),
            divergence: Divergence::new(i.divergence_growth, i.divergence_floor)?,
        })
    }
}

impl RealisticRun {
    /// The number of rows a run records.
    pub fn expected_samples(&self) -> usize {
        self.samples / self.output_every + 1
    }

    /// Simulates, calling `record` at every `output_every`-th control sample (and the last).
    /// Fails as the ideal model's drivers do: when a recorded sample is not finite (before it
    /// is recorded), when its `L_E` passes the [`Divergence`] bound (after), or when `record`
    /// breaks.
    ///
    /// # Errors
    ///
    /// [`IntegrationError`] when the run stops
    /// before its horizon (a non-finite state, reference or thrust, or a divergence).
    pub fn simulate<F: Flow>(
        &self,
        mut record: impl FnMut(&RealisticSample) -> F,
    ) -> Result<SE3Cotangent<f64>, IntegrationError> {
        let l = SampledLoop {
            plant: &self.plant,
            tracker: &self.tracker,
            trajectory: &self.helix,
            thrusters: &self.thrusters,
            allocator: &self.allocator,
            settings: self.settings,
        };
        let inertia = self.tracker.inertia;
        let mut k = 0usize;
        let mut saturated = 0usize;
        let mut bound = f64::INFINITY;
        let mut stopped = None;
        let out = l.simulate(&self.x0, self.samples, |c| {
            let write = k.is_multiple_of(self.output_every) || k == self.samples;
            k += 1;
            saturated += usize::from(c.allocation.saturated);
            if !write {
                return false;
            }
            // L_E and the dissipation about the origin the controller uses
            let (x, d) = if self.settings.reanchor {
                let mut x = c.x;
                let mut d = c.desired;
                x.q.translation -= c.desired.q.translation;
                d.q.translation = Vector3::zeros();
                (x, d)
            } else {
                (c.x, c.desired)
            };
            let e = equivariant_error(&x, &d, &inertia);
            let base = Sample {
                t: c.t,
                x: c.x,
                desired: c.desired,
                wrench: c.applied,
                lyapunov: self.tracker.lyapunov(&e),
                dissipation: self.tracker.dissipation(&e),
            };
            // the drivers' check of the recorded sample, and the actuators' values
            if let Err(e) = kirchhoff_dynamics::closed_loop::finite_sample(&base, c.t) {
                stopped = Some(e);
                return true;
            }
            let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
            if !(finite(c.commanded.0.as_slice()) && finite(&c.thrusts)) {
                stopped = Some(IntegrationError::NonFinite { t: c.t });
                return true;
            }
            if k == 1 {
                bound = self.divergence.bound(base.lyapunov);
            }
            let stop = record(&RealisticSample {
                base,
                control: *c,
                saturation: (saturated, k),
            })
            .stops();
            if base.lyapunov > bound {
                stopped = Some(IntegrationError::Diverged {
                    t: c.t,
                    lyapunov: base.lyapunov,
                    bound,
                });
                return true;
            }
            stop
        });
        match (out, stopped) {
            (Err(IntegrationError::Stopped { .. }), Some(why)) => Err(why),
            (out, _) => out,
        }
    }
}

/// What a realistic run costs and how well it tracks: the measures of the restoring study
/// (`cargo run --release -p kirchhoff-sim --example restoring_study`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cost {
    /// The largest `|T_i|` over the run (N).
    pub peak_thrust: f64,
    /// `√(mean over time and thrusters of T_i²)` at the recorded samples (N).
    pub rms_thrust: f64,
    /// The RMS position error over the second half of the run (m).
    pub rms_position_error: f64,
    /// The largest attitude error over the second half of the run (rad).
    pub max_attitude_error: f64,
}

impl RealisticRun {
    /// Flies the run and measures its [`Cost`]; fails as [`simulate`](Self::simulate) does.
    ///
    /// # Errors
    ///
    /// [`IntegrationError`] when the run stops
    /// before its horizon.
    pub fn cost(&self) -> Result<Cost, IntegrationError> {
        let half = self.samples as f64 / self.settings.rate / 2.0;
        let (mut peak, mut sum_sq, mut rows) = (0.0f64, 0.0, 0usize);
        let (mut pos_sq, mut late, mut att) = (0.0, 0usize, 0.0f64);
        self.simulate(|s| {
            for t in s.control.thrusts {
                peak = peak.max(t.abs());
                sum_sq += t * t;
            }
            rows += 1;
            if s.base.t >= half {
                let d = &s.base.desired.q;
                pos_sq += (s.base.x.q.translation - d.translation).norm_squared();
                let e = d.rotation.inverse().compose(&s.base.x.q.rotation);
                att = att.max(e.log().0.norm());
                late += 1;
            }
        })?;
        Ok(Cost {
            peak_thrust: peak,
            rms_thrust: (sum_sq / (8 * rows.max(1)) as f64).sqrt(),
            rms_position_error: (pos_sq / late.max(1) as f64).sqrt(),
            max_attitude_error: att,
        })
    }
}
