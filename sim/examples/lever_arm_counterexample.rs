//! The counterexample of `docs/errata.md` ("The lever arm and convergence"), to a long horizon:
//! the paper's law on a climbing helix from a state inside its certified set `{L < c*}`,
//! integrated by RKMK 5(4) and by RKMK4 at a fixed step below the explicit stability limit,
//! against the body-frame law from the same state. Prints `L` and the position error at a few
//! times: the paper's `L` levels off near 13, the body-frame `L_B` falls to round-off.
//!
//! `cargo run --release -p kirchhoff-sim --example lever_arm_counterexample [HORIZON_S]`
//! (150 s by default, about a minute: RKMK4 needs steps of 2.5 µs at `|x_d| = 78 m`)

use kirchhoff_dynamics::body_frame::ErrorFrame;
use kirchhoff_sim::config;
use kirchhoff_sim::scenario::{IntegratorParams, Scenario};
use std::path::Path;

type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

/// `(t, L, position error)` at the sample times closest to `times`.
fn run(s: &Scenario, times: &[f64]) -> Result<Vec<(f64, f64, f64)>> {
    let mut out = Vec::new();
    let mut next = 0;
    s.build()?.simulate(|x| {
        if next < times.len() && x.t >= times[next] - 1e-9 {
            let e = (x.x.q.translation - x.desired.q.translation).norm();
            out.push((x.t, x.lyapunov, e));
            next += 1;
        }
    })?;
    Ok(out)
}

fn main() -> Result<()> {
    let horizon: f64 = match std::env::args().nth(1) {
        Some(h) => h.parse()?,
        None => 150.0,
    };
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/lever-arm-counterexample.toml");
    let base = config::load(&file)?;
    let times: Vec<f64> = [
        0.0, 10.0, 20.0, 50.0, 100.0, 150.0, 300.0, 600.0, 1000.0, 3000.0,
    ]
    .into_iter()
    .filter(|t| *t <= horizon)
    .chain(core::iter::once(horizon))
    .collect();

    let mut adaptive = base;
    adaptive.integrator.horizon = horizon;
    adaptive.integrator.rtol = 1e-9;
    adaptive.integrator.atol = 1e-11;
    let mut fixed = base;
    fixed.integrator = IntegratorParams::rkmk4(2.5e-6, horizon, 40_000);
    let mut body = adaptive;
    body.controller.frame = ErrorFrame::Body;
    println!(
        "hypotheses: the paper's law {:?}, the body-frame law {:?}",
        base.hypotheses(),
        body.hypotheses()
    );
    let a = run(&adaptive, &times)?;
    let f = run(&fixed, &times)?;
    let b = run(&body, &times)?;
    println!(
        "| t (s) | L, paper's law, RKMK 5(4) | L, RKMK4 at 2.5 µs | position error (m) | L_B, body-frame law | position error (m) |"
    );
    println!("| ---: | ---: | ---: | ---: | ---: | ---: |");
    for ((a, f), b) in a.iter().zip(&f).zip(&b) {
        println!(
            "| {:.0} | {:.6} | {:.6} | {:.3} | {:.3e} | {:.1e} |",
            a.0, a.1, f.1, a.2, b.1, b.2
        );
    }
    // what the table shows, checked: the integrators agree, the paper's L stays above 70 % of
    // L(0) (it levels off near 73 %), and the body-frame L_B has fallen by ten orders
    let (l0, lb0) = (a[0].1, b[0].1);
    if let Some(x) = a
        .iter()
        .zip(&f)
        .find(|(a, f)| (a.1 - f.1).abs() > 1e-8 * l0)
    {
        return Err(format!(
            "the integrators disagree at t = {}: {} and {}",
            x.0.0, x.0.1, x.1.1
        )
        .into());
    }
    let (l_end, lb_end) = (a[a.len() - 1].1, b[b.len() - 1].1);
    if horizon >= 20.0 && !(l_end > 0.7 * l0 && lb_end < 1e-10 * lb0) {
        return Err(format!(
            "no stall against convergence: L {l0} -> {l_end}, L_B {lb0} -> {lb_end}"
        )
        .into());
    }
    Ok(())
}
