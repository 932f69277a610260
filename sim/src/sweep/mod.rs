//! Studies at scale: many closed-loop runs of the paper's scenario over sampled variations.
//!
//! Each sample is a function of `(seed, index)` alone ([`SweepSpec::sample`]): the initial
//! attitude error (an angle uniform in `[0, max_angle]` about a uniformly random axis), the
//! position and momentum errors (uniform in balls), the plant's inertia scaled per axis (the
//! controller keeps the nominal one: model error it does not know), a current (with Wu's
//! damping) and the gains scaled. So a sweep gives the same rows on any number of threads and
//! in any shard ([`SweepSpec::shard`]).
//!
//! A sample converges when its position and attitude errors are below the tolerances from some
//! time on until the horizon; its settling time is that time. A run that fails (diverges, stops
//! being finite) is a row saying so.

mod row;
pub use row::{Column, ColumnType, SweepRow, Value};

use crate::realistic::RealisticScenario;
use crate::scenario::{Method, Perturbation, Scenario};
use kirchhoff_dynamics::certified::{CertifiedLevel, Hypotheses};
use kirchhoff_dynamics::closed_loop::IntegrationError;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::model::ModelTerms;
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_dynamics::validation::{ParameterError, non_negative, positive};
use kirchhoff_dynamics::vehicle::bluerov2;
use kirchhoff_lie::LieGroup;
use kirchhoff_lie::nalgebra::Vector3;

/// What varies and how a run is judged.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SweepSpec {
    /// Number of samples.
    pub samples: usize,
    /// Seed.
    pub seed: u64,
    /// Largest initial attitude error (rad, at most π).
    pub max_angle: f64,
    /// How the attitude error is drawn: `"uniform-angle"` (the angle uniform in
    /// `[0, max_angle]`, the axis uniform) or `"haar"` (the rotation uniform on SO(3) by its Haar
    /// measure, conditioned on an angle of at most `max_angle`: large angles are likelier).
    pub attitude_distribution: AttitudeDistribution,
    /// Largest initial position error (m).
    pub max_position: f64,
    /// Largest initial momentum (each component, kg m/s and kg m²/s).
    pub max_momentum: f64,
    /// The plant's mass and rotational inertia are scaled per axis by a factor uniform in
    /// `[1 - inertia_error, 1 + inertia_error]` (the controller's model is the nominal one).
    pub inertia_error: f64,
    /// Largest current (m/s, uniformly random direction); a current comes with Wu's damping.
    pub max_current: f64,
    /// The gains are scaled by a factor uniform in `[1 - gain_error, 1 + gain_error]`.
    pub gain_error: f64,
    /// The plant's centres of gravity and buoyancy are moved by vectors uniform in the ball of
    /// this radius (m), unknown to the controller, which keeps the base's model.
    pub max_centre_error: f64,
    /// The plant's buoyancy is off by an amount uniform in `±net_buoyancy_error` (N), so that
    /// `W - B` is, unknown to the controller.
    pub net_buoyancy_error: f64,
    /// Horizon of each run (s).
    pub horizon: f64,
    /// Converged: position error below this (m) …
    pub position_tolerance: f64,
    /// … and attitude error below this (rad), from the settling time to the horizon.
    pub attitude_tolerance: f64,
    /// Run the realistic vehicle (thrusters, sampling, observer) instead of the ideal model.
    pub realistic: bool,
    /// The integrator of the ideal model's runs: `rkmk45` (error-controlled at the scenario's
    /// tolerances, `rtol = 1e-7`; faster and closer to the exact flow than the 1 kHz RKMK4) or
    /// `rkmk4` (the paper's fixed 1 ms step).
    pub method: Method,
    /// The scenarios each sample starts from (its variation replaces their perturbation,
    /// horizon and method, scales their gains and the plant's inertia, and adds its current).
    pub base: SweepBase,
}

/// How a sweep draws its initial attitude errors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AttitudeDistribution {
    /// The angle uniform in `[0, max_angle]`, the axis uniform on the sphere.
    #[default]
    UniformAngle,
    /// Uniform on SO(3) (Haar), restricted to angles of at most `max_angle`: the angle has the
    /// density `∝ 1 - cos θ` ([`haar_angle`](crate::stats::haar_angle)), the axis uniform.
    Haar,
}

