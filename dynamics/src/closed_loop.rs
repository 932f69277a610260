//! The closed loop and the simulation drivers: fixed-step RKMK4 ([`simulate`]) and
//! error-controlled RKMK 5(4) ([`simulate_adaptive`]).

use crate::controller::Controller;
use crate::integrator::{PhaseFlow, Renormalize, rkmk4_step, rkmk45_step};
use crate::model::Plant;
use crate::tracking_error::Desired;
use crate::trajectory::Trajectory;
use crate::validation::{ParameterError, positive};
use core::ops::ControlFlow;
use kirchhoff_lie::{Cotangent, LieGroup, Momentum, Real, Scalar, Twist, Wrench};

/// Plant + controller + desired trajectory: the closed-loop vector field. The controller is any
/// [`Controller`]: the paper's [`Tracker`](crate::controller::Tracker), the
/// [`BodyFrameTracker`](crate::body_frame::BodyFrameTracker), one with a restoring term
/// ([`WithRestoring`](crate::restoring::WithRestoring)) or a user's; the recorded `L` and
/// dissipation are its certificate's.
pub struct ClosedLoop<'a, P, K, T, G: LieGroup<N>, const N: usize> {
    /// The simulated system (may contain terms the controller does not model).
    pub plant: &'a P,
    /// The controller.
    pub tracker: &'a K,
    /// The reference.
    pub trajectory: &'a T,
    group: core::marker::PhantomData<fn() -> G>,
}

impl<'a, P, K, T, G: LieGroup<N>, const N: usize> ClosedLoop<'a, P, K, T, G, N>
where
    P: Plant<G, N>,
    K: Controller<G, N>,
    T: Trajectory<G, N>,
{
    /// The closed loop of a plant, a controller and a reference.
    pub fn new(plant: &'a P, controller: &'a K, trajectory: &'a T) -> Self {
        Self {
            plant,
            tracker: controller,
            trajectory,
            group: core::marker::PhantomData,
        }
    }
}

impl<G, P, K, T, const N: usize> PhaseFlow<G, N> for ClosedLoop<'_, P, K, T, G, N>
where
    G: LieGroup<N>,
    P: Plant<G, N>,
    K: Controller<G, N>,
    T: Trajectory<G, N>,
{
    #[inline]
    fn rates(
        &self,
        t: G::Scalar,
        x: &Cotangent<G, N>,
    ) -> (Twist<G::Scalar, N>, Momentum<G::Scalar, N>) {
        let d = self.trajectory.desired(t);
        let w = self.tracker.wrench(x, &d);
        self.plant.rates(x, &w)
    }
}

/// One recorded sample.
#[derive(Clone, Copy, Debug)]
pub struct Sample<G: LieGroup<N>, const N: usize> {
    /// Time.
    pub t: G::Scalar,
    /// The state `(Q, P)`.
    pub x: Cotangent<G, N>,
    /// The desired state and feed-forward.
    pub desired: Desired<G, N>,
    /// The control wrench.
    pub wrench: Wrench<G::Scalar, N>,
    /// `L_E`.
    pub lyapunov: G::Scalar,
    /// `U_Eᵀ K_d U_E = -L̇_E`.
    pub dissipation: G::Scalar,
}

/// What a recorder returns: `()` to go on, or a [`ControlFlow`] whose `Break` stops the run
/// (the driver then returns [`IntegrationError::Stopped`]), for example when writing a sample
/// failed.
pub trait Flow {
    /// Whether the run stops here.
    fn stops(&self) -> bool;
}

impl Flow for () {
    #[inline]
    fn stops(&self) -> bool {
        false
    }
}

/// `true` stops.
impl Flow for bool {
    #[inline]
    fn stops(&self) -> bool {
        *self
    }
}

impl Flow for ControlFlow<()> {
    #[inline]
    fn stops(&self) -> bool {
        self.is_break()
    }
}

/// When a run counts as diverged: a non-finite state, or the Lyapunov function of a recorded
/// sample above `growth · max(L_E(0), floor)`. On the ideal model the theorem gives
/// `L_E(t) ≤ L_E(0)`, so the bound is far from any run the proof covers; with unmodelled terms
/// (damping, current, disturbance) `L_E` may grow from a small start, which `floor` allows for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Divergence {
    /// Growth factor over the start, greater than 1.
    pub growth: f64,
    /// Floor of the reference value (the units of `L_E`, J), positive.
    pub floor: f64,
}

