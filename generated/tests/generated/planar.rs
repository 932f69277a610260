//! The planar law, generated through the public API alone (`kirchhoff_generated_functions::planar`):
//! the generated f64 and f32 functions against the generic `Tracker::wrench` on SE(2), and the
//! Jacobian against dual numbers of the generic code (the state moved by the library's own
//! `exp` over dual numbers, an independent path from the generator's perturbation) and against
//! central finite differences.
#![allow(clippy::needless_range_loop)] // Jacobian columns are indexed by direction

use super::common::derivative;
use super::common::{close, planar_args, ulps_of_scale};
use kirchhoff_codegen::StoreArguments;
use kirchhoff_generated::{f32 as g32, f64 as g64};
use kirchhoff_generated_functions::planar::PlanarArgs;
use kirchhoff_lie::{Dual, LieGroup, Momentum, SE2, SE2Cotangent, SO2, Twist};
use proptest::prelude::*;

fn generated(a: &PlanarArgs<f64>) -> g64::PlanarArgs {
    g64::PlanarArgs::from_storage(&a.storage().try_into().unwrap())
}

fn generic(a: &PlanarArgs<f64>) -> [f64; 3] {
    let (x, d, t) = a.values();
    let w = t.wrench(&x, &d);
    [w.0[0], w.0[1], w.0[2]]
}

/// The state over dual numbers moved along coordinate `j` of `(δθ, δv₁, δv₂, π, p₁, p₂)`:
/// `Q exp(ε e_j)` by the library's exponential, the momentum plainly.
fn moved_dual(x: &SE2Cotangent<f64>, j: usize) -> SE2Cotangent<Dual<f64>> {
    let c = Dual::constant;
    let q = SE2::new(
        SO2::from_complex_unchecked(c(x.q.rotation.re()), c(x.q.rotation.im())),
        x.q.translation.map(c),
    );
    let mut p = Momentum(x.p.0.map(c));
    let mut xi = Twist::<Dual<f64>, 3>::zero();
    if j < 3 {
        xi.0[j] = Dual::new(0.0, 1.0);
    } else {
        p.0[j - 3].du = 1.0;
    }
    SE2Cotangent::new(q.compose(&SE2::exp(&xi)), p)
}

fn moved(x: &SE2Cotangent<f64>, j: usize, h: f64) -> SE2Cotangent<f64> {
    let mut y = *x;
    if j < 3 {
        y.q =
            x.q.compose(&SE2::exp(&Twist::from_fn(|i| if i == j { h } else { 0.0 })));
    } else {
        y.p.0[j - 3] += h;
    }
    y
}

proptest! {
    /// Values: the generated f64 law within a few ulps of the generic law's scale (asserted 16;
    /// seen 0 in 13,000 cases: the same operations), the value next to the Jacobian within 64
    /// (seen 33: it is the primal part of the dual-number trace, factored), f32 within 64 f32
    /// ulps of f64 on the f32-rounded arguments' scale.
    #[test]
    fn planar_law_equals_the_generic_law(a in planar_args()) {
        let want = generic(&a);
        let got = g64::planar_law(&generated(&a));
        let ulps = ulps_of_scale(&got, &want, f64::EPSILON);
        prop_assert!(ulps <= 16.0, "{ulps:.1} ulps");
        let (u, _) = g64::planar_law_jacobian(&generated(&a));
        let ju = ulps_of_scale(&u, &want, f64::EPSILON);
        prop_assert!(ju <= 64.0, "{ju:.1} ulps");
        let s32: Vec<f32> = a.storage().iter().map(|x| *x as f32).collect();
        let w32 = g32::planar_law(&g32::PlanarArgs::from_storage(&s32[..].try_into().unwrap()));
        let rounded = PlanarArgs::<f64>::read_rounded(&a);
        let single = ulps_of_scale(&w32.map(f64::from), &generic(&rounded), f64::from(f32::EPSILON));
        prop_assert!(single <= 64.0, "f32: {single:.1} f32 ulps");
    }

    #[test]
    fn planar_jacobian_equals_dual_numbers_and_finite_differences(a in planar_args()) {
        let (_, jac) = g64::planar_law_jacobian(&generated(&a));
        let (x, d, t) = a.values();
        let dd = d.cast();
        let dt = t.cast();
        let h = 1e-3;
        for j in 0..6 {
            let col: Vec<f64> = (0..3).map(|r| jac[r][j]).collect();
            let dual: Vec<f64> = dt.wrench(&moved_dual(&x, j), &dd).0.iter().map(|v| v.du).collect();
            close(&col, &dual, 1e-12).map_err(|e| TestCaseError::fail(format!("column {j} vs dual: {e}")))?;
            let fd = derivative(|s| t.wrench(&moved(&x, j, s), &d).0.as_slice().to_vec(), h);
            close(&col, &fd, 1e-6).map_err(|e| TestCaseError::fail(format!("column {j} vs finite differences: {e}")))?;
        }
    }
}

trait Rounded {
    fn read_rounded(a: &Self) -> Self;
}
impl Rounded for PlanarArgs<f64> {
    /// The arguments rounded to f32 (as f64).
    fn read_rounded(a: &Self) -> Self {
        let s: Vec<f64> = a.storage().iter().map(|x| *x as f32 as f64).collect();
        kirchhoff_codegen::Arguments::read(&s)
    }
}