/// The scenarios a sweep varies: the ideal model's runs start from `ideal`, the realistic
/// vehicle's from `realistic`. By default the paper's (`bluerov2-helix`) and
/// `bluerov2-realistic`; `kirchhoff sweep --config FILE` sets one from a scenario file.
#[derive(Clone, Copy, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SweepBase {
    /// The scenario of the ideal model's runs.
    pub ideal: Scenario,
    /// The scenario of the realistic vehicle's runs.
    pub realistic: RealisticScenario,
}

impl Default for SweepSpec {
    /// 100 samples, seed 1, attitude errors up to π, no other variation, the paper's 30 s,
    /// converged within 1 cm and 0.01 rad, the ideal model integrated by `rkmk45`.
    fn default() -> Self {
        Self {
            samples: 100,
            seed: 1,
            max_angle: core::f64::consts::PI,
            attitude_distribution: AttitudeDistribution::UniformAngle,
            max_position: 0.0,
            max_momentum: 0.0,
            inertia_error: 0.0,
            max_current: 0.0,
            gain_error: 0.0,
            max_centre_error: 0.0,
            net_buoyancy_error: 0.0,
            horizon: 30.0,
            position_tolerance: 0.01,
            attitude_tolerance: 0.01,
            realistic: false,
            method: Method::Rkmk45,
            base: SweepBase::default(),
        }
    }
}

/// SplitMix64's finaliser: a bijective mix of 64 bits.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A deterministic stream of uniform numbers for one sample: SplitMix64 started from a hash of
/// `(seed, index)`, so that the streams of different samples do not overlap (a start of
/// `seed + index · γ` would make sample `i + 1`'s stream sample `i`'s shifted by one draw).
struct Stream(u64);

impl Stream {
    fn new(seed: u64, index: usize) -> Self {
        Self(mix(mix(seed ^ 0x5851_F42D_4C95_7F2D)
            .wrapping_add(mix(index as u64 ^ 0xD1B5_4A32_D192_ED03))))
    }
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix(self.0)
    }
    /// Uniform in `[0, 1)`.
    fn uniform(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in `[-1, 1]`.
    fn symmetric(&mut self) -> f64 {
        2.0 * self.uniform() - 1.0
    }
    /// Uniform on the unit sphere (Marsaglia).
    fn direction(&mut self) -> [f64; 3] {
        loop {
            let (a, b) = (self.symmetric(), self.symmetric());
            let s = a * a + b * b;
            if s < 1.0 && s > 0.0 {
                let r = 2.0 * libm::sqrt(1.0 - s);
                return [a * r, b * r, 1.0 - 2.0 * s];
            }
        }
    }
    /// Uniform in the ball of radius `r`.
    fn ball(&mut self, r: f64) -> [f64; 3] {
        let d = self.direction();
        let k = r * libm::cbrt(self.uniform());
        d.map(|x| x * k)
    }
}

impl SweepSpec {
    /// The indices of shard `k` of `n` (`k < n`): every `n`-th sample from `k`.
    pub fn shard(&self, k: usize, n: usize) -> impl ExactSizeIterator<Item = usize> {
        (k..self.samples).step_by(n.max(1))
    }

    /// Sample `index`'s variation, from `(seed, index)` alone, without running it (the outcome
    /// fields are those of a run not yet made).
    pub fn variation(&self, index: usize) -> SweepRow {
        let mut s = Stream::new(self.seed, index);
        let u = s.uniform();
        let angle = match self.attitude_distribution {
            AttitudeDistribution::UniformAngle => self.max_angle.min(core::f64::consts::PI) * u,
            AttitudeDistribution::Haar => crate::stats::haar_angle(u, self.max_angle),
        };
        let axis = s.direction();
        let position = s.ball(self.max_position);
        let momentum: [f64; 6] = core::array::from_fn(|_| self.max_momentum * s.symmetric());
        let inertia_scale: [f64; 6] =
            core::array::from_fn(|_| 1.0 + self.inertia_error * s.symmetric());
        let current = s.ball(self.max_current);
        let gain_scale = 1.0 + self.gain_error * s.symmetric();
        // drawn after the earlier variations, so that those are as before for any spec
        let centre_of_gravity_error = s.ball(self.max_centre_error);
        let centre_of_buoyancy_error = s.ball(self.max_centre_error);
        let buoyancy_error = self.net_buoyancy_error * s.symmetric();
        SweepRow {
            index,
            angle,
            axis,
            position,
            momentum,
            inertia_scale,
            current,
            gain_scale,
            centre_of_gravity_error,
            centre_of_buoyancy_error,
            buoyancy_error,
            ..SweepRow::empty(index)
        }
    }