impl Default for Divergence {
    /// `growth = 1e3`, `floor = 1` J.
    fn default() -> Self {
        Self {
            growth: 1e3,
            floor: 1.0,
        }
    }
}

impl Divergence {
    /// Validated bounds.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the parameter when
    /// it is not finite, or not positive where it must be.
    pub fn new(growth: f64, floor: f64) -> Result<Self, ParameterError> {
        if !(growth.is_finite() && growth > 1.0) {
            return Err(ParameterError::OutOfRange {
                what: "divergence growth",
                value: growth,
                requirement: "finite and greater than 1",
            });
        }
        let floor = positive("divergence floor", floor)?;
        Ok(Self { growth, floor })
    }

    /// The bound on `L_E` for a run that starts at `l0`.
    pub fn bound(&self, l0: f64) -> f64 {
        self.growth * l0.max(self.floor)
    }
}

/// The most steps a run may take (`2^53`: step counts and times stay exact in f64).
pub const MAX_STEPS: f64 = 9_007_199_254_740_992.0;

/// Fixed-step settings, validated by [`new`](Self::new).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepSettings {
    step: f64,
    horizon: f64,
    output_every: usize,
    steps: usize,
    shortened: bool,
    /// When the run counts as diverged.
    pub divergence: Divergence,
}

impl StepSettings {
    /// Validated settings: a positive step, a horizon of at least one step and at most
    /// [`MAX_STEPS`] steps, `output_every ≥ 1`. The run takes `⌈horizon/step⌉` steps (the last
    /// one shortened to end exactly at the horizon unless `horizon/step` is a whole number to
    /// `1e-9`), records every `output_every`-th step, and always records the horizon.
    ///
    /// ```
    /// use kirchhoff_dynamics::closed_loop::StepSettings;
    /// let s = StepSettings::new(0.0007, 0.001, 1).unwrap();
    /// assert_eq!(s.steps(), 2); // 0.0007 s, then 0.0003 s
    /// assert!(StepSettings::new(0.0, 1.0, 1).is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the parameter when
    /// it is not finite, or not positive where it must be.
    pub fn new(step: f64, horizon: f64, output_every: usize) -> Result<Self, ParameterError> {
        let step = positive("step", step)?;
        if !(horizon.is_finite() && horizon >= step) {
            return Err(ParameterError::OutOfRange {
                what: "horizon",
                value: horizon,
                requirement: "finite and at least one step",
            });
        }
        let ratio = horizon / step;
        if ratio > MAX_STEPS {
            return Err(ParameterError::OutOfRange {
                what: "horizon / step",
                value: ratio,
                requirement: "at most 2^53 steps",
            });
        }
        if output_every == 0 {
            return Err(ParameterError::OutOfRange {
                what: "output_every",
                value: 0.0,
                requirement: "at least 1",
            });
        }
        let whole = libm::round(ratio);
        let shortened = (whole * step - horizon).abs() > 1e-9 * horizon;
        let steps = if shortened { libm::ceil(ratio) } else { whole } as usize;
        Ok(Self {
            step,
            horizon,
            output_every,
            steps,
            shortened,
            divergence: Divergence::default(),
        })
    }
    /// The step (s).
    pub fn step(&self) -> f64 {
        self.step
    }
    /// The horizon (s).
    pub fn horizon(&self) -> f64 {
        self.horizon
    }
    /// Every how many steps a sample is recorded.
    pub fn output_every(&self) -> usize {
        self.output_every
    }
    /// Number of steps.
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// Number of recorded samples: `t = 0`, every `output_every`-th step, and the horizon.
    pub fn samples(&self) -> usize {
        1 + self.steps / self.output_every
            + usize::from(!self.steps.is_multiple_of(self.output_every))
    }
    /// The time after `k` steps: `k · step`, and exactly the horizon after the last.
    pub fn time(&self, k: usize) -> f64 {
        if k >= self.steps {
            self.horizon
        } else {
            k as f64 * self.step
        }
    }
    /// The length of step `k` (0-based): `step`, or what is left to the horizon for the last.
    pub fn step_length(&self, k: usize) -> f64 {
        if k + 1 == self.steps && self.shortened {
            self.horizon - k as f64 * self.step
        } else {
            self.step
        }
    }
}

