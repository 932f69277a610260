//! Thrust allocation: from the wrench the controller asks for to thrusts the thrusters can give,
//! and the wrench they then give (what the plant receives).
//!
//! * [`PseudoInverse`]: `t = B⁺ W` with `B⁺ = Bᵀ(BBᵀ)⁻¹`, the least-norm thrusts, then each
//!   clipped to its bounds (the usual allocation of autopilots; once a thrust clips, the
//!   achieved wrench `B clip(B⁺W)` can point anywhere);
//! * [`BoxLeastSquares`]: the thrusts within their bounds whose wrench is closest to `W` in the
//!   weighted norm `‖B t - W‖²_Q`, `Q = diag(q_τ I, q_f I)`: with the default `q_τ / q_f = 100`
//!   attitude comes before position (the torque error costs a hundred times the force error of
//!   the same size), and a wrench within reach is met exactly. A tiny `ε ‖t‖²` (relative
//!   `1e-9`) makes the solution unique (eight thrusters, six axes). Solved exactly by a primal
//!   active-set method ([`solve_box_qp`]: finite, no allocation; tested against the interior
//!   point solver `clarabel`).

use crate::validation::ParameterError;
use crate::vehicle::thrusters::{Thrusters, wrench_of};
use kirchhoff_lie::Wrench;
use kirchhoff_lie::nalgebra::{Matrix6, SMatrix};

/// Thrusts and the wrench they give.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation<const M: usize> {
    /// The thrusts (N), within their bounds.
    pub thrusts: [f64; M],
    /// The wrench `B t` they give (body frame, rotation first).
    pub wrench: Wrench<f64, 6>,
    /// Whether some thrust is at a bound.
    pub saturated: bool,
}

/// An allocation method.
pub trait Allocator<const M: usize> {
    /// The thrusts for a commanded wrench.
    fn allocate(&self, w: &Wrench<f64, 6>) -> Allocation<M>;
}

fn finish<const M: usize>(
    th: &Thrusters<M>,
    b: &SMatrix<f64, 6, M>,
    thrusts: [f64; M],
) -> Allocation<M> {
    let (lo, hi) = th.bounds();
    let tol = 1e-9;
    let saturated = (0..M).any(|i| thrusts[i] <= lo[i] + tol || thrusts[i] >= hi[i] - tol);
    Allocation {
        thrusts,
        wrench: wrench_of(b, &thrusts),
        saturated,
    }
}

/// The clipped pseudo-inverse allocation.
#[derive(Clone, Copy, Debug)]
pub struct PseudoInverse<const M: usize> {
    thrusters: Thrusters<M>,
    b: SMatrix<f64, 6, M>,
    pinv: SMatrix<f64, M, 6>,
}

impl<const M: usize> PseudoInverse<M> {
    /// For thrusters that can produce every wrench direction ([`Thrusters::full_rank`];
    /// [`ParameterError::ThrustersRankDeficient`] otherwise).
    ///
    /// # Errors
    ///
    /// [`ParameterError`]
    /// ([`ThrustersRankDeficient`](ParameterError::ThrustersRankDeficient))
    /// when the thrusters cannot produce every wrench direction.
    pub fn new(thrusters: Thrusters<M>) -> Result<Self, ParameterError> {
        let (bbt, min_eigenvalue, max_eigenvalue) = thrusters.full_rank()?;
        let inv = bbt
            .try_inverse()
            .ok_or(ParameterError::ThrustersRankDeficient {
                min_eigenvalue,
                max_eigenvalue,
            })?;
        let b = thrusters.allocation_matrix();
        Ok(Self {
            thrusters,
            b,
            pinv: b.transpose() * inv,
        })
    }
}

impl<const M: usize> Allocator<M> for PseudoInverse<M> {
    fn allocate(&self, w: &Wrench<f64, 6>) -> Allocation<M> {
        let t = self.pinv * w.0;
        let (lo, hi) = self.thrusters.bounds();
        finish(
            &self.thrusters,
            &self.b,
            core::array::from_fn(|i| t[i].clamp(lo[i], hi[i])),
        )
    }
}