    /// The horizon the base scenario's slowest linearised mode needs to shrink the largest
    /// sampled error to the tolerance, `ln(e₀/tol)/σ` (s), with the rate `σ` (1/s) of
    /// [`slowest_rate`](kirchhoff_dynamics::linearization::slowest_rate) at the desired state at
    /// `t = 0`, and `e₀/tol` the larger of `max_angle/attitude_tolerance` and
    /// `max_position/position_tolerance`. `None` where the rate cannot be computed. A frozen-time
    /// estimate, for a warning: samples that have not settled by the horizon are reported as not
    /// converged within it.
    pub fn needed_horizon(&self) -> Option<(f64, f64)> {
        let (vehicle, gains, helix, frame) = if self.realistic {
            let r = &self.base.realistic;
            (r.vehicle, r.gains, r.helix, r.controller.frame)
        } else {
            let i = &self.base.ideal;
            (i.vehicle, i.gains, i.helix, i.controller.frame)
        };
        let tracker = kirchhoff_dynamics::controller::Tracker {
            inertia: vehicle,
            gains,
        };
        let d = helix.trajectory(&vehicle).desired(0.0);
        let plant = kirchhoff_dynamics::model::LiePoisson::new(vehicle);
        let rate = kirchhoff_dynamics::linearization::slowest_rate(&tracker, frame, &plant, &d);
        let ratio = (self.max_angle / self.attitude_tolerance)
            .max(self.max_position / self.position_tolerance)
            .max(1.0);
        (rate.is_finite() && rate > 0.0).then(|| (libm::log(ratio) / rate, rate))
    }

    /// Runs sample `index`: its [`variation`](Self::variation) and its outcome.
    pub fn sample(&self, index: usize) -> SweepRow {
        let mut row = self.variation(index);
        if let Err(e) = self.run(&mut row) {
            row.failure = Some(e);
        }
        row
    }

    /// A sweep from the tables of a sweep file, merged onto the default sweep: any field or
    /// table may be left out (`[base.ideal.helix]` with only `radius`).
    ///
    /// # Errors
    ///
    /// What does not fit the schema, naming its key.
    pub fn over_defaults(user: toml::Table) -> Result<Self, crate::config::KeyError> {
        let mut table =
            toml::Table::try_from(Self::default()).map_err(|e| crate::config::KeyError {
                key: None,
                message: e.to_string(),
            })?;
        crate::config::merge(&mut table, user);
        crate::config::typed(toml::Value::Table(table))
    }