/// Simulates the closed loop with RKMK4 from `x0`, calling `record` at `t = 0`, every
/// `output_every` steps and at the horizon; returns the state at the horizon.
///
/// Fails with [`IntegrationError::NonFinite`] when the momentum stops being finite (checked
/// every step) or a recorded sample's `L_E` does, with [`IntegrationError::Diverged`] when a
/// recorded `L_E` passes [`Divergence::bound`], and with [`IntegrationError::Stopped`] when
/// `record` breaks. The sample at which `L_E` passed the bound has been recorded.
///
/// # Errors
///
/// [`IntegrationError`] when the run stops
/// before its horizon: its state, wrench or `L_E` stops being finite, its reference does, or `L_E`
/// passes the divergence bound (with the time and the value).
pub fn simulate<G, P, K, T, F, const N: usize>(
    closed_loop: &ClosedLoop<'_, P, K, T, G, N>,
    x0: Cotangent<G, N>,
    settings: &StepSettings,
    mut record: impl FnMut(&Sample<G, N>) -> F,
) -> Result<Cotangent<G, N>, IntegrationError>
where
    G: LieGroup<N> + Renormalize,
    G::Scalar: Real,
    P: Plant<G, N>,
    K: Controller<G, N>,
    T: Trajectory<G, N>,
    F: Flow,
{
    let s = settings;
    let at = |k: usize| G::Scalar::from_f64(s.time(k));
    let mut x = x0;
    let watch = Watch::start(closed_loop, &x, &s.divergence, &mut record)?;
    for k in 0..s.steps {
        x = rkmk4_step(
            closed_loop,
            at(k),
            &x,
            G::Scalar::from_f64(s.step_length(k)),
        );
        let t_next = s.time(k + 1);
        if !momentum_finite(&x) {
            return Err(non_finite(closed_loop, t_next));
        }
        if (k + 1) % s.output_every == 0 || k + 1 == s.steps {
            watch.record(closed_loop, t_next, &x, &mut record)?;
        }
    }
    Ok(x)
}

/// Simulates with [`simulate`] or, given error-controlled settings, [`simulate_adaptive`];
/// returns the state at the horizon and the error control's statistics, if any.
///
/// # Errors
///
/// [`IntegrationError`] when the run stops
/// before its horizon (as [`simulate`] and [`simulate_adaptive`]).
pub fn simulate_with<G, P, K, T, F, const N: usize>(
    closed_loop: &ClosedLoop<'_, P, K, T, G, N>,
    x0: Cotangent<G, N>,
    settings: &StepSettings,
    adaptive: Option<&AdaptiveSettings>,
    record: impl FnMut(&Sample<G, N>) -> F,
) -> Result<(Cotangent<G, N>, Option<AdaptiveStats>), IntegrationError>
where
    G: LieGroup<N> + Renormalize,
    G::Scalar: Real,
    P: Plant<G, N>,
    K: Controller<G, N>,
    T: Trajectory<G, N>,
    F: Flow,
{
    match adaptive {
        None => Ok((simulate(closed_loop, x0, settings, record)?, None)),
        Some(a) => simulate_adaptive(closed_loop, x0, a, record).map(|(x, stats)| (x, Some(stats))),
    }
}

/// Why a step's state is not finite at `t`: the reference is not
/// ([`IntegrationError::ReferenceNonFinite`]), or else the integration
/// ([`IntegrationError::NonFinite`]).
fn non_finite<G, P, K, T, const N: usize>(
    closed_loop: &ClosedLoop<'_, P, K, T, G, N>,
    t: f64,
) -> IntegrationError
where
    G: LieGroup<N>,
    G::Scalar: Real,
    T: Trajectory<G, N>,
{
    if desired_finite(&closed_loop.trajectory.desired(G::Scalar::from_f64(t))) {
        IntegrationError::NonFinite { t }
    } else {
        IntegrationError::ReferenceNonFinite { t }
    }
}

fn momentum_finite<G: LieGroup<N>, const N: usize>(x: &Cotangent<G, N>) -> bool
where
    G::Scalar: Real,
{
    x.p.0.iter().all(|v| v.is_finite())
}

/// Records samples and watches for divergence.
struct Watch {
    bound: f64,
}

