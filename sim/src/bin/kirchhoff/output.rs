//! A run: validate, check the size of what it would write, simulate while streaming rows into a
//! temporary folder beside the output folder, then move the complete set into place.
//!
//! What a user can rely on:
//! - invalid input writes nothing (exit 2);
//! - the output folder holds either the previous complete set or the new one, never a mix: a
//!   run writes into `.NAME.tmp-PID/` beside `NAME/` and swaps it in when every file is written
//!   (an atomic exchange on Linux); a failed write removes the temporary folder (exit 3);
//! - a run that diverges or whose integrator gives up keeps what it computed, marked
//!   `incomplete` in `manifest.json`, and exits 1; a killed run leaves its streamed rows in
//!   `.NAME.tmp-PID/`;
//! - one run at a time per output folder: a second one is refused (exit 4) while the first holds
//!   the lock `.NAME.lock` (released by the system when a run ends, however it ends).

use crate::config::{DEFAULT_OUT_PARENT, OutputArgs, RunArgs, scenario};
use crate::error::{Code, RunError, io_err, print_stdout};
use crate::plots;
use crate::staging::Staging;
use kirchhoff_dynamics::certified::{Certificate, Hypotheses};
use kirchhoff_dynamics::closed_loop::{AdaptiveStats, IntegrationError, Seconds};
use kirchhoff_sim::config::{AnyScenario, Manifest, Status};
use kirchhoff_sim::record::{MAX_FIELD, RISE_TOLERANCE, Record, Summary};
use kirchhoff_sim::report::RunReport;
use kirchhoff_sim::scenario::Method;
use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, IsTerminal, Write};
use std::ops::ControlFlow;
use std::path::Path;
use std::time::{Duration, Instant};

/// At most this many samples are kept for the plots (decimated evenly; the rest stream to CSV).
const PLOT_SAMPLES: usize = 4000;
/// A progress bar appears on a terminal once a run has taken this long (the environment
/// variable `KIRCHHOFF_PROGRESS_AFTER_MS` overrides it, for example to see it on a short run).
const PROGRESS_AFTER: Duration = Duration::from_secs(2);

/// Keeps at most about [`PLOT_SAMPLES`] evenly spaced samples of a stream, and the last one.
pub struct Decimator<R> {
    kept: Vec<R>,
    stride: usize,
    seen: usize,
    last: Option<R>,
}

impl<R: Record> Decimator<R> {
    fn new() -> Self {
        Self {
            kept: Vec::new(),
            stride: 1,
            seen: 0,
            last: None,
        }
    }
    fn push(&mut self, s: &R) {
        if self.seen.is_multiple_of(self.stride) {
            if self.kept.len() == PLOT_SAMPLES {
                // keep every other one and double the stride
                let mut i = 0;
                self.kept.retain(|_| {
                    i += 1;
                    i % 2 == 1
                });
                self.stride *= 2;
            }
            if self.seen.is_multiple_of(self.stride) {
                self.kept.push(*s);
            }
        }
        self.seen += 1;
        self.last = Some(*s);
    }
    /// The kept samples, ending with the last one seen.
    fn finish(mut self) -> Vec<R> {
        if let Some(l) = self.last
            && self.kept.last().is_none_or(|k| k.t() != l.t())
        {
            self.kept.push(l);
        }
        self.kept
    }
}

/// A progress bar on stderr, shown only on a terminal and only once a run has taken a while.
struct Progress {
    bar: indicatif::ProgressBar,
    start: Instant,
    horizon: f64,
    shown: bool,
    terminal: bool,
    after: Duration,
}