    /// A sweep from the text of a sweep file ([`SweepSpec::over_defaults`]).
    ///
    /// ```
    /// use kirchhoff_sim::sweep::SweepSpec;
    /// let spec = SweepSpec::from_toml("samples = 2\n[base.ideal.helix]\nradius = 3.0\n").unwrap();
    /// assert_eq!((spec.samples, spec.base.ideal.helix.radius), (2, 3.0));
    /// let e = SweepSpec::from_toml("samples = 2\n[base.ideal.helix]\nradius = \"x\"\n").unwrap_err();
    /// assert!(e.starts_with("line 3, column 10: `base.ideal.helix.radius`: invalid type"), "{e}");
    /// ```
    ///
    /// # Errors
    ///
    /// What does not parse or fit, with its line and column where the text gives it.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        let at = |line_col: Option<(usize, usize)>, m: String| match line_col {
            Some((l, c)) => format!("line {l}, column {c}: {m}"),
            None => m,
        };
        let user: toml::Table = toml::from_str(text).map_err(|e| {
            at(
                e.span().map(|s| crate::config::line_col(text, s.start)),
                e.message().to_string(),
            )
        })?;
        Self::over_defaults(user).map_err(|e| {
            at(
                e.key
                    .as_deref()
                    .and_then(|k| crate::config::locate(text, k)),
                e.to_string(),
            )
        })
    }

    /// Checks the spec once: every range finite and non-negative, the largest angle at most π,
    /// the inertia and gain errors below 1, the buoyancy error at most the base's buoyancy, both base scenarios valid, and the one flown valid with the
    /// sweep's horizon and method (at least one step; for the realistic vehicle a whole number
    /// of control periods). A sample's run can still fail, which its row then says.
    ///
    /// ```
    /// use kirchhoff_sim::sweep::SweepSpec;
    /// use kirchhoff_dynamics::validation::ParameterError;
    ///
    /// assert!(SweepSpec::default().check().is_ok());
    /// let wide = SweepSpec { inertia_error: 1.5, ..SweepSpec::default() };
    /// assert!(matches!(
    ///     wide.check(),
    ///     Err(ParameterError::OutOfRange { what: "sweep inertia_error", .. })
    /// ));
    /// let mut soft = SweepSpec::default();
    /// soft.base.ideal.gains.k_xd *= -1.0; // not positive definite
    /// assert!(soft.check().is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// [`ParameterError`] naming the sweep's field
    /// (`sweep max_angle`, …) or the base scenario's that breaks its rule.
    pub fn check(&self) -> Result<(), ParameterError> {
        for (what, v) in [
            ("sweep max_angle", self.max_angle),
            ("sweep max_position", self.max_position),
            ("sweep max_momentum", self.max_momentum),
            ("sweep inertia_error", self.inertia_error),
            ("sweep max_current", self.max_current),
            ("sweep gain_error", self.gain_error),
            ("sweep max_centre_error", self.max_centre_error),
            ("sweep net_buoyancy_error", self.net_buoyancy_error),
            ("sweep position_tolerance", self.position_tolerance),
            ("sweep attitude_tolerance", self.attitude_tolerance),
        ] {
            non_negative(what, v)?;
        }
        positive("sweep horizon", self.horizon)?;
        if self.max_angle > core::f64::consts::PI {
            return Err(ParameterError::OutOfRange {
                what: "sweep max_angle",
                value: self.max_angle,
                requirement: "at most π (a rotation by more is one by less about the opposite axis)",
            });
        }
        for (what, v) in [
            ("sweep inertia_error", self.inertia_error),
            ("sweep gain_error", self.gain_error),
        ] {
            if v >= 1.0 {
                return Err(ParameterError::OutOfRange {
                    what,
                    value: v,
                    requirement: "below 1 (the scales stay positive)",
                });
            }
        }
        // the plant's buoyancy B + dB must stay non-negative for every draw of dB
        let buoyancy = if self.realistic {
            self.base.realistic.model_terms.restoring.buoyancy
        } else {
            self.base.ideal.model_terms.restoring.buoyancy
        };
        if self.net_buoyancy_error > buoyancy {
            return Err(ParameterError::OutOfRange {
                what: "sweep net_buoyancy_error",
                value: self.net_buoyancy_error,
                requirement: "at most the base scenario's buoyancy (model_terms.restoring.buoyancy, \
                              N), so that the plant's buoyancy stays non-negative",
            });
        }
        self.base.ideal.build()?;
        self.base.realistic.build()?;
        if self.realistic {
            self.realistic_scenario(0).build()?;
        } else {
            self.ideal_scenario().build()?;
        }
        Ok(())
    }

    /// The ideal base with the sweep's horizon and method.
    fn ideal_scenario(&self) -> Scenario {
        let mut sc = self.base.ideal;
        sc.integrator.horizon = self.horizon;
        sc.integrator.method = self.method;
        sc
    }

    /// The realistic base with the sweep's horizon, its output rate and sample `index`'s
    /// measurement noise (from `(seed, index)`).
    fn realistic_scenario(&self, index: usize) -> RealisticScenario {
        let mut r = self.base.realistic;
        r.integrator.horizon = self.horizon;
        r.integrator.output_every = 10;
        r.sampling.seed = mix(self.seed ^ mix(index as u64 ^ 0xA076_1D64_78BD_642F));
        r
    }

    /// The base scenario of the ideal model with a row's variation: the perturbation, gains,
    /// current and horizon (the inertia error is applied to the plant alone, in
    /// [`run`](Self::run)).
    fn scenario(&self, row: &SweepRow) -> Scenario {
        let mut sc = self.ideal_scenario();
        vary(&mut sc.perturbation, &mut sc.gains, row);
        sc.model_terms = with_current(&sc.model_terms, row.current);
        with_restoring_error(&mut sc.model_terms, &mut sc.controller, row);
        sc
    }

    /// The plant's inertia of a row: `𝕀` scaled as `S 𝕀 S` with `S = diag(√scale)`, so that
    /// the diagonal is scaled by the row's factors and the matrix stays symmetric and positive
    /// definite.
    fn plant_inertia(inertia: &Inertia<f64, 6>, row: &SweepRow) -> Result<Inertia<f64, 6>, String> {
        let m = inertia.matrix();
        let scaled = kirchhoff_lie::nalgebra::Matrix6::from_fn(|i, j| {
            m[(i, j)] * libm::sqrt(row.inertia_scale[i] * row.inertia_scale[j])
        });
        Inertia::new(scaled).map_err(|e| e.to_string())
    }

    /// The scenario a row flies: the base with the row's variation (its perturbation, gains,
    /// current, restoring errors, the plant's inertia, the horizon and method, and for the
    /// realistic vehicle its noise seed). `kirchhoff sweep --replay INDEX` simulates it.
    ///
    /// # Errors
    ///
    /// A message when the row's inertia scaling makes the plant's inertia invalid.
    pub fn scenario_of(&self, row: &SweepRow) -> Result<SampleScenario, String> {
        if self.realistic {
            // each sample its own measurement noise, from (seed, index)
            let mut r = self.realistic_scenario(row.index);
            vary(&mut r.perturbation, &mut r.gains, row);
            r.model_terms = with_current(&r.model_terms, row.current);
            with_restoring_error(&mut r.model_terms, &mut r.controller, row);
            let plant = r.plant_vehicle.unwrap_or(r.vehicle);
            r.plant_vehicle = Some(Self::plant_inertia(&plant, row)?);
            Ok(SampleScenario::Realistic(r))
        } else {
            let mut sc = self.scenario(row);
            let plant = sc.plant_vehicle.unwrap_or(sc.vehicle);
            sc.plant_vehicle = Some(Self::plant_inertia(&plant, row)?);
            Ok(SampleScenario::Ideal(sc))
        }
    }

    fn run(&self, row: &mut SweepRow) -> Result<(), String> {
        let tolerance = (self.position_tolerance, self.attitude_tolerance);
        let mut judge = Judge::new(tolerance);
        match self.scenario_of(row)? {
            SampleScenario::Realistic(r) => {
                row.hypotheses = Some(Hypotheses::OutsideTheorem);
                let run = r.build().map_err(|e| e.to_string())?;
                row.certified_level = run.tracker.gains.certified_level();
                let mut peak = 0.0f64;
                let out = run.simulate(|s| {
                    judge.push(&s.base);
                    peak = s.control.thrusts.iter().fold(peak, |m, t| m.max(t.abs()));
                    false
                });
                row.peak_thrust = Some(peak);
                judge.finish(row, out.map(|_| ()))
            }
            SampleScenario::Ideal(sc) => {
                row.hypotheses = Some(sc.hypotheses());
                let run = sc.build().map_err(|e| e.to_string())?;
                row.certified_level = run.tracker.gains.certified_level();
                let out = run.simulate(|s| judge.push(s));
                judge.finish(row, out.map(|_| ()))
            }
        }
    }
}