impl Watch {
    fn start<G, P, K, T, F, const N: usize>(
        closed_loop: &ClosedLoop<'_, P, K, T, G, N>,
        x0: &Cotangent<G, N>,
        divergence: &Divergence,
        record: &mut impl FnMut(&Sample<G, N>) -> F,
    ) -> Result<Self, IntegrationError>
    where
        G: LieGroup<N>,
        G::Scalar: Real,
        K: Controller<G, N>,
        T: Trajectory<G, N>,
        F: Flow,
    {
        let s0 = sample(closed_loop, G::Scalar::from_f64(0.0), x0);
        let l0 = s0.lyapunov.to_f64();
        finite_sample(&s0, 0.0)?;
        if record(&s0).stops() {
            return Err(IntegrationError::Stopped { t: 0.0 });
        }
        Ok(Self {
            bound: divergence.bound(l0),
        })
    }

    fn record<G, P, K, T, F, const N: usize>(
        &self,
        closed_loop: &ClosedLoop<'_, P, K, T, G, N>,
        t: f64,
        x: &Cotangent<G, N>,
        record: &mut impl FnMut(&Sample<G, N>) -> F,
    ) -> Result<(), IntegrationError>
    where
        G: LieGroup<N>,
        G::Scalar: Real,
        K: Controller<G, N>,
        T: Trajectory<G, N>,
        F: Flow,
    {
        let s = sample(closed_loop, G::Scalar::from_f64(t), x);
        let l = s.lyapunov.to_f64();
        finite_sample(&s, t)?;
        let stop = record(&s).stops();
        if l > self.bound {
            return Err(IntegrationError::Diverged {
                t,
                lyapunov: l,
                bound: self.bound,
            });
        }
        if stop {
            return Err(IntegrationError::Stopped { t });
        }
        Ok(())
    }
}

/// Refuses a sample that is not finite before it is recorded (every driver calls it, the
/// realistic vehicle's too), saying what is not: the desired
/// trajectory ([`IntegrationError::ReferenceNonFinite`]: an input too large for f64, not the
/// integrator), or the state, wrench or `L_E` ([`IntegrationError::NonFinite`]).
///
/// # Errors
///
/// [`IntegrationError`] when a sample's state,
/// wrench or `L_E` is not finite, or `L_E` passes the divergence bound.
pub fn finite_sample<G: LieGroup<N>, const N: usize>(
    s: &Sample<G, N>,
    t: f64,
) -> Result<(), IntegrationError>
where
    G::Scalar: Real,
{
    if !desired_finite(&s.desired) {
        return Err(IntegrationError::ReferenceNonFinite { t });
    }
    let state = momentum_finite(&s.x) && group_finite(&s.x.q);
    let wrench = s.wrench.0.iter().all(|v| v.is_finite());
    if !(state && wrench && s.lyapunov.to_f64().is_finite()) {
        return Err(IntegrationError::NonFinite { t });
    }
    Ok(())
}

fn desired_finite<G: LieGroup<N>, const N: usize>(d: &Desired<G, N>) -> bool
where
    G::Scalar: Real,
{
    group_finite(&d.q) && d.p.0.iter().all(|v| v.is_finite()) && d.w.0.iter().all(|v| v.is_finite())
}

/// Whether an element's adjoint matrix (its rotation and translation, for the groups with
/// both) is finite.
fn group_finite<G: LieGroup<N>, const N: usize>(g: &G) -> bool
where
    G::Scalar: Real,
{
    g.adjoint_matrix().iter().all(|v| v.is_finite())
}

/// The recorded sample at `(t, x)`.
fn sample<G, P, K, T, const N: usize>(
    closed_loop: &ClosedLoop<'_, P, K, T, G, N>,
    t: G::Scalar,
    x: &Cotangent<G, N>,
) -> Sample<G, N>
where
    G: LieGroup<N>,
    K: Controller<G, N>,
    T: Trajectory<G, N>,
{
    let desired = closed_loop.trajectory.desired(t);
    let (lyapunov, dissipation) = closed_loop.tracker.certificate(x, &desired);
    Sample {
        t,
        x: *x,
        desired,
        wrench: closed_loop.tracker.wrench(x, &desired),
        lyapunov,
        dissipation,
    }
}