/// The saturation-aware allocation: weighted box-constrained least squares.
#[derive(Clone, Copy, Debug)]
pub struct BoxLeastSquares<const M: usize> {
    thrusters: Thrusters<M>,
    /// `B`.
    b: SMatrix<f64, 6, M>,
    /// `BᵀQB + εI`.
    h: SMatrix<f64, M, M>,
    /// `BᵀQ`.
    btq: SMatrix<f64, M, 6>,
}

impl<const M: usize> BoxLeastSquares<M> {
    /// With priority weights `(q_τ, q_f)` on the torque and force errors (both positive).
    pub fn new(thrusters: Thrusters<M>, torque_weight: f64, force_weight: f64) -> Self {
        let b = thrusters.allocation_matrix();
        let q = Matrix6::from_diagonal(&kirchhoff_lie::nalgebra::Vector6::new(
            torque_weight,
            torque_weight,
            torque_weight,
            force_weight,
            force_weight,
            force_weight,
        ));
        let btq = b.transpose() * q;
        let mut h = btq * b;
        let eps = 1e-9 * h.trace() / M as f64;
        for i in 0..M {
            h[(i, i)] += eps;
        }
        Self {
            thrusters,
            b,
            h,
            btq,
        }
    }

    /// Attitude before position: `q_τ = 100`, `q_f = 1`.
    pub fn attitude_first(thrusters: Thrusters<M>) -> Self {
        Self::new(thrusters, 100.0, 1.0)
    }

    /// The objective `½ tᵀHt + gᵀt` of a thrust vector for a wrench (for tests: equal to
    /// `½‖Bt - W‖²_Q + ½ε‖t‖²` up to a constant).
    pub fn objective(&self, w: &Wrench<f64, 6>, t: &[f64; M]) -> f64 {
        let t = SMatrix::<f64, M, 1>::from(*t);
        let g = -(self.btq * w.0);
        0.5 * (t.transpose() * self.h * t)[(0, 0)] + g.dot(&t)
    }

    /// The quadratic program's data `(H, g)` for a wrench.
    pub fn problem(&self, w: &Wrench<f64, 6>) -> (SMatrix<f64, M, M>, [f64; M]) {
        let g = -(self.btq * w.0);
        (self.h, core::array::from_fn(|i| g[i]))
    }
}

impl<const M: usize> Allocator<M> for BoxLeastSquares<M> {
    fn allocate(&self, w: &Wrench<f64, 6>) -> Allocation<M> {
        let (h, g) = self.problem(w);
        let (lo, hi) = self.thrusters.bounds();
        finish(&self.thrusters, &self.b, solve_box_qp(&h, &g, &lo, &hi))
    }
}

