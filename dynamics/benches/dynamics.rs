//! `cargo bench -p kirchhoff-dynamics`: the whole default scenario (30 s at 1 kHz, RKMK4; and
//! error-controlled, RKMK 5(4)), and
//! one controller evaluation side by side with one evaluation of the vector field (the baseline).
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use kirchhoff_dynamics::model::Plant;
use kirchhoff_dynamics::scenario::{Method, Scenario};
use kirchhoff_dynamics::trajectory::Trajectory;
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
            kirchhoff_dynamics::reference::se3_component_law(
                black_box(&x),
                black_box(&d),
                &run.tracker.inertia,
                &run.tracker.gains,
            )
        })
    });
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
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