/// Error-controlled settings for [`simulate_adaptive`], validated by [`new`](Self::new) and
/// [`with_steps`](Self::with_steps).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveSettings {
    rtol: f64,
    atol: f64,
    horizon: f64,
    output_interval: f64,
    initial_step: f64,
    min_step: f64,
    /// When the run counts as diverged.
    pub divergence: Divergence,
}

impl AdaptiveSettings {
    /// Validated settings: positive finite tolerances, horizon and output interval. Samples are
    /// recorded every `output_interval` seconds and at the horizon (from the continuous
    /// extension of the step that contains them). The first step tried is
    /// `min(1e-3, output_interval, horizon)` and the smallest allowed `1e-12 · horizon` (or the
    /// first step, if smaller).
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the parameter when
    /// it is not finite, or not positive where it must be.
    pub fn new(
        rtol: f64,
        atol: f64,
        horizon: f64,
        output_interval: f64,
    ) -> Result<Self, ParameterError> {
        Self::check_tolerances(rtol, atol)?;
        let horizon = positive("horizon", horizon)?;
        let output_interval = positive("output_interval", output_interval)?;
        if horizon < 1e-290 {
            // its smallest step, 1e-12 · horizon, must not underflow
            return Err(ParameterError::OutOfRange {
                what: "horizon",
                value: horizon,
                requirement: "at least 1e-290 s",
            });
        }
        if horizon / output_interval > MAX_STEPS {
            return Err(ParameterError::OutOfRange {
                what: "horizon / output_interval",
                value: horizon / output_interval,
                requirement: "at most 2^53 samples",
            });
        }
        let initial_step = (1e-3f64).min(output_interval).min(horizon);
        Ok(Self {
            rtol,
            atol,
            horizon,
            output_interval,
            initial_step,
            min_step: (1e-12 * horizon).min(initial_step),
            divergence: Divergence::default(),
        })
    }

    /// Checks the tolerances alone (positive and finite), as [`new`](Self::new) does.
    ///
    /// # Errors
    ///
    /// [`ParameterError`] when a tolerance is not
    /// finite and positive.
    pub fn check_tolerances(rtol: f64, atol: f64) -> Result<(), ParameterError> {
        positive("rtol", rtol)?;
        positive("atol", atol)?;
        Ok(())
    }

