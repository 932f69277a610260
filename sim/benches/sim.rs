//! `cargo bench -p kirchhoff-sim`: the whole default scenario (30 s at 1 kHz, RKMK4; and
//! error-controlled, RKMK 5(4)) beside `bluerov2-realistic` over the same 30 s, one controller
//! evaluation side by side with one evaluation of the vector field (the baseline), and one
//! allocation by each method (the saturation-aware one on wrenches within reach and beyond it).
#![allow(missing_docs)]

#[path = "../../dynamics/tests/dynamics/clarabel.rs"]
mod clarabel;

use criterion::{Criterion, criterion_group, criterion_main};
use kirchhoff_dynamics::model::Plant;
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_sim::scenario::{Method, Scenario};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let run = Scenario::paper().build().expect("valid default scenario");
    let x = run.x0;
    let d = run.helix.desired(0.3);
    let w = run.tracker.control(&x, &d).wrench;

    let mut g = c.benchmark_group("one evaluation");
    g.bench_function("controller (generic, f64)", |b| {
        b.iter(|| run.tracker.wrench(black_box(&x), black_box(&d)))
    });
    g.bench_function("component law eq:tau_input (f64)", |b| {
        b.iter(|| {
            kirchhoff_dynamics::equal_forms::se3_component_law(
                black_box(&x),
                black_box(&d),
                &run.tracker.inertia,
                &run.tracker.gains,
            )
        })
    });
    lanes::<2>(&mut g, &run, &x, &d);
    lanes::<4>(&mut g, &run, &x, &d);
    lanes::<8>(&mut g, &run, &x, &d);
    g.bench_function("vector field (baseline)", |b| {
        b.iter(|| run.plant.rates(black_box(&x), black_box(&w)))
    });
    g.finish();

    let mut g = c.benchmark_group("scenario");
    g.sample_size(20);
    g.bench_function("paper scenario, 30 s at 1 kHz, RKMK4", |b| {
        b.iter(|| {
            run.simulate(|s| {
                black_box(s);
            })
        })
    });
    let mut adaptive = Scenario::paper();
    adaptive.integrator.method = Method::Rkmk45;
    let adaptive = adaptive.build().expect("valid scenario");
    g.bench_function(
        "paper scenario, 30 s, RKMK 5(4) at rtol 1e-7, atol 1e-9",
        |b| {
            b.iter(|| {
                adaptive.simulate(|s| {
                    black_box(s);
                })
            })
        },
    );
    let mut realistic = kirchhoff_sim::realistic::RealisticScenario::bluerov2();
    realistic.integrator.horizon = 30.0;
    let realistic = realistic.build().expect("valid scenario");
    g.bench_function(
        "bluerov2-realistic, 30 s: 100 Hz control, 400 Hz RKMK4 plant, allocation, observer",
        |b| b.iter(|| realistic.simulate(|s| black_box(s).base.t < 0.0)),
    );
    g.finish();

    use kirchhoff_dynamics::allocation::{Allocator, BoxLeastSquares, PseudoInverse};
    use kirchhoff_dynamics::vehicle::bluerov2;
    use kirchhoff_lie::Wrench;
    let th = bluerov2::thrusters();
    let (lo, hi) = th.bounds();
    let pinv = PseudoInverse::new(th).expect("full rank");
    let boxed = BoxLeastSquares::attitude_first(th);
    let within = Wrench::from_fn(|i| [5.0, -3.0, 4.0, 30.0, -20.0, 40.0][i]);
    let beyond =
        Wrench::from_fn(|i| 2.0 * bluerov2::WRENCH_LIMITS[i] * [1.0, -0.5, 0.8, 1.0, 0.3, -1.0][i]);
    let mut g = c.benchmark_group("allocation, 8 thrusters");
    g.bench_function("pseudo-inverse, clipped", |b| {
        b.iter(|| pinv.allocate(black_box(&within)))
    });
    g.bench_function("box least squares, within reach", |b| {
        b.iter(|| boxed.allocate(black_box(&within)))
    });
    g.bench_function("box least squares, twice the capability", |b| {
        b.iter(|| boxed.allocate(black_box(&beyond)))
    });
    // the same problem by the interior point solver the active-set method is tested against
    g.bench_function("clarabel (the same QP), twice the capability", |b| {
        b.iter(|| clarabel::solve(&boxed, black_box(&beyond), (&lo, &hi), None))
    });
    g.finish();
}

/// The generic law over `Lanes<f64, L>`: `L` states per call.
fn lanes<const L: usize>(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    run: &kirchhoff_sim::scenario::Run,
    x: &kirchhoff_lie::SE3Cotangent<f64>,
    d: &kirchhoff_dynamics::tracking_error::Desired<kirchhoff_lie::SE3<f64>, 6>,
) {
    use kirchhoff_lie::Pack;
    let t = Pack::pack(&[run.tracker; L]);
    let xs = Pack::pack(&[*x; L]);
    let ds = Pack::pack(&[*d; L]);
    g.bench_function(
        format!("controller (generic, Lanes<f64, {L}>, {L} states)"),
        |b| b.iter(|| t.wrench(black_box(&xs), black_box(&ds))),
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
