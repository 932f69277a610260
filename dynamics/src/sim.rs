//! The closed loop and the simulation driver.

use crate::controller::{Tracker, TrackingGains};
use crate::error::Desired;
use crate::integrator::{PhaseFlow, Renormalize, rkmk4_step};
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
    let sample = |k: usize, x: &Cotangent<G, N, M>| {
        let t = G::Scalar::from_f64(k as f64 * settings.step);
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
    };
    let mut x = x0;
    record(&sample(0, &x));
    for k in 0..settings.steps() {
        let t = G::Scalar::from_f64(k as f64 * settings.step);
        x = rkmk4_step(closed_loop, t, &x, h);
        if (k + 1) % settings.output_every == 0 {
            record(&sample(k + 1, &x));
        }
    }
    x
}
