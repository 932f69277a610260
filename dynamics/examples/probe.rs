//! probe
use kirchhoff_dynamics::scenario::Scenario;
fn main() {
    let args: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    let mut s = Scenario::paper();
    if args.len() >= 4 {
        let d = |k: f64| [[k, 0.0, 0.0], [0.0, k, 0.0], [0.0, 0.0, k]];
        s.gains.k_rp = d(args[0]); s.gains.k_rd = d(args[1]); s.gains.k_xp = d(args[2]); s.gains.k_xd = d(args[3]);
    }
    if args.len() >= 5 { s.integrator.horizon = args[4]; }
    let run = s.build().unwrap();
    let t0 = std::time::Instant::now();
    let v = run.samples();
    let el = t0.elapsed();
    let mut inc = 0; let mut first_inc = None;
    for w in v.windows(2) { if w[1].lyapunov > w[0].lyapunov { inc += 1; if first_inc.is_none() { first_inc = Some((w[1].t, w[0].lyapunov)); } } }
    if std::env::var("VERBOSE").is_ok() { for s in v.iter().step_by(100) { println!("t={:5.1} L={:.3e} peak_tau={:.1}", s.t, s.lyapunov, s.wrench.0.abs().max()); } }
    println!("final L {:.3e}, increases {inc}, first {:?}, wall {:?}", v.last().unwrap().lyapunov, first_inc, el);
    let peak = v.iter().map(|s| s.wrench.0.abs().max()).fold(0.0, f64::max);
    println!("peak wrench {peak}");
}
