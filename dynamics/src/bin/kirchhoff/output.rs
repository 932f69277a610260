//! A run: validate, simulate, write `trajectory.csv`, `manifest.json`, the plots, and print the
//! summary. Nothing is written unless the configuration is valid.

use crate::config::{Manifest, RunArgs, scenario};
use crate::plots;
use kirchhoff_dynamics::scenario::SE3Sample;
use kirchhoff_dynamics::vehicle::WRENCH_LIMITS;
use kirchhoff_lie::LieGroup;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// `L_E` below which its changes are round-off.
pub const ROUND_OFF: f64 = 1e-22;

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
    h.join(",")
}

fn row(s: &SE3Sample, out: &mut String) {
    let mut vals = vec![s.t];
    let rm = |q: &kirchhoff_lie::SE3<f64>| {
        let r = q.rotation.matrix();
        (0..3)
            .flat_map(move |i| (0..3).map(move |j| r[(i, j)]))
            .collect::<Vec<_>>()
    };
    vals.extend(rm(&s.x.q));
    vals.extend(s.x.q.translation.iter());
    vals.extend(s.x.p.0.iter());
    vals.extend(rm(&s.desired.q));
    vals.extend(s.desired.q.translation.iter());
    vals.extend(s.desired.p.0.iter());
    vals.extend(s.wrench.0.iter());
    vals.push(s.lyapunov);
    let strs: Vec<String> = vals.iter().map(|v| format!("{v:e}")).collect();
    out.push_str(&strs.join(","));
    out.push('\n');
}

/// The summary's numbers.
pub struct Summary {
    pub pos_err: f64,
    pub att_err: f64,
    pub mom_err: f64,
    pub orders: f64,
    pub monotone: bool,
    pub increases: usize,
    pub largest_rise: f64,
    pub peak: [f64; 6],
}

/// Computes the summary from the samples.
/// Increases of `L` are ignored once it is below `floor` (round-off for the fixed step, the
/// integration error for the error-controlled method).
pub fn summarize(samples: &[SE3Sample], floor: f64) -> Summary {
    let last = samples.last().expect("a run has at least one sample");
    let l0 = samples[0].lyapunov;
    let increases = samples
        .windows(2)
        .filter(|w| w[1].lyapunov > w[0].lyapunov)
        .count();
    let largest_rise = samples
        .windows(2)
        .map(|w| w[1].lyapunov - w[0].lyapunov)
        .fold(0.0f64, f64::max);
    let monotone = samples
        .windows(2)
        .all(|w| w[0].lyapunov <= floor || w[1].lyapunov <= w[0].lyapunov);
    let mut peak = [0.0f64; 6];
    for s in samples {
        for (k, p) in peak.iter_mut().enumerate() {
            *p = p.max(s.wrench.get(k).abs());
        }
    }
    Summary {
        pos_err: (last.x.q.translation - last.desired.q.translation).norm(),
        att_err: last
            .desired
            .q
            .rotation
            .inverse()
            .compose(&last.x.q.rotation)
            .log()
            .0
            .norm(),
        mom_err: (last.x.p - last.desired.p).0.norm(),
        orders: (l0 / last.lyapunov.max(f64::MIN_POSITIVE)).log10(),
        monotone,
        increases,
        largest_rise,
        peak,
    }
}

/// Runs the simulation described by the flags.
pub fn run(args: &RunArgs) -> Result<(), String> {
    let scenario = scenario(args)?;
    let run = scenario
        .build()
        .map_err(|e| format!("invalid configuration: {e}"))?;
    let t0 = Instant::now();
    let mut samples = Vec::new();
    let (_, stats) = run
        .simulate(|s| samples.push(*s))
        .map_err(|e| format!("the simulation stopped: {e}; loosen the tolerances or the gains"))?;
    let wall = t0.elapsed();
    if !samples.iter().all(|s| s.lyapunov.is_finite()) {
        return Err(
            "the simulation diverged (non-finite state); reduce the step or the gains".into(),
        );
    }
    let out: &Path = &args.out;
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut csv = header();
    csv.push('\n');
    for s in &samples {
        row(s, &mut csv);
    }
    let write = |name: &str, data: &[u8]| {
        std::fs::write(out.join(name), data)
            .map_err(|e| format!("cannot write {}: {e}", out.join(name).display()))
    };
    write("trajectory.csv", csv.as_bytes())?;
    let mut files = vec!["trajectory.csv".to_string(), "manifest.json".to_string()];
    if !args.no_plots {
        files.extend(plots::all(out, &samples, &WRENCH_LIMITS)?);
    }
    let manifest = Manifest {
        generator: format!("kirchhoff {}", env!("CARGO_PKG_VERSION")),
        scenario,
        files,
    };
    write(
        "manifest.json",
        serde_json::to_string_pretty(&manifest)
            .map_err(|e| e.to_string())?
            .as_bytes(),
    )?;

    // L is quadratic in the state error: a relative integration error rtol moves it by about
    // rtol² L(0); below that, increases between samples are the integrator's, not the law's
    let (floor, floor_name) = match &run.adaptive {
        Some(a) => (
            (a.rtol * a.rtol * samples[0].lyapunov).max(ROUND_OFF),
            "the integration error",
        ),
        None => (ROUND_OFF, "round-off"),
    };
    let s = summarize(&samples, floor);
    let mut text = String::new();
    let _ = writeln!(
        text,
        "Kirchhoff: BlueROV2 Heavy tracking a helix ({} samples, {} s simulated)",
        samples.len(),
        scenario.integrator.horizon
    );
    let _ = writeln!(text, "  final position error  {:.3e} m", s.pos_err);
    let _ = writeln!(text, "  final attitude error  {:.3e} rad", s.att_err);
    let _ = writeln!(text, "  final momentum error  {:.3e}", s.mom_err);
    let _ = writeln!(
        text,
        "  Lyapunov function     {:.3e} -> {:.3e} ({:.1} orders of magnitude)",
        samples[0].lyapunov,
        samples.last().unwrap().lyapunov,
        s.orders
    );
    let _ = writeln!(
        text,
        "  L non-increasing      {} at every sample above {floor_name} ({floor:.0e}); {} increases in all{}",
        if s.monotone { "yes" } else { "NO" },
        s.increases,
        if s.increases > 0 {
            format!(", the largest {:.1e}", s.largest_rise)
        } else {
            String::new()
        }
    );
    let names = ["tau1", "tau2", "tau3", "f1", "f2", "f3"];
    let _ = write!(text, "  peak |wrench| / limit ");
    for k in 0..6 {
        let _ = write!(
            text,
            " {}={:.1}/{:.1}",
            names[k], s.peak[k], WRENCH_LIMITS[k]
        );
    }
    let _ = writeln!(text);
    let _ = match stats {
        Some(st) => writeln!(
            text,
            "  integrator            RKMK 5(4), {} steps ({} rejected), {} evaluations, steps {:.1e}..{:.1e} s",
            st.accepted, st.rejected, st.evaluations, st.smallest_step, st.largest_step
        ),
        None => writeln!(
            text,
            "  integrator            RKMK4, {} steps of {} s",
            run.settings.steps(),
            run.settings.step
        ),
    };
    let _ = writeln!(
        text,
        "  wall time (simulation) {:.1} ms",
        wall.as_secs_f64() * 1e3
    );
    let _ = writeln!(
        text,
        "  wrote {}: {}",
        out.display(),
        manifest.files.join(", ")
    );
    print!("{text}");
    Ok(())
}
