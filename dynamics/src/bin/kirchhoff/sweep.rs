//! `kirchhoff sweep` and `kirchhoff sweep-merge`: many runs over sampled variations, on every
//! core, in shards for a batch scheduler, merged into one table with its plots.

use crate::config::RunArgs;
use crate::output::{Code, RunError, print_stdout};
use crate::staging::{Staging, io_err};
use clap::Args;
use kirchhoff_dynamics::config::AnyScenario;
use kirchhoff_dynamics::sweep::{SweepRow, SweepSpec};
use plotters::prelude::*;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The flags of `sweep`.
#[derive(Args, Clone, Debug, Default)]
pub struct SweepArgs {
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
    #[arg(long)]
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
}

fn invalid(m: impl Into<String>) -> RunError {
    RunError::new(Code::Invalid, m)
}

fn spec_of(a: &SweepArgs, run: &RunArgs) -> Result<SweepSpec, RunError> {
    let mut spec = match &a.spec {
        None => SweepSpec::default(),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| invalid(format!("cannot read {}: {e}", p.display())))?;
            toml::from_str(&text)
                .map_err(|e| invalid(format!("{}: {}", p.display(), e.message())))?
        }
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
    // the base scenario from a scenario file, --scenario and --set (the flags of simulate that
    // define a scenario; the sweep replaces its perturbation, horizon and method)
    if let Some(s) = run.set.iter().find(|s| {
        let path = s.split('=').next().unwrap_or("").trim();
        path.starts_with("perturbation")
            || path == "integrator.horizon"
            || path == "integrator.method"
    }) {
        return Err(invalid(format!(
            "--set {s}: each sample of a sweep replaces the perturbation, horizon and method \
             (set their ranges with the sweep's own parameters, --print-spec lists them)"
        )));
    }
    if run.config.is_some() || run.scenario.is_some() || !run.set.is_empty() {
        let base = RunArgs {
            horizon: None,
            ..run.clone()
        };
        match crate::config::scenario(&base).map_err(invalid)? {
            AnyScenario::Helix(s) => spec.base.ideal = s,
            AnyScenario::Realistic(r) => {
                spec.base.realistic = r;
                spec.realistic = true;
            }
            AnyScenario::Planar(_) => {
                return Err(invalid(
                    "a sweep varies the SE(3) scenarios (bluerov2-helix, bluerov2-realistic), \
                     not cybership2-figure-eight",
                ));
            }
        }
    }
    spec.check().map_err(|e| invalid(format!("sweep: {e}")))?;
    Ok(spec)
}