    /// The same with the first step tried and the smallest step allowed:
    /// `0 < min_step ≤ initial_step`, and `min_step ≥ 1e-15 · horizon` (smaller steps do not
    /// advance the time in f64).
    ///
    /// # Errors
    ///
    /// [`ParameterError`] when a step is not finite
    /// and positive, or the smallest exceeds the first.
    pub fn with_steps(mut self, initial_step: f64, min_step: f64) -> Result<Self, ParameterError> {
        let initial_step = positive("initial_step", initial_step)?;
        let min_step = positive("min_step", min_step)?;
        if min_step > initial_step || min_step < 1e-15 * self.horizon {
            return Err(ParameterError::OutOfRange {
                what: "min_step",
                value: min_step,
                requirement: "at most initial_step and at least 1e-15 · horizon",
            });
        }
        self.initial_step = initial_step;
        self.min_step = min_step;
        Ok(self)
    }
    /// Relative tolerance on the momenta.
    pub fn rtol(&self) -> f64 {
        self.rtol
    }
    /// Absolute tolerance on every component (rad and m for the configuration increment,
    /// momentum units for `P`).
    pub fn atol(&self) -> f64 {
        self.atol
    }
    /// The horizon (s).
    pub fn horizon(&self) -> f64 {
        self.horizon
    }
    /// The interval between recorded samples (s).
    pub fn output_interval(&self) -> f64 {
        self.output_interval
    }
    /// The first step tried (s).
    pub fn initial_step(&self) -> f64 {
        self.initial_step
    }
    /// The smallest step allowed before giving up (s).
    pub fn min_step(&self) -> f64 {
        self.min_step
    }
    /// Number of recorded samples: `t = 0`, every output interval, and the horizon.
    pub fn samples(&self) -> usize {
        1 + self.outputs()
    }
    /// Number of samples after `t = 0` (the last at the horizon; the tolerance keeps 30 / 0.01
    /// at 3000).
    fn outputs(&self) -> usize {
        libm::ceil(self.horizon / self.output_interval - 1e-9).max(1.0) as usize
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

/// Why a run stopped before the horizon.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IntegrationError {
    /// The error estimate asked for a step below the smallest allowed.
    StepTooSmall {
        /// Time reached (s).
        t: f64,
        /// The step asked for (s).
        step: f64,
        /// The smallest step allowed (s).
        min_step: f64,
    },
    /// The state, the wrench or `L_E` stopped being finite (the desired trajectory being
    /// finite there).
    NonFinite {
        /// Time of the first non-finite state (s).
        t: f64,
    },
    /// The desired trajectory is not finite at `t`: a parameter is too large for f64 (the
    /// integrator is not at fault).
    ReferenceNonFinite {
        /// Time (s).
        t: f64,
    },
    /// `L_E` passed the divergence bound ([`Divergence`]).
    Diverged {
        /// Time of the sample (s).
        t: f64,
        /// `L_E` there.
        lyapunov: f64,
        /// The bound.
        bound: f64,
    },
    /// The recorder asked to stop.
    Stopped {
        /// Time of the last sample recorded (s).
        t: f64,
    },
}

impl IntegrationError {
    /// The time at which the run stopped (s).
    pub fn time(&self) -> f64 {
        match *self {
            Self::StepTooSmall { t, .. }
            | Self::NonFinite { t }
            | Self::ReferenceNonFinite { t }
            | Self::Diverged { t, .. }
            | Self::Stopped { t } => t,
        }
    }
}

impl core::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::StepTooSmall { t, step, min_step } => write!(
                f,
                "at t = {} s the error control asked for a step of {step:.3e} s, below the \
                 smallest allowed {min_step:.3e} s: the solution is changing faster than the \
                 tolerances can follow (it may be diverging), or the tolerances are below what \
                 f64 arithmetic can meet",
                Seconds(*t)
            ),
            Self::NonFinite { t } => write!(
                f,
                "the state, the wrench or L_E is not finite at t = {} s",
                Seconds(*t)
            ),
            Self::ReferenceNonFinite { t } => write!(
                f,
                "the desired trajectory is not finite at t = {} s: a parameter of the reference \
                 (or the inertia it is scaled by) is too large for f64",
                Seconds(*t)
            ),
            Self::Diverged { t, lyapunov, bound } => write!(
                f,
                "diverged at t = {} s: L_E = {lyapunov:.4e} passed the bound {bound:.4e}",
                Seconds(*t)
            ),
            Self::Stopped { t } => write!(f, "stopped by the recorder at t = {} s", Seconds(*t)),
        }
    }
}

impl core::error::Error for IntegrationError {}

/// A time (s) printed with the digits that matter: at most 12 significant digits, trailing
/// zeros dropped (`77.71000000000001` prints as `77.71`), in scientific notation below `1e-4`
/// and from `1e12` on (`1e-300`, not 300 digits). Formats without allocating.
///
/// ```
/// use kirchhoff_dynamics::closed_loop::Seconds;
/// assert_eq!(Seconds(77.71000000000001).to_string(), "77.71");
/// assert_eq!(Seconds(0.7000000000000001).to_string(), "0.7");
/// assert_eq!(Seconds(1e-300).to_string(), "1e-300");
/// assert_eq!(Seconds(30.0).to_string(), "30");
/// assert_eq!(Seconds(2.5e-3).to_string(), "0.0025");
/// assert_eq!(Seconds(-1.5e13).to_string(), "-1.5e13");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seconds(pub f64);

