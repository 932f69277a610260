//! The closed loop and the simulation drivers: fixed-step RKMK4 ([`simulate`]) and
//! error-controlled RKMK 5(4) ([`simulate_adaptive`]).

use crate::controller::{Tracker, TrackingGains};
use crate::error::Desired;
use crate::integrator::{PhaseFlow, Renormalize, rkmk4_step, rkmk45_step};
use crate::model::Plant;
use crate::trajectory::Trajectory;
use crate::validation::ParameterError;
use kirchhoff_lie::{Cotangent, LieGroup, Momentum, Real, Scalar, Twist, Wrench};

/// Plant + tracker + desired trajectory: the closed-loop vector field.
pub struct ClosedLoop<'a, P, K, T, S: Scalar, const N: usize> {
    /// The simulated system (may contain terms the controller does not model).
    pub plant: &'a P,
    /// The controller.
    pub tracker: &'a Tracker<S, N, K>,
    /// The reference.
    pub trajectory: &'a T,
}

impl<G, P, K, T, const N: usize, const M: usize> PhaseFlow<G, N, M>
    for ClosedLoop<'_, P, K, T, G::Scalar, N>
where
    G: LieGroup<N>,
    P: Plant<G, N, M>,
    K: TrackingGains<G, N>,
    T: Trajectory<G, N>,
{
    #[inline]
    fn rates(
        &self,
        t: G::Scalar,
        x: &Cotangent<G, N, M>,
    ) -> (Twist<G::Scalar, N>, Momentum<G::Scalar, N>) {
        let d = self.trajectory.desired(t);
        let w = self.tracker.wrench(x, &d);
        self.plant.rates(x, &w)
    }
}

/// One recorded sample.
#[derive(Clone, Copy, Debug)]
pub struct Sample<G: LieGroup<N>, const N: usize, const M: usize> {
    /// Time.
    pub t: G::Scalar,
    /// The state `(Q, P)`.
    pub x: Cotangent<G, N, M>,
    /// The desired state and feed-forward.
    pub desired: Desired<G, N>,
    /// The control wrench.
    pub wrench: Wrench<G::Scalar, N>,
    /// `L_E`.
    pub lyapunov: G::Scalar,
    /// `U_Eᵀ K_d U_E = -L̇_E`.
    pub dissipation: G::Scalar,
}

/// Fixed-step settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepSettings {
    /// Step size (s), positive.
    pub step: f64,
    /// Horizon (s), positive.
    pub horizon: f64,
    /// Record every `output_every`-th step (at least 1).
    pub output_every: usize,
}

impl StepSettings {
    /// Validated settings.
    pub fn new(step: f64, horizon: f64, output_every: usize) -> Result<Self, ParameterError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(ParameterError::OutOfRange {
                what: "step",
                value: step,
                requirement: "positive and finite",
            });
        }
        if !(horizon.is_finite() && horizon >= step) {
            return Err(ParameterError::OutOfRange {
                what: "horizon",
                value: horizon,
                requirement: "finite and at least one step",
            });
        }
        if output_every == 0 {
            return Err(ParameterError::OutOfRange {
                what: "output_every",
                value: 0.0,
                requirement: "at least 1",
            });
        }
        Ok(Self {
            step,
            horizon,
            output_every,
        })
    }
    /// Number of steps.
    pub fn steps(&self) -> usize {
        (self.horizon / self.step).round() as usize
    }
}

