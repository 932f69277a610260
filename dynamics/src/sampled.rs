//! Sampled-data control of a thruster-driven vehicle: what a real controller does.
//!
//! At each control sample `t_k = k T` the controller measures the state (optionally delayed by
//! whole plant steps and with seeded Gaussian noise), computes the tracking law, subtracts a
//! disturbance estimate, allocates the wrench to thrusts within their bounds, and holds those
//! thrust commands until the next sample (zero-order hold). Between samples the plant — the
//! Kirchhoff equations with the model's damping, current and disturbances — is integrated by
//! RKMK4 in `substeps` steps, the thrusters following their commands through their response
//! ([`Thrusters::respond`]); the plant receives the wrench the thrusters give.
//!
//! The law is the paper's tracker or the body-frame one ([`ErrorFrame`]), plus the controller's
//! term for weight and buoyancy ([`RestoringFeedback`]). Two further extensions of the paper's
//! controller, both optional (`docs/math.md`, section 10, with
//! their stability arguments and limits):
//!
//! * **Re-anchoring** (`reanchor`): at each sample both poses are translated by `-x_d(t_k)`,
//!   `Q ↦ T Q`, `Q_d ↦ T Q_d`, `T = (I, -x_d(t_k))`, before the law is evaluated. The
//!   right-invariant position error `x_E = x - R_E x_d` becomes `x - x_d`: no lever arm, so the
//!   closed loop no longer stiffens with the distance from the inertial origin. Between samples
//!   the law is the paper's for a fixed origin; across samples `L_E` is re-evaluated about a new
//!   origin, which the theorem does not cover.
//! * **Disturbance rejection** (`observer_gain = λ > 0`): a momentum observer estimates the
//!   wrench the model of the controller misses (damping, current, disturbances),
//!   `d̂ = λ (P - P̂)`, `P̂̇ = ad*_{U} P + W + d̂` (plus the model's restoring wrench when the
//!   controller compensates it), so that `d̂̇ = λ (d - d̂)`; the controller applies `W_law - d̂`. The observer is driven by the wrench the allocation achieves, not the
//!   one asked for, so saturation does not wind it up.

use crate::allocation::{Allocation, Allocator};
use crate::body_frame::ErrorFrame;
use crate::closed_loop::{Flow, IntegrationError};
use crate::controller::Controller;
use crate::controller::SE3Tracker;
use crate::integrator::{PhaseFlow, rkmk4_step};
use crate::model::{Kirchhoff, Plant};
use crate::restoring::{RestoringFeedback, RestoringLaw, SE3Controller};
use crate::tracking_error::Desired;
use crate::trajectory::Trajectory;
use crate::validation::{ParameterError, non_negative, positive};
use crate::vehicle::thrusters::{Thrusters, wrench_of};
use kirchhoff_lie::nalgebra::Vector3;
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, SO3, Twist, Wrench};

/// The largest measurement delay, in plant steps.
pub const MAX_DELAY: usize = 64;

/// Standard deviations of the measurement noise (zero for none).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields, default)
)]
pub struct Noise {
    /// Attitude (rad, per axis, body frame).
    pub attitude: f64,
    /// Position (m, per axis).
    pub position: f64,
    /// Momentum (kg m/s and kg m²/s, per component).
    pub momentum: f64,
}

/// How the controller samples, measures and compensates.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct SampledSettings {
    /// Control rate (Hz).
    pub rate: f64,
    /// Plant integration steps per control period.
    pub substeps: usize,
    /// Measurement delay, in plant steps (at most [`MAX_DELAY`]).
    pub delay: usize,
    /// Measurement noise.
    pub noise: Noise,
    /// Seed of the noise.
    pub seed: u64,
    /// Re-anchor the origin at the desired position at every sample.
    pub reanchor: bool,
    /// Bandwidth `λ` of the disturbance observer (1/s); `0` turns it off.
    pub observer_gain: f64,
    /// The error the law measures: the paper's (`Spatial`) or the body-frame one (`Body`,
    /// [`BodyFrameTracker`](crate::body_frame::BodyFrameTracker), no lever arm) with the same gains.
    #[cfg_attr(feature = "serde", serde(default))]
    pub frame: ErrorFrame,
    /// What the controller does about weight and buoyancy, and the model of them it uses.
    #[cfg_attr(feature = "serde", serde(default))]
    pub restoring: RestoringFeedback<f64>,
}