impl core::fmt::Display for Seconds {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use core::fmt::Write as _;
        let t = self.0;
        if t == 0.0 || !t.is_finite() {
            return write!(f, "{}", t + 0.0);
        }
        /// A stack buffer for one number.
        struct Buf {
            bytes: [u8; 64],
            len: usize,
        }
        impl core::fmt::Write for Buf {
            fn write_str(&mut self, s: &str) -> core::fmt::Result {
                let end = self.len + s.len();
                if end > self.bytes.len() {
                    return Err(core::fmt::Error);
                }
                self.bytes[self.len..end].copy_from_slice(s.as_bytes());
                self.len = end;
                Ok(())
            }
        }
        let mut b = Buf {
            bytes: [0; 64],
            len: 0,
        };
        let a = t.abs();
        let scientific = !(1e-4..1e12).contains(&a);
        if scientific {
            write!(b, "{t:.11e}")?;
        } else {
            // digits before the point: 1 for [1, 10), 0 for [0.1, 1), -1 for [0.01, 0.1), …
            let mut digits = 1i32;
            let mut x = a;
            while x >= 10.0 {
                x /= 10.0;
                digits += 1;
            }
            while x < 1.0 {
                x *= 10.0;
                digits -= 1;
            }
            let decimals = (12 - digits).max(0) as usize;
            write!(b, "{t:.decimals$}")?;
        }
        let text = core::str::from_utf8(&b.bytes[..b.len]).map_err(|_| core::fmt::Error)?;
        let (mantissa, exponent) = match text.find('e') {
            Some(i) => (&text[..i], &text[i..]),
            None => (text, ""),
        };
        let mantissa = if mantissa.contains('.') {
            mantissa.trim_end_matches('0').trim_end_matches('.')
        } else {
            mantissa
        };
        write!(f, "{mantissa}{exponent}")
    }
}

/// Simulates the closed loop with the error-controlled RKMK 5(4) of
/// [`rkmk45_step`], calling `record` at `t = 0`, every `output_interval` and at the horizon. A
/// step is accepted when the RMS over the components of `error_i / (atol + rtol·|P_i|)` (`atol`
/// alone for the configuration increment) is at most 1; the next step is
/// `h·min(5, max(0.2, 0.9·err^(-1/5)))`. A step whose stages or estimate are not finite (a first
/// step far too large for a stiff loop) is retried five times shorter. Samples between steps
/// come from the step's continuous extension
/// ([`DenseStep::at`](crate::integrator::DenseStep::at), order 4).
///
/// Fails as [`simulate`] does, and with [`IntegrationError::StepTooSmall`].
///
/// # Errors
///
/// [`IntegrationError`] when the run stops
/// before its horizon: a non-finite state or reference, a divergence, or a step below the smallest
/// allowed (the error control gave up).
pub fn simulate_adaptive<G, P, K, T, F, const N: usize>(
    closed_loop: &ClosedLoop<'_, P, K, T, G, N>,
    x0: Cotangent<G, N>,
    settings: &AdaptiveSettings,
    mut record: impl FnMut(&Sample<G, N>) -> F,
) -> Result<(Cotangent<G, N>, AdaptiveStats), IntegrationError>
where
    G: LieGroup<N> + Renormalize,
    G::Scalar: Real,
    P: Plant<G, N>,
    K: Controller<G, N>,
    T: Trajectory<G, N>,
    F: Flow,
{
    let s = settings;
    let mut stats = AdaptiveStats {
        smallest_step: f64::INFINITY,
        ..AdaptiveStats::default()
    };
    let mut x = x0;
    let (mut t, mut h) = (0.0f64, s.initial_step);
    let watch = Watch::start(closed_loop, &x, &s.divergence, &mut record)?;
    let outputs_total = s.outputs();
    // the last output exactly at the horizon
    let output_time = |k: usize| {
        if k >= outputs_total {
            s.horizon
        } else {
            (k as f64 * s.output_interval).min(s.horizon)
        }
    };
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
            let e = de.0[i].to_f64() / s.atol;
            sum += e * e;
            let scale = s.atol + s.rtol * x.p.0[i].to_f64().abs().max(y.p.0[i].to_f64().abs());
            let e = dp.0[i].to_f64() / scale;
            sum += e * e;
        }
        stats.evaluations += 7;
        let err = libm::sqrt(sum / (2 * N) as f64);
        // a finite step whose error overflows the tolerances' scale (an atol of 1e-300) is a
        // step to shorten, not a state that stopped being finite
        let finite = momentum_finite(&y)
            && (0..N).all(|i| de.0[i].to_f64().is_finite() && dp.0[i].to_f64().is_finite());
        let factor = if !finite || !err.is_finite() {
            0.2
        } else if err == 0.0 {
            5.0
        } else {
            (0.9 * libm::pow(err, -0.2)).clamp(0.2, 5.0)
        };
        if finite && err <= 1.0 {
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
                watch.record(closed_loop, to, &at, &mut record)?;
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
            return Err(if finite {
                IntegrationError::StepTooSmall {
                    t,
                    step: h,
                    min_step: s.min_step,
                }
            } else {
                non_finite(closed_loop, t)
            });
        }
    }
    Ok((x, stats))
}
