//! The region of attraction the theorem certifies (`docs/math.md`, section 13).
//!
//! Along the closed loop `L̇ = -D ≤ 0`, so every sublevel set `{L < c}` is forward invariant, and
//! by LaSalle's argument a state in it converges to the largest invariant set where the
//! dissipation vanishes: `U_E = 0`, where the error system leaves only the critical points of
//! the potential `Φ`. Since `L ≥ Φ`, the set `{L < c*}` with
//!
//! ```text
//! c* = min { Φ(Q) : ∇Φ(Q) = 0, Q ≠ I }
//! ```
//!
//! holds no critical point but the identity, so every state in it converges to the trajectory.
//! For the SE(3) and SO(3) potentials `½ tr(K(I - R)) (+ ½ xᵀK_x x)` the critical points are
//! `x = 0` with `R = I` or `R` a half turn about an eigenvector `v` of `K`, where
//! `Φ = tr K - vᵀKv`; so `c* = tr K - λ_max = λ₁ + λ₂`, the sum of the two smallest eigenvalues
//! of `K^R_p` (for diagonal `K`, the half turns about the axes). For SE(2),
//! `Φ = k(1 - cos ψ) + …` has its other critical point at `ψ = π`: `c* = 2 k^R_p`.
//!
//! ```
//! use kirchhoff_dynamics::certified::CertifiedLevel;
//! use kirchhoff_dynamics::gains::SE3Gains;
//! use kirchhoff_lie::nalgebra::Matrix3;
//! let k = Matrix3::from_diagonal(&kirchhoff_lie::nalgebra::Vector3::new(400.0, 300.0, 200.0));
//! let g = SE3Gains::new(k, Matrix3::identity(), Matrix3::identity(), Matrix3::identity()).unwrap();
//! // the half turn about the axis of the largest gain is the lowest critical point
//! assert_eq!(g.certified_level(), 500.0);
//! ```

use crate::gains::{SE2Gains, SE3Gains, SO3Gains};
use crate::validation::symmetric_eigenvalues;
use kirchhoff_lie::nalgebra::Matrix3;

/// Gains whose potential certifies a sublevel set of the Lyapunov function.
pub trait CertifiedLevel {
    /// `c*`: every state with `L < c*` converges (on the model the controller is designed for).
    fn certified_level(&self) -> f64;
}

/// `λ₁ + λ₂`, the two smallest eigenvalues of a symmetric matrix, summed without cancelling the
/// largest.
fn two_smallest(k: &Matrix3<f64>) -> f64 {
    let mut l = symmetric_eigenvalues(k);
    l.sort_unstable_by(f64::total_cmp);
    l[0] + l[1]
}

impl CertifiedLevel for SE3Gains<f64> {
    /// `λ₁ + λ₂` of `K^R_p`.
    fn certified_level(&self) -> f64 {
        two_smallest(&self.k_rp)
    }
}

impl CertifiedLevel for SO3Gains<f64> {
    /// `λ₁ + λ₂` of `K^R_p`.
    fn certified_level(&self) -> f64 {
        two_smallest(&self.k_rp)
    }
}

impl CertifiedLevel for SE2Gains<f64> {
    /// `2 k^R_p`.
    fn certified_level(&self) -> f64 {
        2.0 * self.k_rp
    }
}

/// A run's certificate: `c*` and the initial `L`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Certificate {
    /// `c*`.
    pub level: f64,
    /// `L` at the initial state.
    pub initial: f64,
}

impl Certificate {
    /// Whether the initial state is inside `{L < c*}`.
    pub fn inside(&self) -> bool {
        self.initial < self.level
    }
}