/// Refuses the flags of `simulate` that would be ignored: besides `--out` and `--horizon`, a
/// sweep takes the flags that set its base scenario (`--config`, `--scenario`, `--set`);
/// `sweep-merge` takes `--out` alone.
fn only_applicable_flags(run: &RunArgs, defaults: &RunArgs, what: &str) -> Result<(), RunError> {
    let base = what == "sweep";
    let strip = |a: &RunArgs| {
        format!(
            "{:?}",
            RunArgs {
                out: None,
                horizon: None,
                config: if base { None } else { a.config.clone() },
                scenario: if base { None } else { a.scenario.clone() },
                set: if base { Vec::new() } else { a.set.clone() },
                ..a.clone()
            }
        )
    };
    if strip(run) != strip(defaults) {
        return Err(invalid(if base {
            "a flag of simulate was given that does not apply to sweep (--out, --horizon and the \
             base scenario's --config, --scenario and --set do; the variations are set by the \
             sweep's own flags or --spec)"
                .to_string()
        } else {
            format!("a flag of simulate was given that does not apply to {what} (only --out does)")
        }));
    }
    Ok(())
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

/// Runs the sweep (or its shard) on every core and writes it (`--out`, default `out/sweep`;
/// `--horizon` is each run's).
pub fn sweep(a: &SweepArgs, run: &RunArgs, defaults: &RunArgs) -> Result<(), RunError> {
    only_applicable_flags(run, defaults, "sweep")?;
    let spec = spec_of(a, run)?;
    if a.print_spec {
        let text = toml::to_string(&spec).map_err(|e| invalid(e.to_string()))?;
        return print_stdout(&text);
    }
    let (k, n) = shard_of(&a.shard)?;
    let out = run
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/sweep"));
    let staging = Staging::prepare(&out)?;
    let indices: Vec<usize> = spec.shard(k, n).collect();
    let done = AtomicUsize::new(0);
    // a progress bar on a terminal only (stderr redirected to a file or a pipe stays clean)
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(indices.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{bar:40} {pos}/{len} samples, {elapsed} elapsed, about {eta} left",
    ) {
        bar.set_style(style);
    }
    let t0 = std::time::Instant::now();
    // indexed parallel map: the rows come back in index order whatever the thread count
    let rows: Vec<SweepRow> = indices
        .par_iter()
        .map(|&i| {
            let r = spec.sample(i);
            bar.set_position(done.fetch_add(1, Ordering::Relaxed) as u64 + 1);
            r
        })
        .collect();
    bar.finish_and_clear();
    let wall = t0.elapsed();
    let files = write(&staging, &spec, (k, n), &rows, n == 1)?;
    staging.commit()?;
    print_stdout(&summary(&spec, (k, n), &rows, wall, &out, &files))
}

fn write(
    staging: &Staging,
    spec: &SweepSpec,
    shard: (usize, usize),
    rows: &[SweepRow],
    whole: bool,
) -> Result<Vec<String>, RunError> {
    let csv_path = staging.path("sweep.csv");
    let mut text = String::with_capacity(rows.len() * 400);
    text.push_str(SweepRow::HEADER);
    text.push('\n');
    for r in rows {
        text.push_str(&r.csv());
        text.push('\n');
    }
    std::fs::write(&csv_path, text).map_err(|e| io_err("write", &csv_path, e))?;
    let mut files = vec!["sweep.csv".to_string(), "manifest.json".to_string()];
    if whole && !rows.is_empty() {
        files.extend(plots(&staging.temp, spec, rows).map_err(|e| RunError::new(Code::Io, e))?);
    }
    let manifest = SweepManifest {
        generator: format!("kirchhoff {}", env!("CARGO_PKG_VERSION")),
        spec: *spec,
        shard,
        rows: rows.len(),
        files: files.clone(),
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
    rows: &[SweepRow],
    wall: std::time::Duration,
    out: &Path,
    files: &[String],
) -> String {
    let converged = rows.iter().filter(|r| r.converged).count();
    let failed = rows.iter().filter(|r| r.failure.is_some()).count();
    let mut s = format!(
        "Kirchhoff sweep: {} samples{} of {} ({}), seed {}\n",
        rows.len(),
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
    s.push_str(&format!(
        "  converged             {converged} of {} (position within {} m and attitude within {} rad from some time to the {} s horizon)\n",
        rows.len(),
        spec.position_tolerance,
        spec.attitude_tolerance,
        spec.horizon
    ));
    s.push_str(&format!("  failed runs           {failed}\n"));
    s.push_str(&format!(
        "  wall time             {:.2} s on {} threads\n",
        wall.as_secs_f64(),
        rayon::current_num_threads()
    ));
    s.push_str(&format!(
        "  wrote {}: {}\n",
        out.display(),
        files.join(", ")
    ));
    s
}

/// The flags of `sweep-merge`.
#[derive(Args, Clone, Debug, Default)]
pub struct MergeArgs {
    /// The shards' output folders (every shard of one sweep).
    #[arg(required = true)]
    pub shards: Vec<PathBuf>,
}

/// Joins the shards of one sweep into its `sweep.csv` (the unsharded run's, byte for byte),
/// manifest and plots; refuses shards of different sweeps, missing or repeated shards.
pub fn merge(a: &MergeArgs, run: &RunArgs, defaults: &RunArgs) -> Result<(), RunError> {
    only_applicable_flags(
        &RunArgs {
            horizon: None,
            ..run.clone()
        },
        defaults,
        "sweep-merge",
    )?;
    let out = run
        .out
        .clone()
        .ok_or_else(|| invalid("sweep-merge needs --out DIR for the merged sweep"))?;
    let mut parts: Vec<(SweepManifest, Vec<String>)> = Vec::new();
    for dir in &a.shards {
        let m = dir.join("manifest.json");
        let text = std::fs::read_to_string(&m)
            .map_err(|e| invalid(format!("cannot read {}: {e}", m.display())))?;
        let manifest: SweepManifest =
            serde_json::from_str(&text).map_err(|e| invalid(format!("{}: {e}", m.display())))?;
        let csv = dir.join("sweep.csv");
        let text = std::fs::read_to_string(&csv)
            .map_err(|e| invalid(format!("cannot read {}: {e}", csv.display())))?;
        let lines: Vec<String> = text.lines().skip(1).map(str::to_string).collect();
        if lines.len() != manifest.rows {
            return Err(invalid(format!(
                "{} has {} rows, its manifest says {}",
                csv.display(),
                lines.len(),
                manifest.rows
            )));
        }
        parts.push((manifest, lines));
    }
    let spec = parts[0].0.spec;
    let n = parts[0].0.shard.1;
    let mut seen = vec![false; n];
    for (m, _) in &parts {
        if m.spec != spec || m.shard.1 != n {
            return Err(invalid("the shards are of different sweeps"));
        }
        if m.shard.0 >= n {
            return Err(invalid(format!(
                "a manifest names shard {}/{n}, which does not exist",
                m.shard.0
            )));
        }
        if std::mem::replace(&mut seen[m.shard.0], true) {
            return Err(invalid(format!("shard {}/{n} is given twice", m.shard.0)));
        }
    }
    if let Some(k) = seen.iter().position(|s| !s) {
        return Err(invalid(format!("shard {k}/{n} is missing")));
    }
    // row i of the sweep is row i / n of shard i % n
    let mut by_shard: Vec<&Vec<String>> = vec![&parts[0].1; n];
    for (m, lines) in &parts {
        by_shard[m.shard.0] = lines;
    }
    let mut rows_text = Vec::with_capacity(spec.samples);
    for i in 0..spec.samples {
        let line = by_shard[i % n]
            .get(i / n)
            .ok_or_else(|| invalid(format!("shard {}/{n} lacks sample {i}", i % n)))?;
        rows_text.push(line.clone());
    }
    let rows: Vec<SweepRow> = rows_text
        .iter()
        .map(|l| parse_row(l))
        .collect::<Result<_, _>>()?;
    let staging = Staging::prepare(&out)?;
    let files = write(&staging, &spec, (0, 1), &rows, true)?;
    // the rows as the shards wrote them (parsing and re-printing is exact, but copy anyway)
    let csv_path = staging.path("sweep.csv");
    let mut text = String::from(SweepRow::HEADER);
    text.push('\n');
    for l in &rows_text {
        text.push_str(l);
        text.push('\n');
    }
    std::fs::write(&csv_path, text).map_err(|e| io_err("write", &csv_path, e))?;
    staging.commit()?;
    print_stdout(&summary(
        &spec,
        (0, 1),
        &rows,
        std::time::Duration::ZERO,
        &out,
        &files,
    ))
}

/// A row of `sweep.csv` read back (for the merged plots).
fn parse_row(line: &str) -> Result<SweepRow, RunError> {
    let f: Vec<&str> = line.split(',').collect();
    let bad = || invalid(format!("not a sweep row: {line:.80}"));
    if f.len() != SweepRow::HEADER.split(',').count() {
        return Err(bad());
    }
    let num = |i: usize| f[i].parse::<f64>().map_err(|_| bad());
    let arr = |from: usize| -> Result<[f64; 3], RunError> {
        Ok([num(from)?, num(from + 1)?, num(from + 2)?])
    };
    Ok(SweepRow {
        index: f[0].parse().map_err(|_| bad())?,
        angle: num(1)?,
        axis: arr(2)?,
        position: arr(5)?,
        momentum: {
            let (a, b) = (arr(8)?, arr(11)?);
            [a[0], a[1], a[2], b[0], b[1], b[2]]
        },
        inertia_scale: {
            let (a, b) = (arr(14)?, arr(17)?);
            [a[0], a[1], a[2], b[0], b[1], b[2]]
        },
        current: arr(20)?,
        gain_scale: num(23)?,
        converged: f[24] == "yes",
        settling_time: if f[25].is_empty() {
            None
        } else {
            Some(num(25)?)
        },
        peak_torque: num(26)?,
        peak_force: num(27)?,
        peak_thrust: if f[28].is_empty() {
            None
        } else {
            Some(num(28)?)
        },
        final_position_error: num(29)?,
        final_attitude_error: num(30)?,
        largest_rise: num(31)?,
        failure: (!f[32].is_empty()).then(|| f[32].to_string()),
    })
}

fn plots(dir: &Path, spec: &SweepSpec, rows: &[SweepRow]) -> Result<Vec<String>, String> {
    let err = |e: &dyn std::fmt::Display| format!("plotting failed: {e}");
    crate::plots::register_font();
    // convergence rate against the initial angle, in twelve bins
    let bins = 12;
    let top = spec.max_angle.max(1e-9);
    let mut count = vec![(0usize, 0usize); bins];
    for r in rows {
        let b = ((r.angle / top * bins as f64) as usize).min(bins - 1);
        count[b].0 += 1;
        count[b].1 += usize::from(r.converged);
    }
    let path = dir.join("convergence.png");
    {
        let root = BitMapBackend::new(&path, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let mut c = ChartBuilder::on(&root)
            .caption(
                format!(
                    "converged fraction against the initial attitude error ({} samples)",
                    rows.len()
                ),
                ("sans-serif", 20),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(55)
            .build_cartesian_2d(0.0..top, 0.0..1.05)
            .map_err(|e| err(&e))?;
        c.configure_mesh()
            .x_desc("initial attitude error (rad)")
            .y_desc("converged")
            .draw()
            .map_err(|e| err(&e))?;
        let w = top / bins as f64;
        c.draw_series(
            count
                .iter()
                .enumerate()
                .filter(|(_, c)| c.0 > 0)
                .map(|(i, c)| {
                    Rectangle::new(
                        [
                            (i as f64 * w, 0.0),
                            ((i as f64 + 0.9) * w, c.1 as f64 / c.0 as f64),
                        ],
                        BLUE.mix(0.6).filled(),
                    )
                }),
        )
        .map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    // settling times of the converged runs
    let times: Vec<f64> = rows.iter().filter_map(|r| r.settling_time).collect();
    let path2 = dir.join("settling.png");
    {
        let root = BitMapBackend::new(&path2, (900, 560)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let hi = times.iter().fold(1e-9f64, |m, t| m.max(*t)) * 1.05;
        let nb = 20;
        let mut h = vec![0usize; nb];
        for t in &times {
            h[((t / hi * nb as f64) as usize).min(nb - 1)] += 1;
        }
        let ymax = h.iter().copied().max().unwrap_or(1).max(1) as f64 * 1.1;
        let mut c = ChartBuilder::on(&root)
            .caption(
                format!("settling times of the {} converged runs", times.len()),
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
