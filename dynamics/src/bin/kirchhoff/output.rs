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

use crate::config::{DEFAULT_OUT, RunArgs, scenario};
use crate::plots;
use kirchhoff_dynamics::config::{Manifest, Status};
use kirchhoff_dynamics::scenario::{Run, SE3Sample};
use kirchhoff_dynamics::sim::IntegrationError;
use kirchhoff_dynamics::vehicle::WRENCH_LIMITS;
use kirchhoff_lie::LieGroup;
use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, IsTerminal, Write};
use std::ops::ControlFlow;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The exit code of each kind of failure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Code {
    /// The run stopped before its horizon; what it computed was written, marked incomplete.
    Stopped = 1,
    /// Invalid arguments or configuration: nothing written.
    Invalid = 2,
    /// The output could not be written: the previous results are intact.
    Io = 3,
    /// Another run holds the output folder's lock.
    Busy = 4,
}

/// A failed run: what to print and the exit code.
#[derive(Debug)]
pub struct RunError {
    /// The exit code.
    pub code: Code,
    /// The message for stderr.
    pub message: String,
}

impl RunError {
    /// An error with its code.
    pub fn new(code: Code, message: impl Into<String>) -> Self {
        Self {
            code,
            message: message.into(),
        }
    }
}

/// Prints to stdout, reporting a closed or full stdout as an error instead of panicking.
pub fn print_stdout(text: &str) -> Result<(), RunError> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| RunError::new(Code::Io, format!("cannot write to stdout: {e}")))
}

/// The number of CSV columns.
const COLUMNS: usize = 1 + 9 + 3 + 3 + 3 + 9 + 3 + 3 + 3 + 3 + 3 + 1;
/// The longest value `{:e}` prints for an f64 (`-2.2250738585072014e-308`), and a comma.
const MAX_FIELD: usize = 25;
/// At most this many samples are kept for the plots (decimated evenly; the rest stream to CSV).
const PLOT_SAMPLES: usize = 4000;
/// A progress bar appears on a terminal once a run has taken this long.
const PROGRESS_AFTER: Duration = Duration::from_secs(2);
/// Two consecutive samples count as a rise of `L` when the second exceeds the first by more
/// than this fraction of the larger.
pub const RISE_TOLERANCE: f64 = 1e-12;

/// The CSV header: `t, R11..R33, x1..x3, pi1..pi3, p1..p3, Rd11..Rd33, xd1..xd3, pid1..pid3,
/// pd1..pd3, tau1..tau3, f1..f3, L` (`Rij` is row i, column j).
pub fn header() -> String {
    let mut h = vec!["t".to_string()];
    let m = |p: &'static str| (1..=3).flat_map(move |i| (1..=3).map(move |j| format!("{p}{i}{j}")));
    let v = |p: &'static str| (1..=3).map(move |i| format!("{p}{i}"));
    h.extend(m("R"));
    h.extend(v("x"));
    h.extend(v("pi"));
    h.extend(v("p"));
    h.extend(m("Rd"));
    h.extend(v("xd"));
    h.extend(v("pid"));
    h.extend(v("pd"));
    h.extend(v("tau"));
    h.extend(v("f"));
    h.push("L".into());
    debug_assert_eq!(h.len(), COLUMNS);
    h.join(",")
}

/// Writes one CSV row.
fn row(s: &SE3Sample, out: &mut impl Write) -> std::io::Result<()> {
    let mut vals = [0.0; COLUMNS];
    vals[0] = s.t;
    let mut k = 1;
    let mut put = |v: f64| {
        vals[k] = v;
        k += 1;
    };
    for (q, p) in [(&s.x.q, &s.x.p), (&s.desired.q, &s.desired.p)] {
        let r = q.rotation.matrix();
        for i in 0..3 {
            for j in 0..3 {
                put(r[(i, j)]);
            }
        }
        q.translation.iter().for_each(|v| put(*v));
        p.0.iter().for_each(|v| put(*v));
    }
    s.wrench.0.iter().for_each(|v| put(*v));
    put(s.lyapunov);
    for (i, v) in vals.iter().enumerate() {
        if i > 0 {
            out.write_all(b",")?;
        }
        write!(out, "{v:e}")?;
    }
    out.write_all(b"\n")
}

