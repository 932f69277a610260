//! The allocation's box-constrained quadratic program solved by the interior point solver
//! `clarabel`: the reference of the allocation test and the baseline of the dynamics benchmark
//! (which includes this file with `#[path]`).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};
use kirchhoff_dynamics::allocation::BoxLeastSquares;
use kirchhoff_lie::Wrench;

/// `min ½ tᵀ H t + gᵀ t` over `lo ≤ t ≤ hi`, the problem of [`BoxLeastSquares::problem`]: set up
/// and solved (as a per-call allocator would), at clarabel's default tolerances or, given
/// `tolerance`, with its gap and feasibility tolerances set to it. The solution, or clarabel's
/// status where it is not `Solved`.
pub fn solve(
    a: &BoxLeastSquares<8>,
    w: &Wrench<f64, 6>,
    (lo, hi): (&[f64; 8], &[f64; 8]),
    tolerance: Option<f64>,
) -> Result<[f64; 8], SolverStatus> {
    let (h, g) = a.problem(w);
    let upper: Vec<[f64; 8]> = (0..8)
        .map(|i| std::array::from_fn(|j| if j >= i { h[(i, j)] } else { 0.0 }))
        .collect();
    // t ≤ hi and -t ≤ -lo
    let rows: Vec<[f64; 8]> = (0..16)
        .map(|r| {
            std::array::from_fn(|j| {
                if j == r % 8 {
                    if r < 8 { 1.0 } else { -1.0 }
                } else {
                    0.0
                }
            })
        })
        .collect();
    let b: Vec<f64> = (0..16)
        .map(|r| if r < 8 { hi[r] } else { -lo[r - 8] })
        .collect();
    let mut settings = DefaultSettingsBuilder::default();
    settings.verbose(false);
    if let Some(tol) = tolerance {
        settings.tol_gap_abs(tol).tol_gap_rel(tol).tol_feas(tol);
    }
    let mut s = DefaultSolver::new(
        &CscMatrix::from(&upper),
        &g,
        &CscMatrix::from(&rows),
        &b,
        &[NonnegativeConeT(16)],
        settings.build().expect("valid clarabel settings"),
    )
    .expect("a well-posed problem");
    s.solve();
    match s.solution.status {
        SolverStatus::Solved => Ok(std::array::from_fn(|i| s.solution.x[i])),
        other => Err(other),
    }
}