impl Progress {
    fn new(horizon: f64) -> Self {
        let bar = indicatif::ProgressBar::hidden();
        bar.set_length(1000);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{bar:40} {percent:>3}% simulated, {elapsed} elapsed, about {eta} left",
        ) {
            bar.set_style(style);
        }
        Self {
            bar,
            start: Instant::now(),
            horizon,
            shown: false,
            terminal: std::io::stderr().is_terminal(),
            after: std::env::var("KIRCHHOFF_PROGRESS_AFTER_MS")
                .ok()
                .and_then(|v| v.parse().ok())
                .map_or(PROGRESS_AFTER, Duration::from_millis),
        }
    }
    fn update(&mut self, t: f64) {
        if !self.terminal {
            return;
        }
        if !self.shown && self.start.elapsed() >= self.after {
            self.bar
                .set_draw_target(indicatif::ProgressDrawTarget::stderr());
            self.shown = true;
        }
        self.bar
            .set_position((1000.0 * t / self.horizon).clamp(0.0, 1000.0) as u64);
    }
    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// What the summary and the size check need to know of a built run.
pub struct RunInfo {
    /// Samples a complete run records.
    pub expected_samples: usize,
    /// Fixed steps, or `None` for the error-controlled method.
    pub steps: Option<(usize, f64)>,
    /// What the theorem leaves out of this run, when it does not cover it.
    pub outside: &'static str,
    /// The thrusters' bounds, for a vehicle flown through thrusters.
    pub thrust_bounds: Option<(Vec<f64>, Vec<f64>)>,
}

/// A time (s) with the digits that matter ([`Seconds`]).
pub fn seconds(t: f64) -> String {
    Seconds(t).to_string()
}

/// Refuses limits that would switch the guards off (NaN compares false with every size).
pub fn check_limits(output: &OutputArgs, max_steps: Option<f64>) -> Result<(), RunError> {
    let limits = [
        ("--max-output-mb", Some(output.max_output_mb)),
        ("--max-steps", max_steps),
    ];
    for (flag, v) in limits.into_iter().filter_map(|(f, v)| Some((f, v?))) {
        if !(v.is_finite() && v >= 0.0) {
            return Err(RunError::new(
                Code::Invalid,
                format!("{flag} {v}: a limit must be a finite number, at least 0"),
            ));
        }
    }
    Ok(())
}

/// Refuses runs whose output would be unreasonably large before they start.
fn check_size<R: Record>(info: &RunInfo, args: &RunArgs) -> Result<(), RunError> {
    check_limits(&args.output, Some(args.max_steps))?;
    let rows = info.expected_samples as u64;
    let bytes = rows * (R::header().len() * MAX_FIELD) as u64;
    if bytes as f64 > args.output.max_output_mb * 1e6 {
        return Err(RunError::new(
            Code::Invalid,
            format!(
                "the run would write {rows} rows, up to {:.0} MB of CSV, more than --max-output-mb \
                 {}; raise it, or write fewer rows with --output-every",
                bytes as f64 / 1e6,
                args.output.max_output_mb
            ),
        ));
    }
    // the error control's steps are not known in advance
    let steps = info.steps.map_or(0.0, |(n, _)| n as f64);
    if steps > args.max_steps {
        return Err(RunError::new(
            Code::Invalid,
            format!(
                "the run would take {steps:e} steps, more than --max-steps {:e}",
                args.max_steps
            ),
        ));
    }
    Ok(())
}

type Outcome<X> = Result<(X, Option<AdaptiveStats>), IntegrationError>;

/// Runs the simulation described by the flags.
pub fn run(args: &RunArgs) -> Result<(), RunError> {
    let scenario = scenario(&args.scenario).map_err(|e| RunError::new(Code::Invalid, e))?;
    run_scenario(args, &scenario)
}

