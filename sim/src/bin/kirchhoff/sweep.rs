//! `kirchhoff sweep` and `kirchhoff sweep-merge`: many runs over sampled variations, on every
//! core, in shards for a batch scheduler, merged into one table with its plots.

use crate::config::{BaseArgs, OutputArgs, RunArgs, ScenarioArgs};
use crate::error::{Code, RunError, io_err, print_stdout};
use crate::staging::Staging;
use clap::Args;
use kirchhoff_sim::config::AnyScenario;
use kirchhoff_sim::files::Bounded;
use kirchhoff_sim::stats::fraction_with_interval;
use kirchhoff_sim::sweep::{ANGLE_BINS, SETTLING_BINS, SampleScenario, Tally, TallyReport};
use kirchhoff_sim::sweep::{SweepRow, SweepSpec};
use plotters::prelude::*;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sha2::Digest as _;
use std::fs::File;
use std::io::{BufWriter, IsTerminal as _, Write as _};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The flags of `sweep`.
#[derive(Args, Clone, Debug, Default)]
#[command(mut_arg("out", |a| a.help("Output directory [default: out/sweep; with --replay, out/sweep-replay-INDEX]. It is replaced as a whole when the sweep ends; an existing folder that is not a kirchhoff output is never replaced")))]
pub struct SweepArgs {
    /// The base scenario (each sample replaces its perturbation, horizon and method) and each
    /// run's horizon.
    #[command(flatten)]
    pub base: BaseArgs,
    /// Where it writes.
    #[command(flatten)]
    pub output: OutputArgs,
    /// A TOML sweep file: any field of the sweep (`kirchhoff sweep --print-spec` prints them).
    #[arg(long, value_name = "FILE")]
    pub spec: Option<PathBuf>,
    /// Number of samples.
    #[arg(long)]
    pub samples: Option<usize>,
    /// Seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Largest initial attitude error (rad, at most π).
    #[arg(long, value_parser = crate::config::number)]
    pub max_angle: Option<f64>,
    /// Fly the realistic vehicle (thrusters, 100 Hz control, observer) instead of the ideal one.
    #[arg(long)]
    pub realistic: bool,
    /// Run shard K of N (`K/N`, K from 0): every N-th sample from K.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Print the sweep's parameters as TOML and exit.
    #[arg(long)]
    pub print_spec: bool,
    /// Run sample INDEX alone and write its full trajectory (`trajectory.csv`, the manifest of
    /// its scenario, the plots) as `simulate` does, to `--out` (default out/sweep-replay-INDEX)
    #[arg(long, value_name = "INDEX")]
    pub replay: Option<usize>,
    /// Print each sample's progress line to stderr even when it is not a terminal (every few
    /// seconds: samples done, rate, estimated time to finish)
    #[arg(long)]
    pub progress: bool,
}

/// What a sweep writes as `manifest.json`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepManifest {
    /// The program and version.
    pub generator: String,
    /// The sweep.
    pub spec: SweepSpec,
    /// `(k, n)`: shard `k` of `n` (`(0, 1)` for a whole sweep).
    pub shard: (usize, usize),
    /// Rows written.
    pub rows: usize,
    /// Files written.
    pub files: Vec<String>,
    /// The statistics of the rows (fractions with 95 % Clopper–Pearson intervals, the
    /// certificate's coverage, the worst samples).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub statistics: Option<TallyReport>,
    /// The SHA-256 of the sweep's canonical JSON ([`spec_sha256`]): a manifest whose sweep
    /// was edited no longer matches it.
    #[serde(default)]
    pub spec_sha256: Option<String>,
    /// The SHA-256 of `sweep.csv`, byte for byte: `sweep-merge` joins only rows that are the
    /// ones this run wrote.
    #[serde(default)]
    pub table_sha256: Option<String>,
}

