//! Desired trajectories `(Q_d, P_d)` with their feed-forward `W_d`, on any group.
//!
//! A desired trajectory must satisfy the dynamics `Q̇_d = Q_d U_d^∧`, `Ṗ_d = ad*_{U_d} P_d + W_d`
//! (`eq:se3_dynamics`). From a smooth curve `t ↦ Q_d(t)`:
//!
//! ```text
//! U_d = (Q_d⁻¹ Q̇_d)^∨ = d/ds log(Q_d(t)⁻¹ Q_d(t + s)) at s = 0,
//! P_d = 𝕀 U_d,   W_d = Ṗ_d - ad*_{U_d} P_d = 𝕀 U̇_d - ad*_{U_d} 𝕀 U_d.
//! ```
//!
//! A [`Curve`] is written once as a generic function of time over any [`Real`] scalar;
//! [`CurveTrajectory`] takes `U_d` from one dual-number evaluation and `U̇_d` from a nested one,
//! for SO(2), SE(2), SO(3), SE(3) or a group of your own. [`Helix`] is the paper's reference
//! (a [`Curve`]); [`HelixTrajectory`] has its constant `P_d`, `W_d` in closed form. [`trajectory_residual`]
//! checks that any trajectory satisfies the dynamics.
//!
//! ```
//! use kirchhoff_dynamics::inertia::Inertia;
//! use kirchhoff_dynamics::trajectory::{Curve, CurveTrajectory, Trajectory, trajectory_residual};
//! use kirchhoff_lie::nalgebra::{Matrix3, Vector2};
//! use kirchhoff_lie::{Real, SE2, SO2};
//!
//! /// A figure-eight for a planar vessel, heading along the path.
//! struct Eight;
//! impl Curve<3> for Eight {
//!     type Group<T: Real> = SE2<T>;
//!     fn at<T: Real>(&self, t: T) -> SE2<T> {
//!         let f = T::from_f64;
//!         let a = f(0.1) * t;
//!         let p = Vector2::new(f(20.0) * a.sin(), f(10.0) * (a + a).sin());
//!         let v = Vector2::new(f(2.0) * a.cos(), f(2.0) * (a + a).cos()); // ∝ velocity
//!         SE2::new(SO2::from_angle(v[1].atan2(v[0])), p)
//!     }
//! }
//! let inertia = Inertia::new(Matrix3::from_diagonal(&[40.0, 60.0, 80.0].into())).unwrap();
//! let eight = CurveTrajectory::new(Eight, inertia);
//! let d = eight.desired(3.0);
//! // U_d, P_d and W_d satisfy the dynamics
//! let (kinematic, dynamic) = trajectory_residual(&eight, &inertia, 3.0, 1e-4);
//! assert!(kinematic < 1e-7 && dynamic < 1e-5, "{kinematic:e} {dynamic:e}");
//! # let _ = d;
//! ```

use crate::inertia::Inertia;
use crate::tracking_error::Desired;
use kirchhoff_lie::nalgebra::{Matrix3, Vector2, Vector3};
use kirchhoff_lie::{Dual, LieGroup, Momentum, Real, SE2, SE3, SO2, SO3, Twist, Wrench};

/// A desired trajectory on a group: `(Q_d, P_d, W_d)` at time `t`.
pub trait Trajectory<G: LieGroup<N>, const N: usize> {
    /// The desired state and feed-forward at `t`.
    fn desired(&self, t: G::Scalar) -> Desired<G, N>;

    /// The lever arm's bound `sup_{t ≥ 0} |x_d(t)|` (m), where the trajectory declares one: the
    /// hypothesis under which the paper's law certifies convergence
    /// ([`certified::Hypotheses`](crate::certified::Hypotheses)). `None`, the default, says that
    /// the lever arm grows without bound or that no bound is declared. On a group without
    /// translation (SO(2), SO(3)) there is none to bound, and a trajectory may declare
    /// `Some(0.0)`.
    fn lever_arm_bound(&self) -> Option<f64> {
        None
    }
}

/// A smooth curve `t ↦ Q_d(t)` on an `N`-dimensional group, written once for every real scalar
/// so that it can be differentiated with dual numbers.
pub trait Curve<const N: usize> {
    /// The group, over each scalar (`SE3<T>`, `SO2<T>`, …).
    type Group<T: Real>: LieGroup<N, Scalar = T>;
    /// `Q_d(t)`.
    fn at<T: Real>(&self, t: T) -> Self::Group<T>;

    /// `sup_{t ≥ 0} |x_d(t)|` (m) where the curve declares it, as
    /// [`Trajectory::lever_arm_bound`]; `None` by default.
    fn lever_arm_bound(&self) -> Option<f64> {
        None
    }
}