/// Simulates a given scenario and writes it (the output flags of `args` apply).
pub fn run_scenario(args: &RunArgs, scenario: &AnyScenario) -> Result<(), RunError> {
    let invalid = |e: kirchhoff_dynamics::validation::ParameterError| {
        RunError::new(Code::Invalid, format!("invalid configuration: {e}"))
    };
    // the same for either kind of run
    macro_rules! launch {
        ($built:expr) => {{
            let run = $built.map_err(invalid)?;
            let info = RunInfo {
                expected_samples: run.expected_samples(),
                steps: run
                    .adaptive
                    .is_none()
                    .then(|| (run.settings.steps(), run.settings.step())),
                outside: "it has damping, current, a disturbance or weight and buoyancy the \
                          controller does not model",
                thrust_bounds: None,
            };
            execute(args, scenario, &info, |record| {
                run.simulate(record).map(|(_, st)| ((), st))
            })
        }};
    }
    match scenario {
        AnyScenario::Helix(s) => launch!(s.build()),
        AnyScenario::Planar(s) => launch!(s.build()),
        AnyScenario::Realistic(s) => {
            let run = s.build().map_err(invalid)?;
            let (lo, hi) = run.thrusters.bounds();
            let info = RunInfo {
                expected_samples: run.expected_samples(),
                steps: Some((
                    run.samples * run.settings.substeps,
                    run.settings.period() / run.settings.substeps as f64,
                )),
                outside: "thruster saturation and lag, sampled-data control, measurement noise and \
                          delay, re-anchoring of the origin, and the damping and current the \
                          controller does not model are all outside it; what follows is measured",
                thrust_bounds: Some((lo.to_vec(), hi.to_vec())),
            };
            execute(args, scenario, &info, |record| {
                run.simulate(|s| record(s).is_break()).map(|_| ((), None))
            })
        }
    }
}

/// Streams a run of any vehicle into the staged output folder, then writes the plots, the
/// manifest and the summary.
fn execute<R: Record + plots::Plotted>(
    args: &RunArgs,
    scenario: &AnyScenario,
    info: &RunInfo,
    simulate: impl FnOnce(&mut dyn FnMut(&R) -> ControlFlow<()>) -> Outcome<()>,
) -> Result<(), RunError> {
    check_size::<R>(info, args)?;
    let out = args
        .output
        .out
        .clone()
        .unwrap_or_else(|| Path::new(DEFAULT_OUT_PARENT).join(scenario.name()));
    let staging = Staging::prepare(&out)?;

    let csv_path = staging.path("trajectory.csv");
    let file = File::create(&csv_path).map_err(|e| io_err("create", &csv_path, e))?;
    let mut csv = BufWriter::with_capacity(1 << 16, file);
    writeln!(csv, "{}", R::header().join(",")).map_err(|e| io_err("write", &csv_path, e))?;
    let mut write_error = None;
    let mut summary = Summary::<R>::new();
    let mut decimated = Decimator::<R>::new();
    let horizon = scenario.integrator().horizon;
    let mut progress = Progress::new(horizon);
    let t0 = Instant::now();
    let mut buf = Vec::new();
    let result = simulate(&mut |s: &R| {
        if let Err(e) = s.row(&mut buf, &mut csv) {
            write_error = Some(e);
            return ControlFlow::Break(());
        }
        summary.push(s);
        decimated.push(s);
        progress.update(s.t());
        ControlFlow::Continue(())
    });
    let wall = t0.elapsed();
    progress.finish();
    if let Some(e) = write_error {
        return Err(io_err("write", &csv_path, e));
    }
    csv.flush().map_err(|e| io_err("write", &csv_path, e))?;
    csv.into_inner()
        .map_err(|e| io_err("write", &csv_path, e.error()))?
        .sync_all()
        .map_err(|e| io_err("write", &csv_path, e))?;
    let (stats, stopped) = match result {
        Ok((_, stats)) => (stats, None),
        Err(e) => (None, Some(e)),
    };
    // nothing was integrated: the initial state itself overflows f64 (an initial error, a
    // momentum or a reference too large to represent), which no step would change; refused
    // like any invalid input, and nothing is written
    if let Some(why) = stopped
        .as_ref()
        .and_then(|e| kirchhoff_sim::report::unrepresentable_start(e, summary.samples))
    {
        return Err(RunError::new(Code::Invalid, why));
    }

    let mut files = vec!["trajectory.csv".to_string(), "manifest.json".to_string()];
    let plotted = decimated.finish();
    if !args.output.no_plots && plotted.len() >= 2 {
        files.extend(
            plots::all(&staging.temp, &plotted, info.thrust_bounds.as_ref())
                .map_err(|e| RunError::new(Code::Io, e))?,
        );
    }
    let status = match &stopped {
        None => Status::Complete,
        Some(e) => Status::Incomplete {
            t: summary.last.map_or(0.0, |s| s.t()),
            reason: e.to_string(),
        },
    };
    let report = RunReport::new(
        scenario,
        &summary,
        stopped.as_ref().map(|e| e as &dyn std::fmt::Display),
    );
    let mut manifest = Manifest::new(scenario, status, files);
    manifest.certificate = report.certificate;
    let manifest_path = staging.path("manifest.json");
    let text = serde_json::to_string_pretty(&manifest)
        .map_err(|e| io_err("serialise", &manifest_path, e))?;
    std::fs::write(&manifest_path, text).map_err(|e| io_err("write", &manifest_path, e))?;

    // the summary is printed before the results are moved into place: when stdout cannot take
    // it, nothing is replaced and the exit code (3) says the previous results are intact
    let text = summary_text(info, &report, &manifest.files, stats, wall, &out);
    if let Err(e) = print_stdout(&text) {
        return Err(RunError::new(
            e.code,
            format!(
                "{}; nothing was moved into {}, which keeps its previous contents{}",
                e.message,
                out.display(),
                match &stopped {
                    Some(why) => format!(" (the run had also stopped early: {why})"),
                    None => String::new(),
                }
            ),
        ));
    }
    staging.commit()?;
    match stopped {
        None => Ok(()),
        Some(e) => Err(RunError::new(
            Code::Stopped,
            format!(
                "the simulation stopped: {e}; the {} samples up to t = {} s are in {}, marked \
                 incomplete in its manifest{}",
                summary.samples,
                seconds(summary.last.map_or(0.0, |s| s.t())),
                out.display(),
                advice(&e, scenario, report.theorem_covers)
            ),
        )),
    }
}