/// `argmin ½ xᵀHx + gᵀx` subject to `lo ≤ x ≤ hi`, for a symmetric positive definite `H` and
/// `lo ≤ 0 ≤ hi`: the primal active-set method from `x = 0`. Each iteration solves the
/// problem on the free variables (Cholesky), steps toward its solution until a bound blocks
/// (which then joins the active set), and at a subspace optimum releases the bound whose
/// multiplier has the wrong sign; the objective decreases strictly, so no active set repeats
/// and it ends after finitely many steps (at most `10 M` are allowed; the iterate is feasible
/// throughout).
pub fn solve_box_qp<const M: usize>(
    h: &SMatrix<f64, M, M>,
    g: &[f64; M],
    lo: &[f64; M],
    hi: &[f64; M],
) -> [f64; M] {
    // 0 = free, -1 = at lo, +1 = at hi
    let mut state = [0i8; M];
    let mut x = [0.0; M];
    let scale = (0..M).fold(0.0f64, |m, i| m.max(g[i].abs())).max(1e-300);
    for _ in 0..10 * M + 10 {
        // the optimum on the free variables with the others fixed
        let free: heapless_indices::Indices<M> = heapless_indices::Indices::of(&state);
        let target = subspace_optimum(h, g, &x, &free);
        // step from x toward it until a bound blocks
        let mut alpha = 1.0;
        let mut blocking = None;
        for (k, &i) in free.as_slice().iter().enumerate() {
            let p = target[k] - x[i];
            let a = if p < 0.0 {
                (lo[i] - x[i]) / p
            } else if p > 0.0 {
                (hi[i] - x[i]) / p
            } else {
                f64::INFINITY
            };
            if a < alpha {
                alpha = a;
                blocking = Some((i, p < 0.0));
            }
        }
        for (k, &i) in free.as_slice().iter().enumerate() {
            x[i] += alpha * (target[k] - x[i]);
        }
        if let Some((i, at_lo)) = blocking {
            // fixed exactly at the bound it reached
            (x[i], state[i]) = if at_lo { (lo[i], -1) } else { (hi[i], 1) };
            continue;
        }
        // a subspace optimum: release the worst bound whose multiplier has the wrong sign
        let mut worst = None;
        let mut worst_value = 1e-12 * scale;
        for i in 0..M {
            if state[i] == 0 {
                continue;
            }
            let grad: f64 = (0..M).map(|j| h[(i, j)] * x[j]).sum::<f64>() + g[i];
            // at lo the gradient must be ≥ 0 (increasing x_i would not help), at hi ≤ 0
            let wrong = if state[i] < 0 { -grad } else { grad };
            if wrong > worst_value {
                worst_value = wrong;
                worst = Some(i);
            }
        }
        match worst {
            Some(i) => state[i] = 0,
            None => break,
        }
    }
    x
}

/// The solution of `H_FF y = -(g_F + H_FA x_A)` on the free set `F` (the fixed variables at
/// their values in `x`), by Cholesky.
#[allow(clippy::needless_range_loop)] // a triangular factorisation reads by index
fn subspace_optimum<const M: usize>(
    h: &SMatrix<f64, M, M>,
    g: &[f64; M],
    x: &[f64; M],
    free: &heapless_indices::Indices<M>,
) -> [f64; M] {
    let f = free.as_slice();
    let n = f.len();
    let mut a = [[0.0f64; M]; M];
    let mut b = [0.0f64; M];
    for (r, &i) in f.iter().enumerate() {
        for (c, &j) in f.iter().enumerate() {
            a[r][c] = h[(i, j)];
        }
        b[r] = -g[i]
            - (0..M)
                .filter(|j| !f.contains(j))
                .map(|j| h[(i, j)] * x[j])
                .sum::<f64>();
    }
    // Cholesky a = L Lᵀ in place (lower triangle)
    for j in 0..n {
        let mut d = a[j][j];
        for k in 0..j {
            d -= a[j][k] * a[j][k];
        }
        let d = libm::sqrt(d.max(f64::MIN_POSITIVE));
        a[j][j] = d;
        for i in j + 1..n {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[j][k];
            }
            a[i][j] = s / d;
        }
    }
    // L z = b, then Lᵀ y = z
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= a[i][k] * b[k];
        }
        b[i] = s / a[i][i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= a[k][i] * b[k];
        }
        b[i] = s / a[i][i];
    }
    b
}

mod heapless_indices {
    /// The indices of the free variables, in a fixed array.
    pub struct Indices<const M: usize> {
        idx: [usize; M],
        n: usize,
    }
    impl<const M: usize> Indices<M> {
        pub fn of(state: &[i8; M]) -> Self {
            let mut idx = [0; M];
            let mut n = 0;
            for (i, s) in state.iter().enumerate() {
                if *s == 0 {
                    idx[n] = i;
                    n += 1;
                }
            }
            Self { idx, n }
        }
        pub fn as_slice(&self) -> &[usize] {
            &self.idx[..self.n]
        }
    }
}
