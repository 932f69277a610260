//! Thrusters: where they are, where they push, how hard they can, and how fast they respond.
//!
//! A thruster `i` at body position `rᵢ` pushing along the unit direction `dᵢ` with thrust `tᵢ`
//! (positive along `dᵢ`) exerts the body wrench `tᵢ (rᵢ × dᵢ, dᵢ)` (rotation first, as every
//! wrench here). The `6 x M` allocation matrix `B` has these columns, so the wrench of a thrust
//! vector is `W = B t` ([`Thrusters::allocation_matrix`]).

use crate::validation::{MAX_CONDITION, ParameterError, sorted_eigenvalues};
use kirchhoff_lie::Wrench;
use kirchhoff_lie::nalgebra::{Matrix6, SMatrix, Vector3};

/// The body wrench `B t` of thrusts `t` for an allocation matrix `B`.
#[inline]
pub fn wrench_of<const M: usize>(b: &SMatrix<f64, 6, M>, thrusts: &[f64; M]) -> Wrench<f64, 6> {
    Wrench::from_vector(b * SMatrix::<f64, M, 1>::from(*thrusts))
}

/// One thruster.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thruster {
    /// Position in the body frame (m).
    pub position: [f64; 3],
    /// Unit direction of positive thrust in the body frame.
    pub direction: [f64; 3],
    /// Largest thrust along `direction` (N, positive).
    pub max_forward: f64,
    /// Largest thrust against `direction` (N, positive: the thrust can reach `-max_reverse`).
    pub max_reverse: f64,
}

impl Thruster {
    /// The wrench of one newton of thrust: `(r × d, d)`.
    pub fn unit_wrench(&self) -> Wrench<f64, 6> {
        let r = Vector3::from(self.position);
        let d = Vector3::from(self.direction);
        Wrench::join(r.cross(&d), d)
    }
}

/// `M` thrusters with their response: a first-order lag of time constant `time_constant`
/// (seconds; `0` for none) and a deadband (commands of magnitude below `deadband` newtons
/// give no thrust).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thrusters<const M: usize> {
    /// The thrusters.
    pub thrusters: [Thruster; M],
    /// Time constant of the thrust response (s); `0` for an instantaneous response.
    pub time_constant: f64,
    /// Deadband of the command (N).
    pub deadband: f64,
}

impl<const M: usize> Thrusters<M> {
    /// `B`: column `i` is thruster `i`'s wrench per newton.
    pub fn allocation_matrix(&self) -> SMatrix<f64, 6, M> {
        SMatrix::from_fn(|r, c| self.thrusters[c].unit_wrench().0[r])
    }

    /// Checks that the thrusters can produce every wrench direction: the eigenvalues of
    /// `B Bᵀ` positive and within [`MAX_CONDITION`] of each other; returns `B Bᵀ` and its
    /// smallest and largest eigenvalues.
    ///
    /// # Errors
    ///
    /// [`ParameterError`]
    /// ([`ThrustersRankDeficient`](crate::validation::ParameterError::ThrustersRankDeficient)) when
    /// the allocation matrix does not have rank 6.
    pub fn full_rank(&self) -> Result<(Matrix6<f64>, f64, f64), ParameterError> {
        let b = self.allocation_matrix();
        let bbt = b * b.transpose();
        let l = sorted_eigenvalues(&bbt, "thrusters")?;
        if l[0] <= l[5] / MAX_CONDITION {
            return Err(ParameterError::ThrustersRankDeficient {
                min_eigenvalue: l[0],
                max_eigenvalue: l[5],
            });
        }
        Ok((bbt, l[0], l[5]))
    }

    /// The body wrench `B t` of thrusts `t` (N). (Builds `B`; a loop that applies thrusts
    /// often keeps [`allocation_matrix`](Self::allocation_matrix) and calls [`wrench_of`].)
    pub fn wrench(&self, thrusts: &[f64; M]) -> Wrench<f64, 6> {
        wrench_of(&self.allocation_matrix(), thrusts)
    }

    /// The bounds `(-max_reverse, max_forward)` of each thrust.
    pub fn bounds(&self) -> ([f64; M], [f64; M]) {
        (
            core::array::from_fn(|i| -self.thrusters[i].max_reverse),
            core::array::from_fn(|i| self.thrusters[i].max_forward),
        )
    }

    /// The same thrusters with every limit set to `±limit` (N).
    pub fn with_symmetric_limit(&self, limit: f64) -> Self {
        let mut t = *self;
        for th in &mut t.thrusters {
            th.max_forward = limit;
            th.max_reverse = limit;
        }
        t
    }

    /// The largest magnitude of each wrench component over the thrust box, the other
    /// components free: `Σᵢ |Bₖᵢ| · limitᵢ` (with `limitᵢ` the larger of the two directions'):
    /// the usual single-axis capability figures of a vehicle.
    pub fn axis_capability(&self) -> [f64; 6] {
        let b = self.allocation_matrix();
        core::array::from_fn(|k| {
            (0..M)
                .map(|i| {
                    let t = &self.thrusters[i];
                    b[(k, i)].abs() * t.max_forward.max(t.max_reverse)
                })
                .sum()
        })
    }

    /// The thrusts after the thrusters' response over `dt` seconds from `actual` toward the
    /// `command` (deadband, then saturation to the bounds, then the first-order lag, exact for a
    /// command held over `dt`).
    pub fn respond(&self, actual: &[f64; M], command: &[f64; M], dt: f64) -> [f64; M] {
        let (lo, hi) = self.bounds();
        let a = if self.time_constant > 0.0 {
            1.0 - libm::exp(-dt / self.time_constant)
        } else {
            1.0
        };
        core::array::from_fn(|i| {
            let c = if command[i].abs() < self.deadband {
                0.0
            } else {
                command[i].clamp(lo[i], hi[i])
            };
            actual[i] + a * (c - actual[i])
        })
    }
}