/// What to do about a run that stopped, from what stopped it and how it was integrated.
fn advice(e: &IntegrationError, scenario: &AnyScenario, covered: bool) -> String {
    let method = scenario.integrator().method;
    let realistic = matches!(scenario, AnyScenario::Realistic(_));
    match e {
        IntegrationError::ReferenceNonFinite { .. } => {
            ". The reference overflows f64: make its parameters (the helix or figure-eight, \
             the inertia) smaller"
                .into()
        }
        IntegrationError::StepTooSmall { .. } => ". Raise --rtol or --atol (the tolerances may \
             be below what f64 can meet), or integrate with --method rkmk4 and a small --step"
            .into(),
        IntegrationError::NonFinite { .. } | IntegrationError::Diverged { .. } if covered => {
            match method {
                Method::Rkmk4 => ". The plant is the ideal one the theorem covers, so the exact \
                     closed loop cannot diverge: the integrator did; a smaller --step (or \
                     --method rkmk45) integrates it"
                    .into(),
                Method::Rkmk45 => ". The plant is the ideal one the theorem covers, so the exact \
                     closed loop cannot diverge: the integrator did; smaller --rtol and --atol \
                     integrate it"
                    .into(),
            }
        }
        IntegrationError::NonFinite { .. } | IntegrationError::Diverged { .. } if realistic => {
            ". The theorem does not cover this vehicle (thruster limits and lag, sampling, noise, \
             the damping and current the controller does not model); the trajectory, the thrusts \
             and L_E in the output show where it left the path"
                .into()
        }
        IntegrationError::NonFinite { .. } | IntegrationError::Diverged { .. } => ". The \
             theorem does not cover this plant (its damping, current or disturbance is unknown \
             to the controller); a smaller --step tells the integrator's part from the plant's"
            .into(),
        IntegrationError::Stopped { .. } => String::new(),
    }
}