/// Keeps at most about [`PLOT_SAMPLES`] evenly spaced samples of a stream, and the last one.
pub struct Decimator {
    kept: Vec<SE3Sample>,
    stride: usize,
    seen: usize,
    last: Option<SE3Sample>,
}

impl Decimator {
    fn new() -> Self {
        Self {
            kept: Vec::new(),
            stride: 1,
            seen: 0,
            last: None,
        }
    }
    fn push(&mut self, s: &SE3Sample) {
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
    fn finish(mut self) -> Vec<SE3Sample> {
        if let Some(l) = self.last
            && self.kept.last().is_none_or(|k| k.t != l.t)
        {
            self.kept.push(l);
        }
        self.kept
    }
}

/// The summary's numbers, accumulated sample by sample.
pub struct Summary {
    /// Samples seen.
    pub samples: usize,
    /// The first sample.
    pub first: Option<SE3Sample>,
    /// The last sample.
    pub last: Option<SE3Sample>,
    /// Consecutive pairs where `L` rose by more than [`RISE_TOLERANCE`] of the larger.
    pub rises: usize,
    /// The largest such rise: `(L_{k+1} - L_k, L_k, t_{k+1})`.
    pub largest_rise: Option<(f64, f64, f64)>,
    /// The first such rise: `(L_k, t_{k+1})`.
    pub first_rise: Option<(f64, f64)>,
    /// Peak `|wrench|` per component.
    pub peak: [f64; 6],
}

impl Summary {
    fn new() -> Self {
        Self {
            samples: 0,
            first: None,
            last: None,
            rises: 0,
            largest_rise: None,
            first_rise: None,
            peak: [0.0; 6],
        }
    }
    fn push(&mut self, s: &SE3Sample) {
        if let Some(prev) = &self.last {
            let (a, b) = (prev.lyapunov, s.lyapunov);
            if b - a > RISE_TOLERANCE * a.max(b) {
                self.rises += 1;
                if self.first_rise.is_none() {
                    self.first_rise = Some((a, s.t));
                }
                if self.largest_rise.is_none_or(|(r, _, _)| b - a > r) {
                    self.largest_rise = Some((b - a, a, s.t));
                }
            }
        }
        for (k, p) in self.peak.iter_mut().enumerate() {
            *p = p.max(s.wrench.get(k).abs());
        }
        if self.first.is_none() {
            self.first = Some(*s);
        }
        self.last = Some(*s);
        self.samples += 1;
    }
}

/// Position, attitude and momentum errors of a sample.
pub fn errors(s: &SE3Sample) -> (f64, f64, f64) {
    (
        (s.x.q.translation - s.desired.q.translation).norm(),
        s.desired
            .q
            .rotation
            .inverse()
            .compose(&s.x.q.rotation)
            .log()
            .0
            .norm(),
        (s.x.p - s.desired.p).0.norm(),
    )
}

/// The output folder, written through a temporary folder beside it.
struct Staging {
    target: PathBuf,
    temp: PathBuf,
    /// Held for the whole run; the system releases it when the process ends.
    _lock: File,
    committed: bool,
}

fn io_err(what: &str, path: &Path, e: impl std::fmt::Display) -> RunError {
    RunError::new(Code::Io, format!("cannot {what} {}: {e}", path.display()))
}

impl Staging {
    /// Locks the folder, checks that it may be replaced, and creates the temporary folder.
    fn prepare(target: &Path) -> Result<Self, RunError> {
        let name = target
            .file_name()
            .and_then(|n| n.to_str())
            .filter(|n| *n != "." && *n != "..")
            .ok_or_else(|| {
                RunError::new(
                    Code::Invalid,
                    format!("--out {} does not name a folder", target.display()),
                )
            })?
            .to_string();
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent).map_err(|e| io_err("create", &parent, e))?;
        let lock_path = parent.join(format!(".{name}.lock"));
        let lock = File::options()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&lock_path)
            .map_err(|e| io_err("open the lock", &lock_path, e))?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                return Err(RunError::new(
                    Code::Busy,
                    format!(
                        "another run is writing {} (it holds {}); wait for it or choose another --out",
                        target.display(),
                        lock_path.display()
                    ),
                ));
            }
            Err(std::fs::TryLockError::Error(e)) => {
                return Err(io_err("lock", &lock_path, e));
            }
        }
        check_replaceable(target)?;
        let temp = parent.join(format!(".{name}.tmp-{}", std::process::id()));
        if temp.exists() {
            std::fs::remove_dir_all(&temp).map_err(|e| io_err("remove", &temp, e))?;
        }
        std::fs::create_dir(&temp).map_err(|e| io_err("create", &temp, e))?;
        Ok(Self {
            target: target.to_path_buf(),
            temp,
            _lock: lock,
            committed: false,
        })
    }

    fn path(&self, file: &str) -> PathBuf {
        self.temp.join(file)
    }

    /// Moves the complete temporary folder into place.
    fn commit(mut self) -> Result<(), RunError> {
        if self.target.exists() {
            exchange(&self.temp, &self.target)
                .map_err(|e| io_err("move the new results into", &self.target, e))?;
            // the temporary path now holds the previous results
            let _ = std::fs::remove_dir_all(&self.temp);
        } else {
            std::fs::rename(&self.temp, &self.target)
                .map_err(|e| io_err("move the new results into", &self.target, e))?;
        }
        self.committed = true;
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.temp);
        }
    }
}