/// The scenario of one sample of a sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
// one per replay
#[allow(clippy::large_enum_variant)]
pub enum SampleScenario {
    /// On the ideal model.
    Ideal(Scenario),
    /// On the realistic vehicle.
    Realistic(RealisticScenario),
}

/// A row's initial error replaces the perturbation; its gain scale scales the four gains.
fn vary(p: &mut Perturbation, g: &mut SE3Gains<f64>, row: &SweepRow) {
    p.rotation = (Vector3::from(row.axis) * row.angle).into();
    p.position = row.position;
    p.momentum = row.momentum;
    let k = row.gain_scale;
    g.k_rp *= k;
    g.k_rd *= k;
    g.k_xp *= k;
    g.k_xd *= k;
}

/// The model terms with a row's current: none, the terms as they are; else the current with
/// the terms' damping, or with Wu's when they have none (a current acts through the damping).
fn with_current(terms: &ModelTerms<f64>, current: [f64; 3]) -> ModelTerms<f64> {
    if current.iter().all(|c| *c == 0.0) {
        return *terms;
    }
    let undamped = terms.linear_damping.iter().all(|d| *d == 0.0)
        && terms.quadratic_damping.iter().all(|d| *d == 0.0);
    let mut t = *terms;
    if undamped {
        let wu = bluerov2::damping();
        t.linear_damping = wu.linear_damping;
        t.quadratic_damping = wu.quadratic_damping;
    }
    t.current = Vector3::from(current);
    t
}

