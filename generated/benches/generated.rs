//! `cargo bench -p kirchhoff-generated`: the generated `u` and `u + ∂u/∂(δθ, x, π, p)` against
//! the generic nalgebra implementation (`Tracker::wrench`, and dual numbers for the Jacobian) in
//! the same run. Every input is passed through `black_box` before each call and every output
//! after it; the two `u` functions on the benchmark signature sit behind the same kind of call
//! boundary (`#[inline(never)]`), built with one codegen unit (the workspace's bench profile).
//! The generated `u` is measured on the positional signature other generators are compared on
//! (`control_law_positional`, a wrapper) and on its argument struct.
#![allow(missing_docs, clippy::too_many_arguments)]

use criterion::{Criterion, criterion_group, criterion_main};
use kirchhoff_codegen::StoreArguments;
use kirchhoff_dynamics::controller::Tracker;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6, Quaternion, Vector3};
use kirchhoff_lie::{Dual, Momentum, SE3, SE3Cotangent, SO3};
use kirchhoff_sim::scenario::Scenario;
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

    let args = kirchhoff_generated::f64::TrackingArgs::from_storage(
        &kirchhoff_generated_functions::tracking_args(&x, &d, &t)
            .storage()
            .try_into()
            .expect("the generated struct's length"),
    );
    let mut g = c.benchmark_group("control law u");
    g.bench_function("generated f64", |b| {
        b.iter(|| black_box(signature!(generated_control_law)))
    });
    g.bench_function("generated f64, argument struct", |b| {
        b.iter(|| black_box(generated_control_law_struct(black_box(&args))))
    });
    g.bench_function("generic nalgebra f64, prebuilt types", |b| {
        b.iter(|| black_box(black_box(&t).wrench(black_box(&x), black_box(&d))))
    });
    g.bench_function("generic nalgebra f64, from the same arrays", |b| {
        b.iter(|| black_box(signature!(generic_control_law)))
    });
    g.finish();

    // the lanes form: time per state for L = 1 (the scalar function), 2, 4, 8, f64 and f32
    let storage: [f64; kirchhoff_generated::f64::TrackingArgs::LEN] =
        kirchhoff_generated_functions::tracking_args(&x, &d, &t)
            .storage()
            .try_into()
            .expect("length");
    macro_rules! lanes {
        ($g:ident, $name:literal, $s:ident, $ty:ty, $($m:ident, $w:literal);*) => {{
            use kirchhoff_generated::$s as one;
            let a = one::TrackingArgs::from_storage(&storage.map(|v| v as $ty));
            let mut g = c.benchmark_group($name);
            g.throughput(criterion::Throughput::Elements(1));
            g.bench_function("L = 1 (the scalar function)", |b| {
                b.iter(|| black_box(one::control_law(black_box(&a))))
            });
            $(
                let states = [a; $w];
                let l = kirchhoff_generated::$m::TrackingArgs::from_lanes(&states);
                g.throughput(criterion::Throughput::Elements($w));
                g.bench_function(concat!("L = ", stringify!($w)), |b| {
                    b.iter(|| black_box(kirchhoff_generated::$m::control_law(black_box(&l))))
                });
            )*
            g.finish();
        }};
    }
    lanes!(g, "u per state, f64 lanes", f64, f64, f64x2, 2; f64x4, 4; f64x8, 8);
    lanes!(g, "u per state, f32 lanes", f32, f32, f32x2, 2; f32x4, 4; f32x8, 8);

    let (dt, dd) = (t.cast::<Dual<f64>>(), d.cast::<Dual<f64>>());
    let mut g = c.benchmark_group("control law u and 6x12 Jacobian");
    g.bench_function("generated f64", |b| {
        b.iter(|| {
            black_box(signature!(
                kirchhoff_generated::f64::control_law_jacobian_positional
            ))
        })
    });
    g.bench_function("generic nalgebra, 12 dual-number passes", |b| {
        b.iter(|| {
            let x = black_box(&x);
            let mut jac = [[0.0; 12]; 6];
            for j in 0..12 {
                let xs = kirchhoff_generated_functions::perturb(x, j);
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

/// The generated `u` behind a call boundary, as [`generic_control_law`] is.
#[inline(never)]
fn generated_control_law(
    q: &[f64; 4],
    x: &[f64; 3],
    pi: &[f64; 3],
    p: &[f64; 3],
    q_d: &[f64; 4],
    x_d: &[f64; 3],
    pi_d: &[f64; 3],
    p_d: &[f64; 3],
    tau_d: &[f64; 3],
    f_d: &[f64; 3],
    i_inv: &[[f64; 6]; 6],
    k_rp: &[f64; 3],
    k_rd: &[[f64; 3]; 3],
    k_xp: &[[f64; 3]; 3],
    k_xd: &[[f64; 3]; 3],
) -> [f64; 6] {
    kirchhoff_generated::f64::control_law_positional(
        q, x, pi, p, q_d, x_d, pi_d, p_d, tau_d, f_d, i_inv, k_rp, k_rd, k_xp, k_xd,
    )
}

/// The generated `u` on its argument struct, behind the same call boundary.
#[inline(never)]
fn generated_control_law_struct(a: &kirchhoff_generated::f64::TrackingArgs) -> [f64; 6] {
    kirchhoff_generated::f64::control_law(a)
}

/// The generic law (`Tracker::wrench`) on the benchmark signature: the same arrays in, the
/// nalgebra types built from them, `u` out.
#[inline(never)]
fn generic_control_law(
    q: &[f64; 4],
    x: &[f64; 3],
    pi: &[f64; 3],
    p: &[f64; 3],
    q_d: &[f64; 4],
    x_d: &[f64; 3],
    pi_d: &[f64; 3],
    p_d: &[f64; 3],
    tau_d: &[f64; 3],
    f_d: &[f64; 3],
    i_inv: &[[f64; 6]; 6],
    k_rp: &[f64; 3],
    k_rd: &[[f64; 3]; 3],
    k_xp: &[[f64; 3]; 3],
    k_xd: &[[f64; 3]; 3],
) -> [f64; 6] {
    let v = |a: &[f64; 3]| Vector3::from(*a);
    let m = |a: &[[f64; 3]; 3]| Matrix3::from_fn(|i, j| a[i][j]);
    let rot = |q: &[f64; 4]| {
        SO3::from_unit_quaternion_unchecked(&Quaternion::new(q[3], q[0], q[1], q[2]))
    };
    let xs = SE3Cotangent::new(SE3::new(rot(q), v(x)), Momentum::join(v(pi), v(p)));
    let ds = Desired {
        q: SE3::new(rot(q_d), v(x_d)),
        p: Momentum::join(v(pi_d), v(p_d)),
        w: Momentum::join(v(tau_d), v(f_d)),
    };
    let inertia =
        Inertia::from_parts_unchecked(Matrix6::zeros(), Matrix6::from_fn(|i, j| i_inv[i][j]));
    let gains = SE3Gains {
        k_rp: Matrix3::from_diagonal(&v(k_rp)),
        k_rd: m(k_rd),
        k_xp: m(k_xp),
        k_xd: m(k_xd),
    };
    let w = Tracker { inertia, gains }.wrench(&xs, &ds).0;
    [w[0], w[1], w[2], w[3], w[4], w[5]]
}

criterion_group!(benches, bench);
criterion_main!(benches);
