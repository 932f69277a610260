//! A counting global allocator (`allocation-counter`) sees zero allocations per call of every
//! generated function.

use std::hint::black_box;

#[test]
fn zero_allocations_per_call() {
    use kirchhoff_generated::f64 as g;
    let storage: [f64; g::TrackingArgs::LEN] = std::array::from_fn(|i| 0.1 + i as f64 * 0.01);
    let a = g::TrackingArgs::from_storage(&storage);
    let l: [f64; g::LyapunovArgs::LEN] = std::array::from_fn(|i| 0.2 + i as f64 * 0.01);
    let l = g::LyapunovArgs::from_storage(&l);
    let p: [f64; g::PlanarArgs::LEN] = std::array::from_fn(|i| 0.3 + i as f64 * 0.01);
    let p = g::PlanarArgs::from_storage(&p);
    let info = allocation_counter::measure(|| {
        for _ in 0..100 {
            let (a, l, p) = (black_box(&a), black_box(&l), black_box(&p));
            black_box(g::control_law(a));
            black_box(g::control_law_jacobian(a));
            black_box(g::lyapunov(l));
            black_box(g::lyapunov_gradient(l));
            black_box(g::closed_loop(a));
            black_box(g::closed_loop_jacobian(a));
            black_box(g::planar_law(p));
            black_box(g::planar_law_jacobian(p));
        }
    });
    assert_eq!(info.count_total, 0, "the generated functions allocated");
    // the counter itself works: a Vec allocates
    let info = allocation_counter::measure(|| {
        black_box(vec![1u8; 16]);
    });
    assert!(info.count_total >= 1);
}