/// A row's restoring errors move the plant's centres and buoyancy; the controller keeps the
/// base's model of them.
fn with_restoring_error(
    terms: &mut ModelTerms<f64>,
    controller: &mut crate::scenario::ControllerParams,
    row: &SweepRow,
) {
    let nominal = terms.restoring;
    controller.restoring_model = Some(controller.restoring_model.unwrap_or(nominal));
    let plant = &mut terms.restoring;
    plant.centre_of_gravity += Vector3::from(row.centre_of_gravity_error);
    plant.centre_of_buoyancy += Vector3::from(row.centre_of_buoyancy_error);
    plant.buoyancy += row.buoyancy_error;
}

/// Follows a run's samples: peaks, the last time outside the tolerances, rises of `L`.
struct Judge {
    tolerance: (f64, f64),
    last_outside: Option<f64>,
    last: Option<crate::scenario::SE3Sample>,
    peak: (f64, f64),
    rise: f64,
    first_lyapunov: f64,
}

impl Judge {
    fn new(tolerance: (f64, f64)) -> Self {
        Self {
            tolerance,
            last_outside: None,
            last: None,
            peak: (0.0, 0.0),
            rise: 0.0,
            first_lyapunov: f64::NAN,
        }
    }
    fn errors(s: &crate::scenario::SE3Sample) -> (f64, f64) {
        let d = &s.desired.q;
        (
            (s.x.q.translation - d.translation).norm(),
            d.rotation.inverse().compose(&s.x.q.rotation).log().0.norm(),
        )
    }
    fn push(&mut self, s: &crate::scenario::SE3Sample) {
        let (p, a) = Self::errors(s);
        if p >= self.tolerance.0 || a >= self.tolerance.1 || !(p.is_finite() && a.is_finite()) {
            self.last_outside = Some(s.t);
        }
        let (tau, f) = s.wrench.split();
        self.peak = (self.peak.0.max(tau.norm()), self.peak.1.max(f.norm()));
        match &self.last {
            Some(prev) => self.rise = self.rise.max(s.lyapunov - prev.lyapunov),
            None => self.first_lyapunov = s.lyapunov,
        }
        self.last = Some(*s);
    }
    fn finish(self, row: &mut SweepRow, out: Result<(), IntegrationError>) -> Result<(), String> {
        row.peak_torque = self.peak.0;
        row.peak_force = self.peak.1;
        row.largest_rise = self.rise;
        row.initial_lyapunov = self.first_lyapunov;
        if let Some(l) = &self.last {
            let (p, a) = Self::errors(l);
            row.final_position_error = p;
            row.final_attitude_error = a;
        }
        out.map_err(|e| e.to_string())?;
        let end = self.last.map_or(0.0, |l| l.t);
        match self.last_outside {
            None => {
                row.converged = true;
                row.settling_time = Some(0.0);
            }
            Some(t) if t < end => {
                row.converged = true;
                row.settling_time = Some(t);
            }
            Some(_) => {}
        }
        Ok(())
    }
}