/// The SHA-256 of a sweep's JSON, in hex.
fn spec_sha256(spec: &SweepSpec) -> String {
    hex(&sha2::Sha256::digest(
        serde_json::to_string(spec)
            .expect("a sweep serialises")
            .as_bytes(),
    ))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

fn invalid(m: impl Into<String>) -> RunError {
    RunError::new(Code::Invalid, m)
}

/// The parameters each sample replaces (its variation, the sweep's horizon and method, and for
/// the realistic vehicle the noise seed and the output rate): a `--set` of any of them, or of a
/// table holding one, would be ignored, so it is refused.
const REPLACED: [&str; 4] = [
    "perturbation",
    "integrator.horizon",
    "integrator.method",
    "integrator.output_every",
];
/// See [`REPLACED`]; the realistic vehicle's as well.
const REPLACED_REALISTIC: [&str; 1] = ["sampling.seed"];

/// Whether a dotted path names a replaced parameter or a table that holds one.
fn replaced(path: &str, realistic: bool) -> bool {
    let keys: Vec<&str> = path.split('.').map(str::trim).collect();
    let hit = |r: &str| {
        let rk: Vec<&str> = r.split('.').collect();
        let n = keys.len().min(rk.len());
        keys[..n] == rk[..n]
    };
    REPLACED
        .iter()
        .filter(|r| realistic || **r != "integrator.output_every")
        .any(|r| hit(r))
        || (realistic && REPLACED_REALISTIC.iter().any(|r| hit(r)))
}

/// Reads a sweep file: a regular file of at most
/// [`MAX_CONFIG_BYTES`](kirchhoff_sim::config::MAX_CONFIG_BYTES).
fn read_spec(p: &Path) -> Result<SweepSpec, RunError> {
    if p.extension().and_then(|e| e.to_str()) != Some("toml") {
        return Err(invalid(format!(
            "{}: a sweep file is TOML and its name ends in .toml",
            p.display()
        )));
    }
    let text = kirchhoff_sim::config::read_limited(p).map_err(|e| invalid(e.to_string()))?;
    SweepSpec::from_toml(&text).map_err(|e| invalid(format!("{}: {e}", p.display())))
}

fn spec_of(a: &SweepArgs) -> Result<SweepSpec, RunError> {
    let run = &a.base;
    let mut spec = match &a.spec {
        None => SweepSpec::default(),
        Some(p) => read_spec(p)?,
    };
    if let Some(v) = a.samples {
        spec.samples = v;
    }
    if let Some(v) = a.seed {
        spec.seed = v;
    }
    if let Some(v) = a.max_angle {
        spec.max_angle = v;
    }
    if let Some(v) = run.horizon {
        spec.horizon = v;
    }
    if a.realistic {
        spec.realistic = true;
    }
    // the base scenario: the spec's, with a scenario file, --scenario and --set applied on top
    // (the flags of simulate that define a scenario; each sample replaces what REPLACED names)
    if run.config.is_some() || run.scenario.is_some() || !run.set.is_empty() {
        use kirchhoff_sim::config::{HELIX, REALISTIC};
        // a scenario file that names no scenario is of the default one, as for simulate
        let named = match crate::config::named_scenario(run).map_err(invalid)? {
            None if run.config.is_some() => Some(HELIX.to_string()),
            n => n,
        };
        match named.as_deref() {
            None => {}
            Some(REALISTIC) => spec.realistic = true,
            Some(HELIX) if spec.realistic => {
                return Err(invalid(
                    "the sweep flies bluerov2-realistic (--realistic, or realistic = true in the \
                     spec), but the configuration is a bluerov2-helix scenario; give a \
                     bluerov2-realistic one, or sweep the ideal model",
                ));
            }
            Some(HELIX) => {}
            Some(n) => {
                return Err(invalid(format!(
                    "a sweep varies the SE(3) scenarios (bluerov2-helix, bluerov2-realistic), \
                     not {n}"
                )));
            }
        }
        for s in &run.set {
            let path = s.split('=').next().unwrap_or("").trim();
            if replaced(path, spec.realistic) {
                return Err(invalid(format!(
                    "--set {s}: each sample of a sweep replaces the perturbation, horizon and \
                     method{} (set their ranges with the sweep's own parameters, --print-spec \
                     lists them)",
                    if spec.realistic {
                        ", and the realistic vehicle's output rate and noise seed"
                    } else {
                        ""
                    }
                )));
            }
        }
        let base_args = ScenarioArgs {
            base: BaseArgs {
                horizon: None,
                ..run.clone()
            },
            ..ScenarioArgs::default()
        };
        let base = if spec.realistic {
            AnyScenario::Realistic(spec.base.realistic)
        } else {
            // each sample flies the sweep's method, so the base's tolerances are checked
            // against it (`--set integrator.rtol=…` applies to an rkmk45 sweep)
            let mut ideal = spec.base.ideal;
            ideal.integrator.method = spec.method;
            AnyScenario::Helix(ideal)
        };
        match crate::config::scenario_over(&base_args, Some(&base)).map_err(invalid)? {
            AnyScenario::Helix(s) => spec.base.ideal = s,
            AnyScenario::Realistic(r) => spec.base.realistic = r,
            AnyScenario::Planar(_) => {
                return Err(invalid(
                    "a sweep varies the SE(3) scenarios, not a planar one",
                ));
            }
        }
    }
    spec.check().map_err(|e| invalid(format!("sweep: {e}")))?;
    Ok(spec)
}

fn shard_of(s: &Option<String>) -> Result<(usize, usize), RunError> {
    let Some(s) = s else { return Ok((0, 1)) };
    let parsed = s
        .split_once('/')
        .and_then(|(k, n)| Some((k.trim().parse().ok()?, n.trim().parse().ok()?)));
    match parsed {
        Some((k, n)) if n > 0 && k < n => Ok((k, n)),
        _ => Err(invalid(format!("--shard {s}: expected K/N with 0 ≤ K < N"))),
    }
}

/// Samples run between two writes of the table: the rows of one block are computed in parallel
/// and written in index order, so memory stays flat in the number of samples.
const BLOCK_PER_THREAD: usize = 64;

/// The most bytes a row of `sweep.csv` takes ([`SweepRow::MAX_BYTES`]).
const MAX_ROW_BYTES: usize = SweepRow::MAX_BYTES;

/// `sweep.csv` streamed into the staging folder.
struct Table {
    path: PathBuf,
    out: BufWriter<File>,
    hash: sha2::Sha256,
}

impl Table {
    fn create(staging: &Staging) -> Result<Self, RunError> {
        let path = staging.path("sweep.csv");
        let file = File::create(&path).map_err(|e| io_err("create", &path, e))?;
        let mut t = Self {
            out: BufWriter::with_capacity(1 << 16, file),
            path,
            hash: sha2::Sha256::new(),
        };
        t.line(&SweepRow::header())?;
        Ok(t)
    }
    fn line(&mut self, l: &str) -> Result<(), RunError> {
        self.hash.update(l.as_bytes());
        self.hash.update(b"\n");
        self.out
            .write_all(l.as_bytes())
            .and_then(|()| self.out.write_all(b"\n"))
            .map_err(|e| io_err("write", &self.path, e))
    }
    /// Flushes the table to disk; returns its SHA-256.
    fn finish(self) -> Result<String, RunError> {
        let path = self.path;
        self.out
            .into_inner()
            .map_err(|e| io_err("write", &path, e.error()))?
            .sync_all()
            .map_err(|e| io_err("write", &path, e))?;
        Ok(hex(&self.hash.finalize()))
    }
}

/// Refuses a sweep whose table would exceed `--max-output-mb` before it starts.
fn check_size(rows: usize, run: &OutputArgs) -> Result<(), RunError> {
    let bytes = rows as f64 * MAX_ROW_BYTES as f64;
    if bytes > run.max_output_mb * 1e6 {
        return Err(invalid(format!(
            "the sweep would write {rows} rows, up to {:.0} MB of CSV, more than --max-output-mb \
             {}; raise it, or run fewer samples (or one shard of them with --shard)",
            bytes / 1e6,
            run.max_output_mb
        )));
    }
    Ok(())
}

/// Runs the sweep (or its shard) on every core and writes it (`--out`, default `out/sweep`;
/// `--horizon` is each run's). Rows are written in index order as their block finishes.
pub fn sweep(a: &SweepArgs) -> Result<(), RunError> {
    let run = &a.output;
    let spec = spec_of(a)?;
    if a.print_spec {
        let defaults = OutputArgs::default();
        if a.shard.is_some()
            || run.out.is_some()
            || a.replay.is_some()
            || a.progress
            || run.no_plots
            || run.max_output_mb != defaults.max_output_mb
        {
            return Err(invalid(
                "--print-spec prints the sweep and runs nothing: --shard, --out, --replay, \
                 --progress, --no-plots and --max-output-mb do not apply",
            ));
        }
        let text = toml::to_string(&spec).map_err(|e| invalid(e.to_string()))?;
        return print_stdout(&kirchhoff_sim::schema::commented(&text));
    }
    if let Some(index) = a.replay {
        return replay(&spec, index, a);
    }
    let (k, n) = shard_of(&a.shard)?;
    // a shard with no sample would exit 0 and leave a set that sweep-merge refuses
    if n > spec.samples {
        return Err(invalid(format!(
            "--shard {k}/{n}: the sweep has {} samples, so {n} shards leave some empty; use at \
             most {} shards (and an array of that size)",
            spec.samples,
            spec.samples.max(1)
        )));
    }
    crate::output::check_limits(run, None)?;
    let count = spec.shard(k, n).len();
    check_size(count, run)?;
    let out = run
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/sweep"));
    let staging = Staging::prepare(&out)?;
    if let Some(w) = horizon_warning(&spec) {
        eprintln!("warning: {w}");
    }
    // a progress bar on a terminal only (stderr redirected to a file or a pipe stays clean)
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(count as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{bar:40} {pos}/{len} samples, {elapsed} elapsed, about {eta} left",
    ) {
        bar.set_style(style);
    }
    let t0 = std::time::Instant::now();
    // the first line after the first block, then at most one a second
    let mut last_line = t0 - std::time::Duration::from_secs(2);
    let mut table = Table::create(&staging)?;
    let mut tally = Tally::new(&spec);
    let block = BLOCK_PER_THREAD * rayon::current_num_threads();
    let done = AtomicUsize::new(0);
    let mut indices = spec.shard(k, n);
    loop {
        let chunk: Vec<usize> = indices.by_ref().take(block).collect();
        if chunk.is_empty() {
            break;
        }
        // indexed parallel map: the rows come back in index order whatever the thread count
        let rows: Vec<SweepRow> = chunk
            .par_iter()
            .map(|&i| {
                let r = spec.sample(i);
                bar.set_position(done.fetch_add(1, Ordering::Relaxed) as u64 + 1);
                r
            })
            .collect();
        for r in &rows {
            table.line(&r.csv())?;
            tally.push(r);
        }
        if a.progress && (last_line.elapsed().as_secs_f64() >= 1.0 || tally.rows == count) {
            last_line = std::time::Instant::now();
            eprintln!(
                "{}",
                progress_line(tally.rows, count, t0.elapsed().as_secs_f64())
            );
        }
    }
    bar.finish_and_clear();
    let wall = t0.elapsed();
    let table = table.finish()?;
    let files = finish(
        &staging,
        &spec,
        (k, n),
        &tally,
        &table,
        n == 1,
        !run.no_plots,
    )?;
    publish(
        staging,
        &summary(&spec, (k, n), &tally, Some(wall), &out, &files),
        &out,
    )
}

/// `--progress`'s line: samples done, the rate, the estimated time to finish.
fn progress_line(done: usize, count: usize, elapsed: f64) -> String {
    let rate = done as f64 / elapsed.max(1e-9);
    let left = (count - done) as f64 / rate.max(1e-300);
    format!(
        "sweep: {done}/{count} samples ({:.1} %), {rate:.0} samples/s, {:.0} s elapsed, about {:.0} s left",
        100.0 * done as f64 / count.max(1) as f64,
        elapsed,
        left
    )
}

/// The process's peak resident memory (MiB), where the system reports it (Linux).
fn peak_memory_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

/// `--replay INDEX`: sample INDEX's scenario, simulated and written as `simulate` writes a run.
fn replay(spec: &SweepSpec, index: usize, a: &SweepArgs) -> Result<(), RunError> {
    let run = &a.output;
    if a.shard.is_some() {
        return Err(invalid("--replay runs one sample: --shard does not apply"));
    }
    if index >= spec.samples {
        return Err(invalid(match spec.samples {
            0 => format!("--replay {index}: the sweep has no samples"),
            1 => format!("--replay {index}: the sweep has one sample, 0"),
            n => format!("--replay {index}: the sweep has samples 0 to {}", n - 1),
        }));
    }
    let row = spec.variation(index);
    let scenario = match spec.scenario_of(&row).map_err(invalid)? {
        SampleScenario::Ideal(s) => AnyScenario::Helix(s),
        SampleScenario::Realistic(r) => AnyScenario::Realistic(r),
    };
    let mut args = RunArgs {
        output: run.clone(),
        ..RunArgs::default()
    };
    args.output.out = Some(
        run.out
            .clone()
            .unwrap_or_else(|| PathBuf::from(format!("out/sweep-replay-{index}"))),
    );
    crate::output::run_scenario(&args, &scenario)
}

/// Prints the summary, then moves the results into place: a summary that cannot be printed
/// leaves the previous results as they were (exit 3), as a failed write does.
fn publish(staging: Staging, summary: &str, out: &Path) -> Result<(), RunError> {
    print_stdout(summary).map_err(|e| {
        RunError::new(
            e.code,
            format!(
                "{}; nothing was moved into {}, which keeps its previous contents",
                e.message,
                out.display()
            ),
        )
    })?;
    staging.commit()
}

/// Writes the plots (of a whole sweep) and the manifest; returns the files written.
fn finish(
    staging: &Staging,
    spec: &SweepSpec,
    shard: (usize, usize),
    tally: &Tally,
    table_sha256: &str,
    whole: bool,
    plotted: bool,
) -> Result<Vec<String>, RunError> {
    let mut files = vec!["sweep.csv".to_string(), "manifest.json".to_string()];
    if whole && tally.rows > 0 && plotted {
        files.extend(plots(&staging.temp, tally).map_err(|e| RunError::new(Code::Io, e))?);
    }
    let manifest = SweepManifest {
        generator: format!("kirchhoff {}", env!("CARGO_PKG_VERSION")),
        spec: *spec,
        shard,
        rows: tally.rows,
        files: files.clone(),
        statistics: Some(tally.report()),
        spec_sha256: Some(spec_sha256(spec)),
        table_sha256: Some(table_sha256.to_string()),
    };
    let path = staging.path("manifest.json");
    let text =
        serde_json::to_string_pretty(&manifest).map_err(|e| io_err("serialise", &path, e))?;
    std::fs::write(&path, text).map_err(|e| io_err("write", &path, e))?;
    Ok(files)
}

fn summary(
    spec: &SweepSpec,
    (k, n): (usize, usize),
    tally: &Tally,
    wall: Option<std::time::Duration>,
    out: &Path,
    files: &[String],
) -> String {
    let mut s = format!(
        "Kirchhoff sweep: {} samples{} of {} ({}), seed {}\n",
        tally.rows,
        if n > 1 {
            format!(" (shard {k}/{n})")
        } else {
            String::new()
        },
        spec.samples,
        if spec.realistic {
            "bluerov2-realistic"
        } else {
            "bluerov2-helix, ideal model"
        },
        spec.seed
    );
    let report = tally.report();
    s.push_str(&format!(
        "  converged             {} of {}: {} (95 % Clopper–Pearson; position within {} m and attitude within {} rad from some time to the {} s horizon)\n",
        tally.converged,
        tally.rows,
        fraction_with_interval(tally.converged, tally.rows),
        spec.position_tolerance,
        spec.attitude_tolerance,
        crate::output::seconds(spec.horizon)
    ));
    if let Some(w) = horizon_warning(spec) {
        s.push_str(&format!("  warning               {w}\n"));
    }
    s.push_str(&format!(
        "  within the horizon    {} not converged within the {} s horizon (the run ended before its errors stayed within tolerance; neither diverged nor failed)\n",
        tally.unconverged_within_horizon,
        crate::output::seconds(spec.horizon),
    ));
    s.push_str(&format!(
        "  inside {{L < c*}}       {} of {}: {}\n",
        tally.inside,
        tally.rows,
        fraction_with_interval(tally.inside, tally.rows),
    ));
    s.push_str(&format!(
        "  hypotheses            hold for {} of {} samples{}\n",
        tally.hypotheses_hold,
        tally.rows,
        if spec.realistic {
            ": the realistic vehicle is outside the theorem".to_string()
        } else if tally.unbounded_lever_arm > 0 {
            format!(
                "; {} fly the paper's law on a helix whose lever arm |x_d| grows without bound, \
                 for which L(0) < c* guarantees only that L is non-increasing, not convergence \
                 (docs/errata.md; the body-frame law or a level helix has the certificate)",
                tally.unbounded_lever_arm
            )
        } else if tally.hypotheses_hold < tally.rows {
            "; the others fly a plant the controller does not model".to_string()
        } else {
            String::new()
        }
    ));
    s.push_str(&format!(
        "  certified             {} of {}: {} with L(0) < c* and the hypotheses holding (the theorem certifies their convergence); {} of them converged\n",
        tally.certified,
        tally.rows,
        fraction_with_interval(tally.certified, tally.rows),
        tally.certified_converged,
    ));
    if tally.converged > 0 {
        s.push_str(&format!(
            "  certificate covers    {} of the {} converged samples: {}\n",
            tally.certified_converged,
            tally.converged,
            fraction_with_interval(tally.certified_converged, tally.converged),
        ));
    }
    s.push_str("  converged by angle   ");
    for b in &report.angle_bins {
        if b.samples > 0 {
            s.push_str(&format!(
                " {:.2}-{:.2} rad: {}/{} [{:.3}, {:.3}];",
                b.from, b.to, b.converged, b.samples, b.interval.0, b.interval.1
            ));
        }
    }
    s.push('\n');
    let list = |v: &[(usize, f64)], unit: &str| {
        v.iter()
            .map(|(i, x)| format!("{i} ({x:.3}{unit})"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if !report.slowest.is_empty() {
        s.push_str(&format!(
            "  slowest               {}\n",
            list(&report.slowest, " s")
        ));
    }
    if !report.largest_wrench.is_empty() {
        s.push_str(&format!(
            "  largest peak wrench   {} (√(|τ|² + |f|²))\n",
            list(&report.largest_wrench, "")
        ));
    }
    s.push_str(&format!(
        "  not converged         {}\n",
        if report.not_converged.is_empty() {
            "none".to_string()
        } else {
            let v: Vec<String> = report.not_converged.iter().map(|i| i.to_string()).collect();
            format!("{} (the first, by index)", v.join(", "))
        }
    ));
    s.push_str(&format!("  failed runs           {}\n", tally.failed));
    s.push_str("  replay a sample       kirchhoff sweep … --replay INDEX (its full trajectory)\n");
    if let Some(wall) = wall {
        s.push_str(&format!(
            "  wall time             {:.2} s on {} threads\n",
            wall.as_secs_f64(),
            rayon::current_num_threads()
        ));
        if let Some(mib) = peak_memory_mib() {
            s.push_str(&format!(
                "  peak memory           {mib:.1} MiB (resident; rows are written as their block of {} finishes)\n",
                BLOCK_PER_THREAD * rayon::current_num_threads()
            ));
        }
    }
    s.push_str(&format!(
        "  wrote {}: {}\n",
        out.display(),
        files.join(", ")
    ));
    s
}

/// The flags of `sweep-merge`.
#[derive(Args, Clone, Debug, Default)]
#[command(mut_arg("out", |a| a.help("Output directory of the merged sweep [default: out/sweep]")))]
pub struct MergeArgs {
    /// Where it writes.
    #[command(flatten)]
    pub output: OutputArgs,
    /// The shards' output folders (every shard of one sweep).
    #[arg(required = true)]
    pub shards: Vec<PathBuf>,
}

/// One shard being merged: its manifest and its rows, read line by line (each line within
/// [`MAX_ROW_BYTES`], the file within its manifest's row count of them), hashed as they are
/// read, and tallied.
struct ShardReader {
    dir: PathBuf,
    manifest: SweepManifest,
    csv: PathBuf,
    file: Bounded,
    hash: sha2::Sha256,
    tally: Tally,
}

impl ShardReader {
    fn open(dir: &Path) -> Result<Self, RunError> {
        let m = dir.join("manifest.json");
        let text = kirchhoff_sim::config::read_limited(&m).map_err(|e| invalid(e.to_string()))?;
        let manifest: SweepManifest = kirchhoff_sim::config::json_without_duplicates(&text)
            .map_err(|e| invalid(format!("{}: {e}", m.display())))?;
        let csv = dir.join("sweep.csv");
        let header = SweepRow::header();
        let limit = (header.len() + 1) as u64
            + (manifest.rows as u64).saturating_mul(MAX_ROW_BYTES as u64 + 1);
        let file = Bounded::open(&csv, limit).map_err(|e| invalid(e.to_string()))?;
        let mut shard = Self {
            dir: dir.to_path_buf(),
            tally: Tally::new(&manifest.spec),
            manifest,
            csv,
            file,
            hash: sha2::Sha256::new(),
        };
        if shard.next()?.as_deref() != Some(header.as_str()) {
            return Err(invalid(format!(
                "{} does not start with the header of a sweep table",
                shard.csv.display()
            )));
        }
        Ok(shard)
    }
    /// The next line, or `None` at the end of the table.
    fn next(&mut self) -> Result<Option<String>, RunError> {
        let line = self
            .file
            .line(MAX_ROW_BYTES.max(SweepRow::header().len()))
            .map_err(|e| invalid(e.to_string()))?;
        if let Some(l) = &line {
            self.hash.update(l.as_bytes());
            self.hash.update(b"\n");
        }
        Ok(line)
    }
    /// Checks, at the end of the table, that the rows are the ones the manifest's run wrote
    /// (their hash) under the manifest's sweep (its hash), and that the manifest's statistics
    /// are those of the rows.
    fn check_bound(&self) -> Result<(), RunError> {
        let m = &self.manifest;
        let (Some(spec_hash), Some(table_hash)) = (&m.spec_sha256, &m.table_sha256) else {
            return Err(invalid(format!(
                "{}: the manifest has no hashes of its sweep and rows (it was written by an \
                 older kirchhoff, or edited); run the shard again",
                self.dir.display()
            )));
        };
        if *spec_hash != spec_sha256(&m.spec) {
            return Err(invalid(format!(
                "{}: the manifest's sweep is not the one its run flew (spec_sha256 does not \
                 match): the manifest was edited",
                self.dir.display()
            )));
        }
        if *table_hash != hex(&self.hash.clone().finalize()) {
            return Err(invalid(format!(
                "{}: the rows are not the ones this shard's run wrote (table_sha256 does not \
                 match): the table was edited or comes from another run",
                self.csv.display()
            )));
        }
        let report = |r: &TallyReport| serde_json::to_value(r).ok();
        if m.statistics.as_ref().map(report) != Some(report(&self.tally.report())) {
            return Err(invalid(format!(
                "{}: the manifest's statistics are not those of its rows",
                self.dir.display()
            )));
        }
        Ok(())
    }
}

/// Joins the shards of one sweep into its `sweep.csv` (the unsharded run's, byte for byte),
/// manifest and plots. Refuses shards of different sweeps, missing or repeated shards, and any
/// shard whose rows are not exactly its own samples, once each and in order, as its manifest
/// counts them (each row's index, and its variation, which `(seed, index)` determines, are
/// checked).
pub fn merge(a: &MergeArgs) -> Result<(), RunError> {
    let run = &a.output;
    let out = run
        .out
        .clone()
        .ok_or_else(|| invalid("sweep-merge needs --out DIR for the merged sweep"))?;
    // the merged folder replaces --out as a whole: it must be none of the shards, lie inside
    // none and hold none
    let resolved = resolved(&out);
    for shard in &a.shards {
        let s = resolved_existing(shard);
        if resolved.starts_with(&s) || s.starts_with(&resolved) {
            return Err(invalid(format!(
                "--out {} is or {} the shard {}: the merge would replace its own input; give \
                 another folder",
                out.display(),
                if resolved.starts_with(&s) {
                    "lies inside"
                } else {
                    "holds"
                },
                shard.display()
            )));
        }
    }
    let mut parts = a
        .shards
        .iter()
        .map(|d| ShardReader::open(d))
        .collect::<Result<Vec<_>, _>>()?;
    let spec = parts[0].manifest.spec;
    let n = parts[0].manifest.shard.1;
    spec.check()
        .map_err(|e| invalid(format!("the shards' sweep is not valid: {e}")))?;
    if n == 0 || n > spec.samples.max(1) {
        return Err(invalid(format!(
            "a manifest says the sweep has {n} shards, which its {} samples cannot fill",
            spec.samples
        )));
    }
    let mut seen = vec![false; n];
    for (p, dir) in parts.iter().zip(&a.shards) {
        let m = &p.manifest;
        if m.spec != spec || m.shard.1 != n {
            return Err(invalid(format!(
                "the shards are of different sweeps ({} is not of the sweep of {})",
                dir.display(),
                a.shards[0].display()
            )));
        }
        let k = m.shard.0;
        if k >= n {
            return Err(invalid(format!(
                "a manifest names shard {k}/{n}, which does not exist"
            )));
        }
        if std::mem::replace(&mut seen[k], true) {
            return Err(invalid(format!("shard {k}/{n} is given twice")));
        }
        let expected = spec.shard(k, n).len();
        if m.rows != expected {
            return Err(invalid(format!(
                "{}: the manifest says {} rows, but shard {k}/{n} of {} samples has {expected}",
                dir.display(),
                m.rows,
                spec.samples
            )));
        }
    }
    if let Some(k) = seen.iter().position(|s| !s) {
        return Err(invalid(format!("shard {k}/{n} is missing")));
    }
    parts.sort_by_key(|p| p.manifest.shard.0);
    crate::output::check_limits(run, None)?;
    check_size(spec.samples, run)?;
    let staging = Staging::prepare(&out)?;
    let mut table = Table::create(&staging)?;
    let mut tally = Tally::new(&spec);
    // row i of the sweep is row i / n of shard i % n
    for i in 0..spec.samples {
        let p = &mut parts[i % n];
        let line = p.next()?.ok_or_else(|| {
            invalid(format!(
                "{} ends before sample {i}, which its manifest counts",
                p.csv.display()
            ))
        })?;
        let row =
            parse_row(&line).map_err(|e| invalid(format!("{}: {}", p.csv.display(), e.message)))?;
        if row.index != i {
            return Err(invalid(format!(
                "{}: the row for sample {i} (shard {}/{n}) has index {}",
                p.csv.display(),
                i % n,
                row.index
            )));
        }
        if !spec.variation(i).same_variation(&row) {
            return Err(invalid(format!(
                "{}: the row of sample {i} is not that sample's variation (seed {}): it comes \
                 from another sweep",
                p.csv.display(),
                spec.seed
            )));
        }
        table.line(&line)?;
        tally.push(&row);
        p.tally.push(&row);
    }
    for p in &mut parts {
        if p.next()?.is_some() {
            return Err(invalid(format!(
                "{} has more rows than shard {}/{n} of {} samples",
                p.csv.display(),
                p.manifest.shard.0,
                spec.samples
            )));
        }
        p.check_bound()?;
    }
    let table = table.finish()?;
    let files = finish(&staging, &spec, (0, 1), &tally, &table, true, !run.no_plots)?;
    publish(
        staging,
        &summary(&spec, (0, 1), &tally, None, &out, &files),
        &out,
    )
}

/// The warning for a horizon shorter than the base scenario's slowest linearised mode needs
/// ([`SweepSpec::needed_horizon`]), or `None`.
pub fn horizon_warning(spec: &SweepSpec) -> Option<String> {
    let (needed, rate) = spec.needed_horizon()?;
    (spec.horizon < needed).then(|| {
        format!(
            "the {} s horizon is shorter than the {needed:.3} s the base scenario's slowest \
             linearised mode (decay rate {rate:.4} /s at t = 0) needs to shrink the largest \
             sampled error to the tolerance: samples still settling at the horizon are counted \
             as not converged within it",
            crate::output::seconds(spec.horizon)
        )
    })
}

/// A path made absolute with its links resolved, as far as it exists.
fn resolved_existing(p: &Path) -> PathBuf {
    std::fs::canonicalize(p).unwrap_or_else(|_| std::path::absolute(p).unwrap_or(p.to_path_buf()))
}

/// [`resolved_existing`] of the deepest existing ancestor, joined with the rest of `p` (an
/// output folder need not exist yet).
fn resolved(p: &Path) -> PathBuf {
    let abs = std::path::absolute(p).unwrap_or(p.to_path_buf());
    let mut rest = Vec::new();
    let mut at = abs.as_path();
    loop {
        if let Ok(c) = std::fs::canonicalize(at) {
            return rest
                .iter()
                .rev()
                .fold(c, |acc: PathBuf, part| acc.join(part));
        }
        match (at.parent(), at.file_name()) {
            (Some(parent), Some(name)) => {
                rest.push(name.to_os_string());
                at = parent;
            }
            _ => return abs,
        }
    }
}

/// A row of `sweep.csv` read back ([`SweepRow::parse`]).
fn parse_row(line: &str) -> Result<SweepRow, RunError> {
    SweepRow::parse(line).ok_or_else(|| invalid(format!("not a sweep row: {:.80}", line)))
}

fn plots(dir: &Path, tally: &Tally) -> Result<Vec<String>, String> {
    let err = |e: &dyn std::fmt::Display| format!("plotting failed: {e}");
    crate::plots::register_font();
    // convergence rate against the initial angle
    let bins = ANGLE_BINS;
    let top = tally.top_angle;
    let count = &tally.angle_bins;
    let rows_len = tally.rows;
    let path = dir.join("convergence.png");
    {
        let root = BitMapBackend::new(&path, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        // each bin's fraction and its 95 % Clopper–Pearson interval; the axis spans the
        // intervals, so that they show even when every fraction is near 1
        let points: Vec<(f64, f64, f64, f64)> = count
            .iter()
            .enumerate()
            .filter(|(_, c)| c.0 > 0)
            .map(|(i, c)| {
                let (lo, hi) = kirchhoff_sim::stats::clopper_pearson(c.1, c.0, 0.95);
                (
                    (i as f64 + 0.5) * top / bins as f64,
                    c.1 as f64 / c.0 as f64,
                    lo,
                    hi,
                )
            })
            .collect();
        let low = points.iter().fold(1.0f64, |m, p| m.min(p.2));
        let pad = 0.08 * (1.0 - low).max(1e-3);
        let mut c = ChartBuilder::on(&root)
            .caption(
                format!(
                    "converged fraction against the initial attitude error ({} samples), with 95 % intervals",
                    rows_len
                ),
                ("sans-serif", 18),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(65)
            .build_cartesian_2d(0.0..top, (low - pad).max(0.0)..(1.0 + pad))
            .map_err(|e| err(&e))?;
        c.configure_mesh()
            .x_desc("initial attitude error (rad)")
            .y_desc("converged fraction")
            .x_label_formatter(&crate::plots::tick)
            .y_label_formatter(&crate::plots::tick)
            .draw()
            .map_err(|e| err(&e))?;
        let w = 0.15 * top / bins as f64;
        for &(x, f, lo, hi) in &points {
            c.draw_series([
                PathElement::new(vec![(x, lo), (x, hi)], BLACK.stroke_width(2)),
                PathElement::new(vec![(x - w, lo), (x + w, lo)], BLACK.stroke_width(2)),
                PathElement::new(vec![(x - w, hi), (x + w, hi)], BLACK.stroke_width(2)),
            ])
            .map_err(|e| err(&e))?;
            c.draw_series(std::iter::once(Circle::new((x, f), 5, BLUE.filled())))
                .map_err(|e| err(&e))?;
        }
        root.present().map_err(|e| err(&e))?;
    }
    // settling times of the converged runs, over [0, horizon]
    let h = &tally.settling_bins;
    let converged: usize = h.iter().sum();
    let path2 = dir.join("settling.png");
    {
        let root = BitMapBackend::new(&path2, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let hi = tally.horizon;
        let nb = SETTLING_BINS;
        let ymax = h.iter().copied().max().unwrap_or(1).max(1) as f64 * 1.1;
        let mut c = ChartBuilder::on(&root)
            .caption(
                format!("settling times of the {converged} converged runs"),
                ("sans-serif", 20),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(55)
            .build_cartesian_2d(0.0..hi, 0.0..ymax)
            .map_err(|e| err(&e))?;
        c.configure_mesh()
            .x_desc("settling time (s)")
            .y_desc("runs")
            .draw()
            .map_err(|e| err(&e))?;
        let w = hi / nb as f64;
        c.draw_series(h.iter().enumerate().map(|(i, n)| {
            Rectangle::new(
                [(i as f64 * w, 0.0), ((i as f64 + 0.9) * w, *n as f64)],
                RED.mix(0.6).filled(),
            )
        }))
        .map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    Ok(vec!["convergence.png".into(), "settling.png".into()])
}
