//! `cargo bench -p kirchhoff-lie`: group operations in f64, side by side with nalgebra's own
//! `Isometry3` product and inverse and `UnitQuaternion::exp`/`ln` in the same run.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use kirchhoff_lie::nalgebra::{Isometry3, Quaternion, UnitQuaternion, Vector3};
use kirchhoff_lie::{LieGroup, SE3, SO3, Twist};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let w = Twist(Vector3::new(0.3, -1.1, 0.7));
    let u = Twist::<f64, 6>::join(w.0, Vector3::new(1.0, 2.0, -0.5));
    let (r1, r2) = (SO3::exp(&w), SO3::exp(&Twist(Vector3::new(-0.2, 0.4, 2.0))));
    let (x1, x2) = (SE3::exp(&u), SE3::exp(&(u * -0.7)));
    let (i1, i2): (Isometry3<f64>, Isometry3<f64>) = (x1.into(), x2.into());
    let (q1, q2): (UnitQuaternion<f64>, UnitQuaternion<f64>) = (r1.into(), r2.into());

    let mut g = c.benchmark_group("compose");
    g.bench_function("kirchhoff SO3", |b| {
        b.iter(|| black_box(&r1).compose(black_box(&r2)))
    });
    g.bench_function("nalgebra UnitQuaternion", |b| {
        b.iter(|| black_box(q1) * black_box(q2))
    });
    g.bench_function("kirchhoff SE3", |b| {
        b.iter(|| black_box(&x1).compose(black_box(&x2)))
    });
    g.bench_function("nalgebra Isometry3", |b| {
        b.iter(|| black_box(i1) * black_box(i2))
    });
    g.finish();

    let mut g = c.benchmark_group("inverse");
    g.bench_function("kirchhoff SO3", |b| b.iter(|| black_box(&r1).inverse()));
    g.bench_function("nalgebra UnitQuaternion", |b| {
        b.iter(|| black_box(q1).inverse())
    });
    g.bench_function("kirchhoff SE3", |b| b.iter(|| black_box(&x1).inverse()));
    g.bench_function("nalgebra Isometry3", |b| b.iter(|| black_box(i1).inverse()));
    g.finish();

    let mut g = c.benchmark_group("exp");
    g.bench_function("kirchhoff SO3", |b| b.iter(|| SO3::exp(black_box(&w))));
    g.bench_function("nalgebra UnitQuaternion::exp", |b| {
        let q = Quaternion::from_imag(w.0 * 0.5);
        b.iter(|| black_box(q).exp())
    });
    g.bench_function("kirchhoff SE3", |b| b.iter(|| SE3::exp(black_box(&u))));
    g.finish();

    let mut g = c.benchmark_group("log");
    g.bench_function("kirchhoff SO3", |b| b.iter(|| black_box(&r1).log()));
    g.bench_function("nalgebra UnitQuaternion::ln", |b| {
        b.iter(|| black_box(q1).ln())
    });
    g.bench_function("kirchhoff SE3", |b| b.iter(|| black_box(&x1).log()));
    g.finish();

    let mut g = c.benchmark_group("adjoint");
    g.bench_function("kirchhoff SE3 Ad_X u", |b| {
        b.iter(|| black_box(&x1).adjoint(black_box(&u)))
    });
    g.bench_function("kirchhoff SE3 Ad_X matrix", |b| {
        b.iter(|| black_box(&x1).adjoint_matrix())
    });
    g.bench_function("kirchhoff SO3 Ad_R u", |b| {
        b.iter(|| black_box(&r1).adjoint(black_box(&w)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
