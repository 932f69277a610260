//! A run's report: what its summary says, as one serialisable struct. The `kirchhoff` command
//! prints it as text; the Python package returns it as a dict.

use crate::config::AnyScenario;
use crate::record::{Record, Summary};
use kirchhoff_dynamics::certified::Certificate;
use std::collections::BTreeMap;

/// A rise of `L` between consecutive samples: `L_{k+1} - L_k`, from `L_k`, at `t_{k+1}`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Rise {
    /// `L_{k+1} - L_k`.
    pub rise: f64,
    /// `L_k`.
    pub from: f64,
    /// `t_{k+1}` (s).
    pub t: f64,
}

/// What a run's summary reports ([`RunReport::new`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunReport {
    /// The vehicle and trajectory.
    pub title: String,
    /// Samples recorded.
    pub samples: usize,
    /// The scenario's horizon (s).
    pub horizon: f64,
    /// The first sample's time (s).
    pub t_first: Option<f64>,
    /// The last sample's time (s).
    pub t_last: Option<f64>,
    /// `L` at the first sample.
    pub lyapunov_first: Option<f64>,
    /// `L` at the last sample.
    pub lyapunov_last: Option<f64>,
    /// Consecutive pairs of samples where `L` rose by more than
    /// [`RISE_TOLERANCE`](crate::record::RISE_TOLERANCE) of the larger.
    pub lyapunov_rises: usize,
    /// The largest such rise.
    pub largest_rise: Option<Rise>,
    /// The first such rise.
    pub first_rise: Option<Rise>,
    /// The last sample's position error (m).
    pub final_position_error: Option<f64>,
    /// The last sample's attitude error (rad).
    pub final_attitude_error: Option<f64>,
    /// The last sample's momentum error.
    pub final_momentum_error: Option<f64>,
    /// The wrench's components, in the CSV's order.
    pub wrench_names: Vec<String>,
    /// Peak `|wrench|` per component.
    pub peak_wrench: BTreeMap<String, f64>,
    /// The BlueROV2's (or the vessel's) limit per component.
    pub wrench_limits: BTreeMap<String, f64>,
    /// Peak thrust of each thruster, most negative and most positive (N).
    pub peak_thrust: Vec<[f64; 2]>,
    /// Control samples at which the allocation hit a bound, of all control samples.
    pub saturation: Option<(usize, usize)>,
    /// Why the run stopped before its horizon, if it did.
    pub stopped: Option<String>,
    /// `c*`, `L(0)` and whether the certificate's hypotheses hold.
    pub certificate: Option<Certificate>,
    /// Whether the theorem covers the plant (`L` non-increasing along the exact flow).
    pub theorem_covers: bool,
}

impl RunReport {
    /// The report of a run of `scenario` from its streamed [`Summary`], and why it stopped early.
    pub fn new<R: Record>(
        scenario: &AnyScenario,
        s: &Summary<R>,
        stopped: Option<&dyn std::fmt::Display>,
    ) -> Self {
        let errors = s.last.as_ref().map(Record::errors);
        let hypotheses = scenario.hypotheses();
        let by_name = |v: &[f64]| {
            R::WRENCH_NAMES
                .iter()
                .zip(v)
                .map(|(n, x)| (n.to_string(), *x))
                .collect()
        };
        Self {
            title: R::TITLE.to_string(),
            samples: s.samples,
            horizon: scenario.integrator().horizon,
            t_first: s.first.as_ref().map(Record::t),
            t_last: s.last.as_ref().map(Record::t),
            lyapunov_first: s.first.as_ref().map(Record::lyapunov),
            lyapunov_last: s.last.as_ref().map(Record::lyapunov),
            lyapunov_rises: s.rises,
            largest_rise: s.largest_rise.map(|(rise, from, t)| Rise { rise, from, t }),
            first_rise: s.first_rise.map(|(rise, from, t)| Rise { rise, from, t }),
            final_position_error: errors.map(|e| e.0),
            final_attitude_error: errors.map(|e| e.1),
            final_momentum_error: errors.map(|e| e.2),
            wrench_names: R::WRENCH_NAMES.iter().map(|n| n.to_string()).collect(),
            peak_wrench: by_name(&s.peak),
            wrench_limits: by_name(R::limits()),
            peak_thrust: s.peak_thrust.iter().map(|(lo, hi)| [*lo, *hi]).collect(),
            saturation: s.last.as_ref().and_then(Record::saturation),
            stopped: stopped.map(|e| e.to_string()),
            certificate: s.first.as_ref().map(|f| Certificate {
                level: scenario.certified_level(),
                initial: f.lyapunov(),
                hypotheses: Some(hypotheses),
            }),
            theorem_covers: hypotheses != kirchhoff_dynamics::certified::Hypotheses::OutsideTheorem,
        }
    }
}

/// Why a run that stopped before recording any sample never started: its initial state or its
/// reference is not finite in f64 (its wrench or `L_E` overflows: an initial error, a momentum
/// or a reference too large to represent). No step would change that, so the command and the Python package
/// refuse such a run as an invalid input. `None` for any other stop.
pub fn unrepresentable_start(
    e: &kirchhoff_dynamics::closed_loop::IntegrationError,
    samples: usize,
) -> Option<String> {
    match e {
        kirchhoff_dynamics::closed_loop::IntegrationError::NonFinite { t } if samples == 0 => {
            Some(format!(
                "the initial state at t = {t} s is not finite in f64: its wrench or L_E \
                 overflows (an initial error, momentum or reference this large cannot be \
                 represented); nothing was integrated, so no step would help: make them smaller"
            ))
        }
        kirchhoff_dynamics::closed_loop::IntegrationError::ReferenceNonFinite { t }
            if samples == 0 =>
        {
            Some(format!(
                "the desired trajectory at t = {t} s is not finite in f64: a parameter of the \
                 reference (or the inertia it is scaled by) is too large; nothing was \
                 integrated: make it smaller"
            ))
        }
        _ => None,
    }
}
