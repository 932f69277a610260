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

use crate::body_frame::ErrorFrame;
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

/// Whether a run meets the hypotheses under which `L(0) < c*` certifies convergence
/// (`docs/math.md`, section 13).
///
/// `L̇ = -D ≤ 0` holds for every law on the model it is designed for, so `{L ≤ L(0)}` is
/// invariant whatever the trajectory. Convergence needs more. The body-frame law's error system
/// `Ė = E ξ^∧`, `𝕀 ξ̇ = -K_d ξ - ∇Φ(E)` is autonomous, so LaSalle's principle applies on any
/// trajectory. The paper's error system contains `Ad_{Q_d}`, the lever arm `x_d`: Barbalat's
/// lemma then needs `|x_d|` bounded, and on a climbing helix a certified state stalls
/// (`docs/errata.md`, "The lever arm and convergence").
///
/// ```
/// use kirchhoff_dynamics::body_frame::ErrorFrame;
/// use kirchhoff_dynamics::certified::Hypotheses;
/// // the paper's law on a climbing helix: invariance only
/// assert_eq!(Hypotheses::of(true, ErrorFrame::Spatial, None), Hypotheses::UnboundedLeverArm);
/// assert!(Hypotheses::of(true, ErrorFrame::Spatial, Some(2.0)).hold());
/// // the body-frame law needs no bound on the lever arm
/// assert!(Hypotheses::of(true, ErrorFrame::Body, None).hold());
/// assert_eq!(Hypotheses::of(false, ErrorFrame::Body, None), Hypotheses::OutsideTheorem);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
pub enum Hypotheses {
    /// They hold: the plant is the controller's model, and the law is the body-frame one (any
    /// trajectory) or the paper's on a trajectory with a bounded lever arm.
    Hold,
    /// The paper's law on a trajectory whose lever arm `|x_d|` grows without bound (or declares
    /// no bound): `L` is non-increasing and `{L ≤ L(0)}` invariant, convergence is not certified.
    UnboundedLeverArm,
    /// The plant is not the model the controller is designed for: nothing is certified.
    OutsideTheorem,
}

impl Hypotheses {
    /// The status of a run: whether the theorem covers the plant, the law's error frame, and the
    /// trajectory's [lever-arm bound](crate::trajectory::Trajectory::lever_arm_bound).
    pub fn of(covered: bool, frame: ErrorFrame, lever_arm: Option<f64>) -> Self {
        match (covered, frame, lever_arm) {
            (false, _, _) => Self::OutsideTheorem,
            (true, ErrorFrame::Body, _) | (true, ErrorFrame::Spatial, Some(_)) => Self::Hold,
            (true, ErrorFrame::Spatial, None) => Self::UnboundedLeverArm,
        }
    }

    /// Whether `L(0) < c*` certifies convergence.
    pub fn hold(self) -> bool {
        self == Self::Hold
    }

    /// The name used in sweep rows and manifests (`hold`, `unbounded_lever_arm`,
    /// `outside_theorem`).
    pub const fn name(self) -> &'static str {
        match self {
            Self::Hold => "hold",
            Self::UnboundedLeverArm => "unbounded_lever_arm",
            Self::OutsideTheorem => "outside_theorem",
        }
    }

    /// The status named by [`name`](Self::name).
    pub fn from_name(name: &str) -> Option<Self> {
        [Self::Hold, Self::UnboundedLeverArm, Self::OutsideTheorem]
            .into_iter()
            .find(|h| h.name() == name)
    }
}

/// A run's certificate: `c*`, the initial `L`, and whether its hypotheses hold.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Certificate {
    /// `c*`.
    pub level: f64,
    /// `L` at the initial state.
    pub initial: f64,
    /// The hypotheses' status for the run (absent from manifests written before it was
    /// recorded).
    #[cfg_attr(feature = "serde", serde(default))]
    pub hypotheses: Option<Hypotheses>,
}

impl Certificate {
    /// Whether the initial state is inside `{L < c*}`.
    pub fn inside(&self) -> bool {
        self.initial < self.level
    }

    /// Whether the theorem certifies convergence: inside `{L < c*}`, with its hypotheses holding.
    pub fn certifies(&self) -> bool {
        self.inside() && self.hypotheses.is_some_and(Hypotheses::hold)
    }
}
