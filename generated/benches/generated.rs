//! `cargo bench -p kirchhoff-generated`: the generated `u` and `u + ∂u/∂(δθ, x, π, p)` against
//! the generic nalgebra implementation (`Tracker::control`, and dual numbers for the
//! Jacobian) in the same run. Every input is passed through `black_box` before each call and
//! every output after it.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use kirchhoff_dynamics::controller::Tracker;
use kirchhoff_dynamics::error::Desired;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::scenario::Scenario;
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6, Quaternion, Vector3};
use kirchhoff_lie::{Dual, Momentum, SE3, SE3Cotangent, SO3};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let run = Scenario::paper().build().expect("valid default scenario");
    let x = run.x0;
    let d = run.helix.desired(0.3);
    let t = run.tracker;
    let qa = x.q.rotation.to_quaternion().coords;
    let qda = d.q.rotation.to_quaternion().coords;
    let v3 = |v: Vector3<f64>| [v.x, v.y, v.z];
    let m3 = |m: &Matrix3<f64>| -> [[f64; 3]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
    };
    let (pi, p) = x.p.split();
    let (pid, pd) = d.p.split();
    let (taud, fd) = d.w.split();
    let q = [qa[0], qa[1], qa[2], qa[3]];
    let qd = [qda[0], qda[1], qda[2], qda[3]];
    let inv: [[f64; 6]; 6] =
        std::array::from_fn(|i| std::array::from_fn(|j| t.inertia.inverse()[(i, j)]));
    let (krp, krd, kxp, kxd) = (
        v3(t.gains.k_rp.diagonal()),
        m3(&t.gains.k_rd),
        m3(&t.gains.k_xp),
        m3(&t.gains.k_xd),
    );
    let (xx, pi, p, xd, pid, pd, taud, fd) = (
        v3(x.q.translation),
        v3(pi),
        v3(p),
        v3(d.q.translation),
        v3(pid),
        v3(pd),
        v3(taud),
        v3(fd),
    );

    // every argument of the benchmark signature through `black_box`, before each call
    macro_rules! signature {
        ($f:path) => {
            $f(
                black_box(&q),
                black_box(&xx),
                black_box(&pi),
                black_box(&p),
                black_box(&qd),
                black_box(&xd),
                black_box(&pid),
                black_box(&pd),
                black_box(&taud),
                black_box(&fd),
                black_box(&inv),
                black_box(&krp),
                black_box(&krd),
                black_box(&kxp),
                black_box(&kxd),
            )
        };
    }

    let mut g = c.benchmark_group("control law u");
    g.bench_function("generated f64", |b| {
        b.iter(|| black_box(signature!(kirchhoff_generated::f64::control_law)))
    });
    g.bench_function("generic nalgebra f64, prebuilt types", |b| {
        b.iter(|| black_box(black_box(&t).wrench(black_box(&x), black_box(&d))))
    });
    g.bench_function("generic nalgebra f64, from the same arrays", |b| {
        b.iter(|| {
            let (q, qd) = (black_box(&q), black_box(&qd));
            let v = |a: &[f64; 3]| Vector3::from(*black_box(a));
            let m = |a: &[[f64; 3]; 3]| Matrix3::from_fn(|i, j| black_box(a)[i][j]);
            let rot = |q: &[f64; 4]| {
                SO3::from_unit_quaternion_unchecked(&Quaternion::new(q[3], q[0], q[1], q[2]))
            };
            let xs = SE3Cotangent::new(SE3::new(rot(q), v(&xx)), Momentum::join(v(&pi), v(&p)));
            let ds = Desired {
                q: SE3::new(rot(qd), v(&xd)),
                p: Momentum::join(v(&pid), v(&pd)),
                w: Momentum::join(v(&taud), v(&fd)),
            };
            let inv = black_box(&inv);
            let inertia =
                Inertia::from_parts_unchecked(Matrix6::zeros(), Matrix6::from_fn(|i, j| inv[i][j]));
            let gains = SE3Gains {
                k_rp: Matrix3::from_diagonal(&v(&krp)),
                k_rd: m(&krd),
                k_xp: m(&kxp),
                k_xd: m(&kxd),
            };
            black_box(Tracker { inertia, gains }.wrench(&xs, &ds))
        })
    });
    g.finish();

    let dt = Tracker {
        inertia: t.inertia.cast::<Dual<f64>>(),
        gains: t.gains.cast::<Dual<f64>>(),
    };
    let c0 = |v: f64| Dual::constant(v);
    let dd = Desired {
        q: SE3::new(
            SO3::from_matrix_unchecked(d.q.rotation.matrix().map(c0)),
            d.q.translation.map(c0),
        ),
        p: Momentum(d.p.0.map(c0)),
        w: Momentum(d.w.0.map(c0)),
    };
    let mut g = c.benchmark_group("control law u and 6x12 Jacobian");
    g.bench_function("generated f64", |b| {
        b.iter(|| black_box(signature!(kirchhoff_generated::f64::control_law_jacobian)))
    });
    g.bench_function("generic nalgebra, 12 dual-number passes", |b| {
        b.iter(|| {
            let x = black_box(&x);
            let mut jac = [[0.0; 12]; 6];
            for j in 0..12 {
                let xs = kirchhoff_codegen::functions::perturb(x, j);
                let w = dt.wrench(&xs, black_box(&dd));
                for (k, row) in jac.iter_mut().enumerate() {
                    row[j] = w.0[k].du;
                }
            }
            black_box(jac)
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