impl SampledSettings {
    /// The control period `T` (s).
    pub fn period(&self) -> f64 {
        1.0 / self.rate
    }
    /// Checks the settings: a positive finite rate, at least one substep, a delay of at most
    /// [`MAX_DELAY`], finite non-negative noise and gain, and `λ T < 1` (the observer's
    /// discretisation is stable).
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the field when a
    /// rate, noise, gain or delay is not finite or out of its range.
    pub fn check(&self) -> Result<(), ParameterError> {
        positive("sampling.rate", self.rate)?;
        if self.substeps == 0 {
            return Err(ParameterError::OutOfRange {
                what: "substeps",
                value: 0.0,
                requirement: "at least one plant step per control period",
            });
        }
        if self.delay > MAX_DELAY {
            return Err(ParameterError::OutOfRange {
                what: "sampling.delay",
                value: self.delay as f64,
                requirement: "at most MAX_DELAY = 64 plant steps",
            });
        }
        let n = &self.noise;
        non_negative("sampling.noise.attitude", n.attitude)?;
        non_negative("sampling.noise.position", n.position)?;
        non_negative("sampling.noise.momentum", n.momentum)?;
        non_negative("sampling.observer_gain", self.observer_gain)?;
        RestoringFeedback::new(self.restoring.law, self.restoring.model)?;
        if self.observer_gain * self.period() >= 1.0 {
            return Err(ParameterError::OutOfRange {
                what: "sampling.observer_gain",
                value: self.observer_gain,
                requirement: "below sampling.rate (the gain times the control period below 1)",
            });
        }
        Ok(())
    }
}

/// What one control sample did.
#[derive(Clone, Copy, Debug)]
pub struct SampledSample {
    /// Time (s).
    pub t: f64,
    /// The true state.
    pub x: SE3Cotangent<f64>,
    /// The desired state.
    pub desired: Desired<SE3<f64>, 6>,
    /// The wrench the controller asked for (law minus the disturbance estimate).
    pub commanded: Wrench<f64, 6>,
    /// The allocation: thrust commands held until the next sample and their wrench.
    pub allocation: Allocation<8>,
    /// The thrusts the thrusters give at `t` (they lag their commands).
    pub thrusts: [f64; 8],
    /// The wrench those thrusts give (what the plant receives now).
    pub applied: Wrench<f64, 6>,
    /// The disturbance estimate `d̂`.
    pub estimate: Wrench<f64, 6>,
}

/// The sampled closed loop: plant, controller, reference, thrusters, allocation, settings.
pub struct SampledLoop<'a, A, T> {
    /// The vehicle (with its damping, current and disturbances).
    pub plant: &'a Kirchhoff<f64>,
    /// The tracker (designed for the ideal model).
    pub tracker: &'a SE3Tracker<f64>,
    /// The reference.
    pub trajectory: &'a T,
    /// The thrusters.
    pub thrusters: &'a Thrusters<8>,
    /// The allocation.
    pub allocator: &'a A,
    /// The sampling.
    pub settings: SampledSettings,
}

/// SplitMix64 and Box–Muller: reproducible Gaussian noise from a seed, no dependency.
struct Gaussian(u64);

impl Gaussian {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        // in (0, 1]
        ((z >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        libm::sqrt(-2.0 * libm::log(u)) * libm::cos(core::f64::consts::TAU * v)
    }
    fn vector(&mut self, sigma: f64) -> Vector3<f64> {
        if sigma == 0.0 {
            return Vector3::zeros();
        }
        Vector3::new(self.normal(), self.normal(), self.normal()) * sigma
    }
}

/// The plant under a wrench held constant over a step (zero-order hold): the vector field a
/// sampled controller's plant is integrated along between two control samples.
pub struct Held<'a> {
    /// The plant.
    pub plant: &'a Kirchhoff<f64>,
    /// The wrench held.
    pub w: Wrench<f64, 6>,
}

impl PhaseFlow<SE3<f64>, 6> for Held<'_> {
    fn rates(&self, _: f64, x: &SE3Cotangent<f64>) -> (Twist<f64, 6>, Momentum<f64, 6>) {
        self.plant.rates(x, &self.w)
    }
}