/// Swaps two folders atomically (Linux `renameat2(RENAME_EXCHANGE)`); where the system cannot,
/// moves the old one aside first (a crash in between leaves it as `.NAME.old-PID`).
fn exchange(new: &Path, target: &Path) -> std::io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use rustix::fs::{CWD, RenameFlags, renameat_with};
        match renameat_with(CWD, new, CWD, target, RenameFlags::EXCHANGE) {
            Ok(()) => return Ok(()),
            Err(e) if e == rustix::io::Errno::INVAL || e == rustix::io::Errno::NOSYS => {}
            Err(e) => return Err(e.into()),
        }
    }
    let old = new.with_extension("old");
    std::fs::rename(target, &old)?;
    if let Err(e) = std::fs::rename(new, target) {
        let _ = std::fs::rename(&old, target);
        return Err(e);
    }
    std::fs::rename(&old, new)
}

/// An existing output folder may be replaced only if it is empty or was written by kirchhoff.
fn check_replaceable(target: &Path) -> Result<(), RunError> {
    let Ok(meta) = std::fs::symlink_metadata(target) else {
        return Ok(());
    };
    let refuse = |why: &str| {
        Err(RunError::new(
            Code::Invalid,
            format!(
                "refusing to replace {}: {why}; choose another --out or remove it",
                target.display()
            ),
        ))
    };
    if !meta.is_dir() {
        return refuse("it is not a folder");
    }
    let empty = std::fs::read_dir(target)
        .map_err(|e| io_err("read", target, e))?
        .next()
        .is_none();
    if empty {
        return Ok(());
    }
    let manifest = std::fs::read_to_string(target.join("manifest.json")).unwrap_or_default();
    match serde_json::from_str::<serde_json::Value>(&manifest) {
        Ok(v)
            if v["generator"]
                .as_str()
                .is_some_and(|g| g.starts_with("kirchhoff ")) =>
        {
            Ok(())
        }
        _ => refuse("it is not the output of a kirchhoff run (no kirchhoff manifest.json)"),
    }
}

