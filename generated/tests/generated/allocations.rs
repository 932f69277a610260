//! A counting global allocator (`allocation-counter`) sees zero allocations per call of every
//! generated function.

use std::hint::black_box;

#[test]
fn zero_allocations_per_call() {
    let q = [0.1, -0.2, 0.3, (1.0f64 - 0.14).sqrt()];
    let v = [0.5, -1.0, 2.0];
    let i6: [[f64; 6]; 6] =
        std::array::from_fn(|i| std::array::from_fn(|j| if i == j { 0.1 } else { 0.0 }));
    let k = [[2.0, 0.1, 0.0], [0.1, 3.0, 0.0], [0.0, 0.0, 4.0]];
    let info = allocation_counter::measure(|| {
        for _ in 0..100 {
            let a = (black_box(&q), black_box(&v), black_box(&i6), black_box(&k));
            black_box(kirchhoff_generated::f64::control_law(
                a.0, a.1, a.1, a.1, a.0, a.1, a.1, a.1, a.1, a.1, a.2, a.1, a.3, a.3, a.3,
            ));
            black_box(kirchhoff_generated::f64::control_law_jacobian(
                a.0, a.1, a.1, a.1, a.0, a.1, a.1, a.1, a.1, a.1, a.2, a.1, a.3, a.3, a.3,
            ));
            black_box(kirchhoff_generated::f64::lyapunov_gradient(
                a.0, a.1, a.1, a.1, a.0, a.1, a.1, a.1, a.2, a.1, a.3,
            ));
            black_box(kirchhoff_generated::f64::closed_loop_jacobian(
                a.0, a.1, a.1, a.1, a.0, a.1, a.1, a.1, a.1, a.1, a.2, a.1, a.3, a.3, a.3,
            ));
        }
    });
    assert_eq!(info.count_total, 0, "the generated functions allocated");
    // the counter itself works: a Vec allocates
    let info = allocation_counter::measure(|| {
        black_box(vec![1u8; 16]);
    });
    assert!(info.count_total >= 1);
}