/// The body twist `U_d = (Q_d⁻¹ Q̇_d)^∨` of a curve at `t`: the derivative part of
/// `log(Q_d(t)⁻¹ Q_d(t + ε))` for a dual `ε` (one dual evaluation of the curve; `log` near the
/// identity passes derivatives exactly).
pub fn body_twist<C: Curve<N>, T: Real, const N: usize>(curve: &C, t: T) -> Twist<T, N> {
    let q0 = curve.at(Dual::constant(t));
    let q = curve.at(Dual::variable(t));
    let u = q0.inverse().compose(&q).log();
    Twist::from_fn(|i| u.get(i).du)
}

/// A helix of radius `r` about the vertical axis, angular rate `Ω`, vertical rate `c`, with the
/// attitude turning with the tangent: `R_d = R_z(Ω t + ψ₀)`,
/// `x_d = (r cos Ω t, r sin Ω t, c t)`. With `ψ₀ = π/2` (the default heading offset) the
/// body `x` axis (surge) points along the horizontal tangent; then `U_d = (0, 0, Ω, rΩ, 0, c)`
/// is constant, `Ṗ_d = 0` and `W_d = -ad*_{U_d} P_d` ([`HelixTrajectory`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct Helix {
    /// Radius `r` (m).
    pub radius: f64,
    /// Angular rate `Ω` (rad/s).
    pub rate: f64,
    /// Rate of the third coordinate `c` (m/s). In the z-down frame of the BlueROV2 preset a
    /// negative value climbs.
    pub climb_rate: f64,
    /// Heading offset `ψ₀` (rad); `π/2` points surge along the tangent.
    pub heading_offset: f64,
}

impl Helix {
    /// The constant body twist `U_d = (0, 0, Ω, rΩ sin ψ₀, rΩ cos ψ₀, c)`.
    pub fn body_twist(&self) -> Twist<f64, 6> {
        let (r, w, c, psi) = (self.radius, self.rate, self.climb_rate, self.heading_offset);
        // v_d = R_z(-(Ωt + ψ₀)) (-rΩ sin Ωt, rΩ cos Ωt, c) = (rΩ sin ψ₀, rΩ cos ψ₀, c)
        Twist::join(
            Vector3::new(0.0, 0.0, w),
            Vector3::new(r * w * libm::sin(psi), r * w * libm::cos(psi), c),
        )
    }

    /// `sup_{t ≥ 0} |x_d(t)| = |r|` on a level helix (`c = 0`); `None` when it climbs or
    /// descends (`|x_d(t)|² = r² + c²t²` grows without bound).
    ///
    /// ```
    /// use kirchhoff_dynamics::trajectory::Helix;
    /// let level = Helix { radius: 20.0, rate: 0.02, climb_rate: 0.0, heading_offset: 1.5708 };
    /// assert_eq!(level.lever_arm_bound(), Some(20.0));
    /// assert_eq!(Helix { climb_rate: 0.5, ..level }.lever_arm_bound(), None);
    /// ```
    pub fn lever_arm_bound(&self) -> Option<f64> {
        (self.climb_rate == 0.0 && self.radius.is_finite()).then_some(self.radius.abs())
    }

    /// The trajectory of this helix for a body with inertia `𝕀` (which fixes `P_d`, `W_d`).
    pub fn trajectory(&self, inertia: &Inertia<f64, 6>) -> HelixTrajectory {
        let u = self.body_twist();
        let p_d = inertia.momentum(&u);
        HelixTrajectory {
            helix: *self,
            p_d,
            w_d: -SE3::coad(&u, &p_d),
            heading: (
                libm::cos(self.heading_offset),
                libm::sin(self.heading_offset),
            ),
        }
    }

    fn pose<T: Real>(&self, heading: (f64, f64), t: T) -> SE3<T> {
        let f = T::from_f64;
        let a = f(self.rate) * t;
        let (c, s) = (a.cos(), a.sin());
        // R_z(a + ψ₀) by the angle-addition formulas: one sine and one cosine per sample
        let (c0, s0) = (f(heading.0), f(heading.1));
        let (ch, sh) = (c * c0 - s * s0, s * c0 + c * s0);
        let (o, z) = (T::one(), T::zero());
        let r = Matrix3::new(ch, -sh, z, sh, ch, z, z, z, o);
        let x = Vector3::new(
            f(self.radius) * c,
            f(self.radius) * s,
            f(self.climb_rate) * t,
        );
        SE3::new(SO3::from_matrix_unchecked(r), x)
    }
}

impl Curve<6> for Helix {
    type Group<T: Real> = SE3<T>;
    fn at<T: Real>(&self, t: T) -> SE3<T> {
        self.pose(
            (
                libm::cos(self.heading_offset),
                libm::sin(self.heading_offset),
            ),
            t,
        )
    }
    fn lever_arm_bound(&self) -> Option<f64> {
        Helix::lever_arm_bound(self)
    }
}

/// A [`Helix`] for a given inertia: its constant `P_d = 𝕀 U_d` and `W_d = -ad*_{U_d} P_d`
/// in closed form.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HelixTrajectory {
    /// The curve.
    pub helix: Helix,
    p_d: Momentum<f64, 6>,
    w_d: Wrench<f64, 6>,
    /// `(cos ψ₀, sin ψ₀)`.
    heading: (f64, f64),
}