/// `rise` as a percentage of `from`, or as a multiple when it is more than ten times it.
fn relative(rise: f64, from: f64) -> String {
    let r = rise / from.max(f64::MIN_POSITIVE);
    let percent = 100.0 * r;
    if percent < 0.1 {
        format!("{percent:.2e} %")
    } else if percent < 10.0 {
        // three significant digits: a rise of 0.11 % is not "0 %"
        format!("{percent:.2} %")
    } else if percent < 100.0 {
        format!("{:.1} %", percent)
    } else if r < 10.0 {
        format!("{percent:.0} %")
    } else {
        format!("{r:.1e} times it")
    }
}

/// One decimal below a million, scientific above.
fn number(v: f64) -> String {
    if v.abs() < 1e6 {
        format!("{v:.1}")
    } else {
        format!("{v:.2e}")
    }
}

/// The summary's certificate line: what `L(0)` against `c*` guarantees for this run, under the
/// hypotheses that hold for it (`docs/math.md`, section 13).
pub fn certificate_line(c: &Certificate) -> String {
    let head = format!(
        "  certified set         L(0) = {:.3e} {} c* = {:.3e}: ",
        c.initial,
        if c.inside() { "<" } else { ">=" },
        c.level
    );
    let body = match (
        c.inside(),
        c.hypotheses.unwrap_or(Hypotheses::OutsideTheorem),
    ) {
        (false, _) => {
            "the initial state is outside {L < c*}; convergence is measured, not certified"
        }
        (true, Hypotheses::Hold) => {
            "the initial state is inside {L < c*}, and the theorem's \
             hypotheses hold for this run (the plant is the controller's model; the body-frame \
             law, or a bounded lever arm |x_d|): the theorem certifies convergence"
        }
        (true, Hypotheses::UnboundedLeverArm) => {
            "inside {L < c*}; guaranteed: L non-increasing, \
             {L <= L(0)} invariant; convergence NOT certified: the paper's law needs a bounded \
             lever arm |x_d|, and this helix climbs (docs/errata.md, \"The lever arm and \
             convergence\"; controller.frame = \"body\" needs no bound)"
        }
        (true, Hypotheses::OutsideTheorem) => {
            "the initial state is inside {L < c*} of the model \
             the controller is designed for; this run is outside the theorem, so nothing is \
             certified"
        }
    };
    head + body
}