/// Bins of the initial angle (in the summary, the convergence plot and the manifest).
pub const ANGLE_BINS: usize = 12;
/// Bins of the settling-time histogram.
pub const SETTLING_BINS: usize = 20;
/// How many of the worst samples of each kind a tally keeps.
pub const WORST: usize = 3;

/// What a sweep's summary, plots and manifest need of its rows, accumulated row by row (memory
/// flat in the number of rows): counts with their Clopper–Pearson intervals, overall and per
/// angle bin, the certificate's coverage, and the indices of the worst samples (to replay them
/// alone).
#[derive(Clone, Debug, PartialEq)]
pub struct Tally {
    /// Rows.
    pub rows: usize,
    /// Converged rows.
    pub converged: usize,
    /// Failed runs.
    pub failed: usize,
    /// Rows that start inside `{L < c*}`.
    pub inside: usize,
    /// Rows whose certificate's hypotheses hold.
    pub hypotheses_hold: usize,
    /// Rows of the paper's law on a trajectory with an unbounded lever arm.
    pub unbounded_lever_arm: usize,
    /// Certified rows: inside `{L < c*}` with the hypotheses holding.
    pub certified: usize,
    /// Certified rows that converged.
    pub certified_converged: usize,
    /// Rows that ran to the horizon without converging (and did not fail).
    pub unconverged_within_horizon: usize,
    /// Per bin of the initial angle over `[0, max_angle]`: samples and converged samples.
    pub angle_bins: Vec<(usize, usize)>,
    /// Settling times of converged runs, binned over `[0, horizon]`.
    pub settling_bins: Vec<usize>,
    /// The slowest converged samples: `(settling time, index)`, slowest first.
    pub slowest: Vec<(f64, usize)>,
    /// The samples of the largest peak wrench `√(|τ|² + |f|²)`: `(peak, index)`, largest first.
    pub largest_wrench: Vec<(f64, usize)>,
    /// The first failed or unconverged samples, by index.
    pub not_converged: Vec<usize>,
    /// The largest angle sampled (the bins' range).
    pub top_angle: f64,
    /// Each run's horizon (s).
    pub horizon: f64,
}

/// Keeps the `WORST` largest `(value, index)`, largest first (ties by the smaller index).
fn keep_worst(list: &mut Vec<(f64, usize)>, value: f64, index: usize) {
    list.push((value, index));
    list.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    list.truncate(WORST);
}

impl Tally {
    /// An empty tally for a sweep.
    pub fn new(spec: &SweepSpec) -> Self {
        Self {
            rows: 0,
            converged: 0,
            failed: 0,
            inside: 0,
            hypotheses_hold: 0,
            unbounded_lever_arm: 0,
            certified: 0,
            certified_converged: 0,
            unconverged_within_horizon: 0,
            angle_bins: vec![(0, 0); ANGLE_BINS],
            settling_bins: vec![0; SETTLING_BINS],
            slowest: Vec::new(),
            largest_wrench: Vec::new(),
            not_converged: Vec::new(),
            top_angle: spec.max_angle.max(1e-9),
            horizon: spec.horizon,
        }
    }

    /// Adds a row.
    pub fn push(&mut self, r: &SweepRow) {
        self.rows += 1;
        self.converged += usize::from(r.converged);
        self.failed += usize::from(r.failure.is_some());
        self.inside += usize::from(r.inside());
        self.hypotheses_hold += usize::from(r.hypotheses.is_some_and(Hypotheses::hold));
        self.unbounded_lever_arm +=
            usize::from(r.hypotheses == Some(Hypotheses::UnboundedLeverArm));
        self.certified += usize::from(r.certified());
        self.certified_converged += usize::from(r.certified() && r.converged);
        self.unconverged_within_horizon += usize::from(r.unconverged_within_horizon());
        let b = ((r.angle / self.top_angle * ANGLE_BINS as f64) as usize).min(ANGLE_BINS - 1);
        self.angle_bins[b].0 += 1;
        self.angle_bins[b].1 += usize::from(r.converged);
        if let Some(t) = r.settling_time {
            let b = ((t / self.horizon * SETTLING_BINS as f64) as usize).min(SETTLING_BINS - 1);
            self.settling_bins[b] += 1;
            keep_worst(&mut self.slowest, t, r.index);
        }
        let peak = r.peak_torque.hypot(r.peak_force);
        if peak.is_finite() {
            keep_worst(&mut self.largest_wrench, peak, r.index);
        }
        if !r.converged && self.not_converged.len() < 10 {
            self.not_converged.push(r.index);
        }
    }