/// Simulates the closed loop with RKMK4 from `x0`, calling `record` at `t = 0` and every
/// `output_every` steps.
pub fn simulate<G, P, K, T, const N: usize, const M: usize>(
    closed_loop: &ClosedLoop<'_, P, K, T, G::Scalar, N>,
    x0: Cotangent<G, N, M>,
    settings: &StepSettings,
    mut record: impl FnMut(&Sample<G, N, M>),
) -> Cotangent<G, N, M>
where
    G: LieGroup<N> + Renormalize,
    G::Scalar: Real,
    P: Plant<G, N, M>,
    K: TrackingGains<G, N>,
    T: Trajectory<G, N>,
{
    let h = G::Scalar::from_f64(settings.step);
    let at = |k: usize| G::Scalar::from_f64(k as f64 * settings.step);
    let mut x = x0;
    record(&sample(closed_loop, at(0), &x));
    for k in 0..settings.steps() {
        x = rkmk4_step(closed_loop, at(k), &x, h);
        if (k + 1) % settings.output_every == 0 {
            record(&sample(closed_loop, at(k + 1), &x));
        }
    }
    x
}

/// The recorded sample at `(t, x)`.
fn sample<G, P, K, T, const N: usize, const M: usize>(
    closed_loop: &ClosedLoop<'_, P, K, T, G::Scalar, N>,
    t: G::Scalar,
    x: &Cotangent<G, N, M>,
) -> Sample<G, N, M>
where
    G: LieGroup<N>,
    K: TrackingGains<G, N>,
    T: Trajectory<G, N>,
{
    let desired = closed_loop.trajectory.desired(t);
    let out = closed_loop.tracker.control(x, &desired);
    Sample {
        t,
        x: *x,
        desired,
        wrench: out.wrench,
        lyapunov: closed_loop.tracker.lyapunov(&out.error),
        dissipation: closed_loop.tracker.dissipation(&out.error),
    }
}

/// Error-controlled settings for [`simulate_adaptive`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveSettings {
    /// Relative tolerance on the momenta, positive.
    pub rtol: f64,
    /// Absolute tolerance on every component (rad and m for the configuration increment,
    /// momentum units for `P`), positive.
    pub atol: f64,
    /// Horizon (s), positive.
    pub horizon: f64,
    /// Samples are recorded every `output_interval` seconds (from the continuous extension of
    /// the step that contains them), positive and at most the horizon.
    pub output_interval: f64,
    /// First step tried (s), positive.
    pub initial_step: f64,
    /// Smallest step allowed before giving up (s), positive.
    pub min_step: f64,
}

impl AdaptiveSettings {
    /// Validated settings.
    pub fn new(
        rtol: f64,
        atol: f64,
        horizon: f64,
        output_interval: f64,
    ) -> Result<Self, ParameterError> {
        let positive = |what: &'static str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(value)
            } else {
                Err(ParameterError::OutOfRange {
                    what,
                    value,
                    requirement: "positive and finite",
                })
            }
        };
        let (rtol, atol, horizon) = (
            positive("rtol", rtol)?,
            positive("atol", atol)?,
            positive("horizon", horizon)?,
        );
        let output_interval = positive("output_interval", output_interval)?;
        if output_interval > horizon {
            return Err(ParameterError::OutOfRange {
                what: "output_interval",
                value: output_interval,
                requirement: "at most the horizon",
            });
        }
        Ok(Self {
            rtol,
            atol,
            horizon,
            output_interval,
            initial_step: (1e-3f64).min(output_interval),
            min_step: 1e-12 * horizon,
        })
    }
}

/// What an adaptive run did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AdaptiveStats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps (retried with a smaller step).
    pub rejected: usize,
    /// Smallest accepted step (s).
    pub smallest_step: f64,
    /// Largest accepted step (s).
    pub largest_step: f64,
    /// Evaluations of the closed-loop vector field (seven per attempted step).
    pub evaluations: usize,
}

/// Why an adaptive run stopped early.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IntegrationError {
    /// The error estimate asked for a step below `min_step`.
    StepTooSmall {
        /// Time reached (s).
        t: f64,
        /// The step asked for (s).
        step: f64,
    },
    /// The state or the error estimate stopped being finite.
    NonFinite {
        /// Time reached (s).
        t: f64,
    },
}