/// The summary a run prints: its [`RunReport`], and how it was integrated and written.
fn summary_text(
    info: &RunInfo,
    r: &RunReport,
    files: &[String],
    stats: Option<AdaptiveStats>,
    wall: Duration,
    out: &Path,
) -> String {
    let mut text = String::new();
    let last_t = r.t_last.unwrap_or(0.0);
    let _ = match &r.stopped {
        None => writeln!(
            text,
            "Kirchhoff: {} ({} samples, {} s simulated)",
            r.title,
            r.samples,
            seconds(r.horizon)
        ),
        Some(e) => writeln!(
            text,
            "Kirchhoff: {}: STOPPED at t = {} s of {} s ({} samples): {e}",
            r.title,
            seconds(last_t),
            seconds(r.horizon),
            r.samples
        ),
    };
    let which = if r.stopped.is_none() {
        "final".to_string()
    } else {
        format!("last (t = {} s)", seconds(last_t))
    };
    if let (Some(l0), Some(l1), Some(pos), Some(att), Some(mom)) = (
        r.lyapunov_first,
        r.lyapunov_last,
        r.final_position_error,
        r.final_attitude_error,
        r.final_momentum_error,
    ) {
        let _ = writeln!(text, "  {which} position error  {pos:.3e} m");
        let _ = writeln!(text, "  {which} attitude error  {att:.3e} rad");
        let _ = writeln!(text, "  {which} momentum error  {mom:.3e}");
        let change = if l1 <= l0 {
            format!(
                "{:.1} orders of magnitude",
                (l0 / l1.max(f64::MIN_POSITIVE)).log10()
            )
        } else {
            format!(
                "up {:.1} orders of magnitude",
                (l1 / l0.max(f64::MIN_POSITIVE)).log10()
            )
        };
        let _ = writeln!(
            text,
            "  Lyapunov function     {l0:.3e} -> {l1:.3e} ({change})"
        );
        if let Some(c) = &r.certificate {
            let _ = writeln!(text, "{}", certificate_line(c));
        }
    }
    let pairs = r.samples.saturating_sub(1);
    let covered = r.theorem_covers;
    // where no proof covers the run, the line reports what was measured, not a guarantee
    let label = if covered {
        "L non-increasing      "
    } else {
        "L along the run       measured (not guaranteed): "
    };
    let _ = match (r.largest_rise, r.first_rise) {
        (Some(largest), Some(first)) => writeln!(
            text,
            "  {label}{}rose between {} of the {pairs} consecutive sample pairs (beyond \
             {RISE_TOLERANCE:.0e} of the larger value), the first at t = {} s from {:.2e}; the \
             largest rise {:.1e} (from {:.2e}, {}) at t = {} s",
            if covered { "NO: " } else { "" },
            r.lyapunov_rises,
            seconds(first.t),
            first.from,
            largest.rise,
            largest.from,
            relative(largest.rise, largest.from),
            seconds(largest.t)
        ),
        _ => writeln!(
            text,
            "  {label}{}no rise between any of the {pairs} consecutive sample pairs (tolerance \
             {RISE_TOLERANCE:.0e} of the larger value)",
            if covered { "yes: " } else { "" }
        ),
    };
    let _ = if covered {
        writeln!(
            text,
            "  theorem               covers this plant (the model the controller assumes, with any \
             weight and buoyancy compensated): L is non-increasing along the exact flow"
        )
    } else {
        writeln!(
            text,
            "  theorem               does not cover this run: {}",
            info.outside
        )
    };
    if let Some((lo, hi)) = &info.thrust_bounds {
        if let Some((sat, all)) = r.saturation {
            let period = last_t / all.saturating_sub(1).max(1) as f64;
            let _ = writeln!(
                text,
                "  time in saturation    {:.2} s: the allocation hit a thruster's bound at {sat} \
                 of the {all} control samples",
                sat as f64 * period
            );
        }
        let _ = write!(text, "  peak thrust / bound   ");
        for (i, (p, (l, h))) in r.peak_thrust.iter().zip(lo.iter().zip(hi)).enumerate() {
            let _ = write!(
                text,
                " T{}={:.1}..{:.1} of {l:.1}..{h:.1}",
                i + 1,
                p[0],
                p[1]
            );
        }
        let _ = writeln!(text);
    }
    let _ = write!(text, "  peak |wrench| / limit ");
    for name in &r.wrench_names {
        let _ = write!(
            text,
            " {name}={}/{:.1}",
            number(r.peak_wrench[name]),
            r.wrench_limits[name]
        );
    }
    let _ = writeln!(text);
    let _ = match (stats, info.steps) {
        (Some(st), _) => writeln!(
            text,
            "  integrator            RKMK 5(4), {} steps ({} rejected), {} evaluations, steps {:.1e}..{:.1e} s",
            st.accepted, st.rejected, st.evaluations, st.smallest_step, st.largest_step
        ),
        (None, None) => writeln!(text, "  integrator            RKMK 5(4)"),
        (None, Some((steps, step))) => writeln!(
            text,
            "  integrator            RKMK4, {steps} steps of {} s",
            seconds(step)
        ),
    };
    let _ = writeln!(
        text,
        "  wall time             {:.1} ms (simulation, streaming the CSV)",
        wall.as_secs_f64() * 1e3
    );
    let _ = writeln!(
        text,
        "  wrote {}: {}{}",
        out.display(),
        files.join(", "),
        if r.stopped.is_some() {
            " (incomplete)"
        } else {
            ""
        }
    );
    text
}