/// A progress bar on stderr, shown only on a terminal and only once a run has taken a while.
struct Progress {
    bar: indicatif::ProgressBar,
    start: Instant,
    horizon: f64,
    shown: bool,
    terminal: bool,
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
        }
    }
    fn update(&mut self, t: f64) {
        if !self.terminal {
            return;
        }
        if !self.shown && self.start.elapsed() >= PROGRESS_AFTER {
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

/// Refuses runs whose output would be unreasonably large before they start.
fn check_size(run: &Run, args: &RunArgs) -> Result<(u64, u64), RunError> {
    let rows = run.expected_samples() as u64;
    let bytes = rows * (COLUMNS * MAX_FIELD) as u64;
    let steps = match &run.adaptive {
        None => run.settings.steps() as f64,
        // the error control's steps are not known in advance
        Some(_) => 0.0,
    };
    if bytes as f64 > args.max_output_mb * 1e6 {
        return Err(RunError::new(
            Code::Invalid,
            format!(
                "the run would write {rows} rows, up to {:.0} MB of CSV, more than --max-output-mb \
                 {}; raise it, or write fewer rows with --output-every",
                bytes as f64 / 1e6,
                args.max_output_mb
            ),
        ));
    }
    if steps > args.max_steps {
        return Err(RunError::new(
            Code::Invalid,
            format!(
                "the run would take {steps:e} steps, more than --max-steps {:e}",
                args.max_steps
            ),
        ));
    }
    Ok((rows, bytes))
}

/// Runs the simulation described by the flags.
pub fn run(args: &RunArgs) -> Result<(), RunError> {
    let scenario = scenario(args).map_err(|e| RunError::new(Code::Invalid, e))?;
    let run = scenario
        .build()
        .map_err(|e| RunError::new(Code::Invalid, format!("invalid configuration: {e}")))?;
    check_size(&run, args)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(DEFAULT_OUT));
    let staging = Staging::prepare(&out)?;

    let csv_path = staging.path("trajectory.csv");
    let file = File::create(&csv_path).map_err(|e| io_err("create", &csv_path, e))?;
    let mut csv = BufWriter::with_capacity(1 << 16, file);
    writeln!(csv, "{}", header()).map_err(|e| io_err("write", &csv_path, e))?;
    let mut write_error = None;
    let mut summary = Summary::new();
    let mut decimated = Decimator::new();
    let mut progress = Progress::new(scenario.integrator.horizon);
    let t0 = Instant::now();
    let result = run.simulate(|s| {
        if let Err(e) = row(s, &mut csv) {
            write_error = Some(e);
            return ControlFlow::Break(());
        }
        summary.push(s);
        decimated.push(s);
        progress.update(s.t);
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

    let mut files = vec!["trajectory.csv".to_string(), "manifest.json".to_string()];
    let plotted = decimated.finish();
    if !args.no_plots && plotted.len() >= 2 {
        files.extend(
            plots::all(&staging.temp, &plotted, &WRENCH_LIMITS)
                .map_err(|e| RunError::new(Code::Io, e))?,
        );
    }
    let manifest = Manifest {
        generator: format!("kirchhoff {}", env!("CARGO_PKG_VERSION")),
        status: match &stopped {
            None => Status::Complete,
            Some(e) => Status::Incomplete {
                t: summary.last.map_or(0.0, |s| s.t),
                reason: e.to_string(),
            },
        },
        scenario,
        files,
    };
    let manifest_path = staging.path("manifest.json");
    let text = serde_json::to_string_pretty(&manifest)
        .map_err(|e| io_err("serialise", &manifest_path, e))?;
    std::fs::write(&manifest_path, text).map_err(|e| io_err("write", &manifest_path, e))?;
    staging.commit()?;

    let text = summary_text(&run, &summary, &manifest, stats, stopped, wall, &out);
    print_stdout(&text).map_err(|e| {
        RunError::new(
            e.code,
            format!(
                "{} (the results were written to {})",
                e.message,
                out.display()
            ),
        )
    })?;
    match stopped {
        None => Ok(()),
        Some(e) => Err(RunError::new(
            Code::Stopped,
            format!(
                "the simulation stopped: {e}; the {} samples up to t = {} s are in {}, marked \
                 incomplete in its manifest{}",
                summary.samples,
                summary.last.map_or(0.0, |s| s.t),
                out.display(),
                if covered_by_theorem(&run) {
                    ". The plant is the ideal one the theorem covers, so the exact closed loop \
                     cannot diverge: the integrator did; a smaller --step (or --method rkmk45) \
                     integrates it"
                } else {
                    ""
                }
            ),
        )),
    }
}

/// Whether the theorem's guarantee (`L̇_E = -U_Eᵀ K_d U_E ≤ 0`) covers the simulated plant.
fn covered_by_theorem(run: &Run) -> bool {
    run.plant.terms.is_none()
}

/// `rise` as a percentage of `from`, or as a multiple when it is more than ten times it.
fn relative(rise: f64, from: f64) -> String {
    let r = rise / from.max(f64::MIN_POSITIVE);
    if r < 10.0 {
        format!("{:.0} %", 100.0 * r)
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

fn summary_text(
    run: &Run,
    s: &Summary,
    manifest: &Manifest,
    stats: Option<kirchhoff_dynamics::sim::AdaptiveStats>,
    stopped: Option<IntegrationError>,
    wall: Duration,
    out: &Path,
) -> String {
    let horizon = manifest.scenario.integrator.horizon;
    let mut text = String::new();
    let last_t = s.last.map_or(0.0, |l| l.t);
    let _ = match &stopped {
        None => writeln!(
            text,
            "Kirchhoff: BlueROV2 Heavy tracking a helix ({} samples, {} s simulated)",
            s.samples, horizon
        ),
        Some(e) => writeln!(
            text,
            "Kirchhoff: BlueROV2 Heavy tracking a helix: STOPPED at t = {} s of {horizon} s \
             ({} samples): {e}",
            e.time(),
            s.samples
        ),
    };
    let which = if stopped.is_none() {
        "final".to_string()
    } else {
        format!("last (t = {last_t} s)")
    };
    if let (Some(first), Some(last)) = (&s.first, &s.last) {
        let (pos, att, mom) = errors(last);
        let _ = writeln!(text, "  {which} position error  {pos:.3e} m");
        let _ = writeln!(text, "  {which} attitude error  {att:.3e} rad");
        let _ = writeln!(text, "  {which} momentum error  {mom:.3e}");
        let (l0, l1) = (first.lyapunov, last.lyapunov);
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
    }
    let pairs = s.samples.saturating_sub(1);
    let _ = match s.largest_rise {
        None => writeln!(
            text,
            "  L non-increasing      yes: no rise between any of the {pairs} consecutive sample \
             pairs (tolerance {RISE_TOLERANCE:.0e} of the larger value)"
        ),
        Some((rise, from, t)) => writeln!(
            text,
            "  L non-increasing      NO: rose between {} of the {pairs} consecutive sample pairs \
             (beyond {RISE_TOLERANCE:.0e} of the larger value), the first at t = {} s from \
             {:.2e}; the largest rise {rise:.1e} (from {from:.2e}, {}) at t = {t} s",
            s.rises,
            s.first_rise.map_or(0.0, |f| f.1),
            s.first_rise.map_or(0.0, |f| f.0),
            relative(rise, from)
        ),
    };
    let _ = if covered_by_theorem(run) {
        writeln!(
            text,
            "  theorem               covers this plant (ideal fluid, as the controller assumes): \
             L_E is non-increasing along the exact flow"
        )
    } else {
        writeln!(
            text,
            "  theorem               does not cover this plant: it has damping, current or a \
             disturbance the controller does not model"
        )
    };
    let names = ["tau1", "tau2", "tau3", "f1", "f2", "f3"];
    let _ = write!(text, "  peak |wrench| / limit ");
    for k in 0..6 {
        let _ = write!(
            text,
            " {}={}/{:.1}",
            names[k],
            number(s.peak[k]),
            WRENCH_LIMITS[k]
        );
    }
    let _ = writeln!(text);
    let _ = match (stats, &run.adaptive) {
        (Some(st), _) => writeln!(
            text,
            "  integrator            RKMK 5(4), {} steps ({} rejected), {} evaluations, steps {:.1e}..{:.1e} s",
            st.accepted, st.rejected, st.evaluations, st.smallest_step, st.largest_step
        ),
        (None, Some(_)) => writeln!(text, "  integrator            RKMK 5(4)"),
        (None, None) => writeln!(
            text,
            "  integrator            RKMK4, {} steps of {} s",
            run.settings.steps(),
            run.settings.step()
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
        manifest.files.join(", "),
        if stopped.is_some() {
            " (incomplete)"
        } else {
            ""
        }
    );
    text
}