    /// The report of the tally, for the manifest.
    pub fn report(&self) -> TallyReport {
        let interval = |k, n| crate::stats::clopper_pearson(k, n, 0.95);
        let w = self.top_angle / ANGLE_BINS as f64;
        TallyReport {
            rows: self.rows,
            converged: self.converged,
            converged_interval: interval(self.converged, self.rows),
            failed: self.failed,
            unconverged_within_horizon: self.unconverged_within_horizon,
            inside: self.inside,
            hypotheses_hold: self.hypotheses_hold,
            unbounded_lever_arm: self.unbounded_lever_arm,
            certified: self.certified,
            certified_converged: self.certified_converged,
            certified_interval: interval(self.certified, self.rows),
            coverage: (self.converged > 0)
                .then(|| self.certified_converged as f64 / self.converged as f64),
            coverage_interval: interval(self.certified_converged, self.converged),
            angle_bins: self
                .angle_bins
                .iter()
                .enumerate()
                .map(|(i, &(n, k))| AngleBin {
                    from: i as f64 * w,
                    to: (i + 1) as f64 * w,
                    samples: n,
                    converged: k,
                    interval: interval(k, n),
                })
                .collect(),
            slowest: self.slowest.iter().map(|&(t, i)| (i, t)).collect(),
            largest_wrench: self.largest_wrench.iter().map(|&(p, i)| (i, p)).collect(),
            not_converged: self.not_converged.clone(),
        }
    }
}

/// The statistics of a sweep, written to its manifest (intervals are 95 % Clopper–Pearson).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TallyReport {
    /// Rows.
    pub rows: usize,
    /// Converged rows.
    pub converged: usize,
    /// The converged fraction's interval.
    pub converged_interval: (f64, f64),
    /// Failed runs.
    pub failed: usize,
    /// Runs that reached the horizon without converging (and did not fail).
    #[serde(default)]
    pub unconverged_within_horizon: usize,
    /// Rows that start inside `{L < c*}`.
    #[serde(default)]
    pub inside: usize,
    /// Rows whose certificate's hypotheses hold.
    #[serde(default)]
    pub hypotheses_hold: usize,
    /// Rows of the paper's law on a trajectory with an unbounded lever arm.
    #[serde(default)]
    pub unbounded_lever_arm: usize,
    /// Certified rows: inside `{L < c*}`, with the hypotheses holding.
    pub certified: usize,
    /// Certified rows that converged.
    pub certified_converged: usize,
    /// The certified fraction's interval.
    pub certified_interval: (f64, f64),
    /// The fraction of the converged samples the certificate covers.
    pub coverage: Option<f64>,
    /// Its interval.
    pub coverage_interval: (f64, f64),
    /// Per bin of the initial angle.
    pub angle_bins: Vec<AngleBin>,
    /// The slowest converged samples, `(index, settling time)`.
    pub slowest: Vec<(usize, f64)>,
    /// The samples of the largest peak wrench, `(index, peak)`.
    pub largest_wrench: Vec<(usize, f64)>,
    /// The first failed or unconverged samples.
    pub not_converged: Vec<usize>,
}

/// One bin of the initial angle.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AngleBin {
    /// Its range (rad).
    pub from: f64,
    /// See `from`.
    pub to: f64,
    /// Samples in it.
    pub samples: usize,
    /// Of which converged.
    pub converged: usize,
    /// The converged fraction's interval.
    pub interval: (f64, f64),
}