/// Both poses translated by `-c`.
fn anchored(
    x: &SE3Cotangent<f64>,
    d: &Desired<SE3<f64>, 6>,
    c: &Vector3<f64>,
) -> (SE3Cotangent<f64>, Desired<SE3<f64>, 6>) {
    let mut x = *x;
    let mut d = *d;
    x.q.translation -= c;
    d.q.translation -= c;
    (x, d)
}

impl<A: Allocator<8>, T: Trajectory<SE3<f64>, 6>> SampledLoop<'_, A, T> {
    /// Runs from `x0` for `samples` control periods, calling `record` at every sample (before
    /// the hold); returns the final state. Fails with the time when the state stops being
    /// finite or `record` breaks.
    ///
    /// # Errors
    ///
    /// [`IntegrationError`] when the run stops
    /// before its horizon: a non-finite state, reference or thrust, or a divergence.
    pub fn simulate<F: Flow>(
        &self,
        x0: &SE3Cotangent<f64>,
        samples: usize,
        mut record: impl FnMut(&SampledSample) -> F,
    ) -> Result<SE3Cotangent<f64>, IntegrationError> {
        let s = &self.settings;
        let period = s.period();
        let h = period / s.substeps as f64;
        let mut rng = Gaussian(s.seed);
        // the last MAX_DELAY + 1 plant states, newest at `head`
        let mut past = [*x0; MAX_DELAY + 1];
        let mut head = 0usize;
        let mut x = *x0;
        let mut thrusts = [0.0; 8];
        let mut p_hat = x0.p;
        // the observer predicts with the controller's model, not the plant's (unknown to it)
        let inertia = &self.tracker.inertia;
        let controller = SE3Controller::new(s.frame, self.tracker, s.restoring);
        // built once: the thrusts are applied at every plant step
        let matrix = self.thrusters.allocation_matrix();
        for k in 0..=samples {
            // the last sample exactly at samples / rate, the horizon
            let t = if k == samples {
                samples as f64 / s.rate
            } else {
                k as f64 * period
            };
            // the measurement: delayed, noisy
            let delayed = past[(head + MAX_DELAY + 1 - s.delay) % (MAX_DELAY + 1)];
            let mut m = delayed;
            m.q.rotation =
                m.q.rotation
                    .compose(&SO3::exp(&Twist(rng.vector(s.noise.attitude))));
            m.q.translation += rng.vector(s.noise.position);
            let (a, b) = (rng.vector(s.noise.momentum), rng.vector(s.noise.momentum));
            m.p += Momentum::join(a, b);
            let desired = self.trajectory.desired(t);
            let (xm, dm) = if s.reanchor {
                anchored(&m, &desired, &desired.q.translation)
            } else {
                (m, desired)
            };
            let law = controller.wrench(&xm, &dm);
            let estimate = if s.observer_gain > 0.0 {
                (m.p - p_hat) * s.observer_gain
            } else {
                Momentum::zero()
            };
            let commanded = law - estimate;
            let allocation = self.allocator.allocate(&commanded);
            let applied = wrench_of(&matrix, &thrusts);
            let flow = record(&SampledSample {
                t,
                x,
                desired,
                commanded,
                allocation,
                thrusts,
                applied,
                estimate,
            });
            if flow.stops() {
                return Err(IntegrationError::Stopped { t });
            }
            if k == samples {
                break;
            }
            // the observer's prediction over the period, driven by the achieved wrench
            if s.observer_gain > 0.0 {
                let u = inertia.velocity(&m.p);
                let mut pdot = SE3::<f64>::coad(&u, &m.p) + allocation.wrench + estimate;
                // a controller that models weight and buoyancy predicts with them, so that the
                // observer estimates only what its model misses (not the restoring wrench twice)
                if s.restoring.law != RestoringLaw::Ignore {
                    pdot += s.restoring.model.wrench(&m.q);
                }
                p_hat += pdot * period;
            }
            // the plant over the period, the thrusters following their held commands
            for j in 0..s.substeps {
                thrusts = self.thrusters.respond(&thrusts, &allocation.thrusts, h);
                let flow = Held {
                    plant: self.plant,
                    w: wrench_of(&matrix, &thrusts),
                };
                x = rkmk4_step(&flow, t + j as f64 * h, &x, h);
                if !x.p.0.iter().all(|v| v.is_finite()) {
                    return Err(IntegrationError::NonFinite {
                        t: t + (j + 1) as f64 * h,
                    });
                }
                head = (head + 1) % (MAX_DELAY + 1);
                past[head] = x;
            }
        }
        Ok(x)
    }
}