impl core::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::StepTooSmall { t, step } => {
                write!(f, "step size {step:e} s below the minimum at t = {t} s")
            }
            Self::NonFinite { t } => write!(f, "the state is not finite at t = {t} s"),
        }
    }
}

impl std::error::Error for IntegrationError {}

/// Simulates the closed loop with the error-controlled RKMK 5(4) of
/// [`rkmk45_step`], calling `record` at `t = 0` and every
/// `output_interval`. A step is accepted when the RMS over the components of
/// `error_i / (atol + rtol·|P_i|)` (`atol` alone for the configuration increment) is at most 1;
/// the next step is `h·min(5, max(0.2, 0.9·err^(-1/5)))`. Samples between steps come from the
/// step's continuous extension ([`DenseStep::at`](crate::integrator::DenseStep::at), order 4).
pub fn simulate_adaptive<G, P, K, T, const N: usize, const M: usize>(
    closed_loop: &ClosedLoop<'_, P, K, T, G::Scalar, N>,
    x0: Cotangent<G, N, M>,
    settings: &AdaptiveSettings,
    mut record: impl FnMut(&Sample<G, N, M>),
) -> Result<(Cotangent<G, N, M>, AdaptiveStats), IntegrationError>
where
    G: LieGroup<N> + Renormalize,
    G::Scalar: Real,
    P: Plant<G, N, M>,
    K: TrackingGains<G, N>,
    T: Trajectory<G, N>,
{
    let s = settings;
    let mut stats = AdaptiveStats {
        smallest_step: f64::INFINITY,
        ..AdaptiveStats::default()
    };
    let mut x = x0;
    let (mut t, mut h) = (0.0f64, s.initial_step);
    record(&sample(closed_loop, G::Scalar::from_f64(0.0), &x));
    // the last output is at the horizon (the tolerance keeps 30 / 0.01 at 3000 samples)
    let outputs_total = (s.horizon / s.output_interval - 1e-9).ceil() as usize;
    let output_time = |k: usize| (k as f64 * s.output_interval).min(s.horizon);
    let mut next_output = 1usize;
    while t < s.horizon {
        let last = h >= s.horizon - t;
        let step = if last { s.horizon - t } else { h };
        let dense = rkmk45_step(
            closed_loop,
            G::Scalar::from_f64(t),
            &x,
            G::Scalar::from_f64(step),
        );
        let (de, dp) = dense.error;
        let y = dense.next;
        let mut sum = 0.0;
        for i in 0..N {
            sum += (de.0[i].to_f64() / s.atol).powi(2);
            let scale = s.atol + s.rtol * x.p.0[i].to_f64().abs().max(y.p.0[i].to_f64().abs());
            sum += (dp.0[i].to_f64() / scale).powi(2);
        }
        stats.evaluations += 7;
        let err = (sum / (2 * N) as f64).sqrt();
        if !err.is_finite() {
            return Err(IntegrationError::NonFinite { t });
        }
        let factor = if err == 0.0 {
            5.0
        } else {
            (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
        };
        if err <= 1.0 {
            stats.accepted += 1;
            stats.smallest_step = stats.smallest_step.min(step);
            stats.largest_step = stats.largest_step.max(step);
            let end = if last { s.horizon } else { t + step };
            // the outputs inside the step, from the continuous extension
            while next_output <= outputs_total && output_time(next_output) <= end {
                let to = output_time(next_output);
                let at = if to >= end {
                    y
                } else {
                    dense.at(G::Scalar::from_f64((to - t) / step))
                };
                record(&sample(closed_loop, G::Scalar::from_f64(to), &at));
                next_output += 1;
            }
            x = y;
            t = end;
            // a last step shortened to the horizon says little about the step size
            h = if last { h } else { step * factor };
        } else {
            stats.rejected += 1;
            h = step * factor.min(1.0);
        }
        if h < s.min_step {
            return Err(IntegrationError::StepTooSmall { t, step: h });
        }
    }
    Ok((x, stats))
}