impl Curve<6> for HelixTrajectory {
    type Group<T: Real> = SE3<T>;
    fn at<T: Real>(&self, t: T) -> SE3<T> {
        self.helix.pose(self.heading, t)
    }
    fn lever_arm_bound(&self) -> Option<f64> {
        self.helix.lever_arm_bound()
    }
}

impl Trajectory<SE3<f64>, 6> for HelixTrajectory {
    #[inline]
    fn desired(&self, t: f64) -> Desired<SE3<f64>, 6> {
        Desired {
            q: self.at(t),
            p: self.p_d,
            w: self.w_d,
        }
    }
    /// `|r|` on a level helix (`c = 0`); `None` on a climbing one, whose `|x_d|` grows like
    /// `|c| t`.
    fn lever_arm_bound(&self) -> Option<f64> {
        self.helix.lever_arm_bound()
    }
}

/// A figure-eight (a lemniscate of Gerono) in the plane with the heading along the path:
/// `x_d = (a sin Ωt, b sin 2Ωt)`, `ψ_d = atan2(2b cos 2Ωt, a cos Ωt)` (the direction of the
/// velocity, which never vanishes). For a planar vessel on SE(2).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct FigureEight {
    /// Half length `a` (m).
    pub half_length: f64,
    /// Half width `b` (m).
    pub half_width: f64,
    /// Rate `Ω` (rad/s): one loop takes `2π/Ω`.
    pub rate: f64,
}

impl Curve<3> for FigureEight {
    type Group<T: Real> = SE2<T>;
    fn at<T: Real>(&self, t: T) -> SE2<T> {
        let f = T::from_f64;
        let a = f(self.rate) * t;
        let (s1, c1) = (a.sin(), a.cos());
        let (s2, c2) = ((a + a).sin(), (a + a).cos());
        let p = Vector2::new(f(self.half_length) * s1, f(self.half_width) * s2);
        let v = (f(self.half_length) * c1, f(2.0 * self.half_width) * c2);
        SE2::new(SO2::from_angle(v.1.atan2(v.0)), p)
    }
    /// `√(a² + b²)`: `|x_d|² = a² sin² Ωt + b² sin² 2Ωt`.
    fn lever_arm_bound(&self) -> Option<f64> {
        Some(libm::hypot(self.half_length, self.half_width))
    }
}

/// The trajectory of a [`Curve`] for a body with inertia `𝕀`: `U_d` by dual numbers,
/// `Ṗ_d = 𝕀 U̇_d` by a second, nested, dual evaluation.
#[derive(Clone, Copy, Debug)]
pub struct CurveTrajectory<C, const N: usize> {
    /// The curve.
    pub curve: C,
    /// The inertia.
    pub inertia: Inertia<f64, N>,
}

impl<C: Curve<N>, const N: usize> CurveTrajectory<C, N> {
    /// The trajectory of `curve` for a body with inertia `𝕀`.
    pub fn new(curve: C, inertia: Inertia<f64, N>) -> Self {
        Self { curve, inertia }
    }
}

impl<C: Curve<N>, const N: usize> Trajectory<C::Group<f64>, N> for CurveTrajectory<C, N> {
    fn lever_arm_bound(&self) -> Option<f64> {
        self.curve.lever_arm_bound()
    }
    fn desired(&self, t: f64) -> Desired<C::Group<f64>, N> {
        let ud = body_twist(&self.curve, Dual::variable(t));
        let u = Twist::<f64, N>::from_fn(|i| ud.get(i).re);
        let udot = Twist::<f64, N>::from_fn(|i| ud.get(i).du);
        let p = self.inertia.momentum(&u);
        let pdot = self.inertia.momentum(&udot);
        Desired {
            q: self.curve.at(t),
            p,
            w: pdot - C::Group::<f64>::coad(&u, &p),
        }
    }
}

/// How far a trajectory is from satisfying the dynamics at `t`, by central differences of step
/// `h` (error `O(h²)`): the kinematic residual `|(Q_d⁻¹ Q̇_d)^∨ - 𝕀⁻¹ P_d|` and the dynamic
/// residual `|Ṗ_d - ad*_{U_d} P_d - W_d|`.
pub fn trajectory_residual<T: Trajectory<G, N>, G: LieGroup<N, Scalar = f64>, const N: usize>(
    traj: &T,
    inertia: &Inertia<f64, N>,
    t: f64,
    h: f64,
) -> (f64, f64) {
    let (a, d, b) = (traj.desired(t - h), traj.desired(t), traj.desired(t + h));
    let u_fd = a.q.inverse().compose(&b.q).log() * (0.5 / h);
    // log(Q(t-h)⁻¹ Q(t+h))/2h approximates the body twist at t to O(h²)
    let u = inertia.velocity(&d.p);
    let kin = (u_fd - u).0.abs().max();
    let pdot = (b.p - a.p) * (0.5 / h);
    let dynr = (pdot - G::coad(&u, &d.p) - d.w).0.abs().max();
    (kin, dynr)
}
