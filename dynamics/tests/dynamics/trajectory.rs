//! Desired trajectories satisfy the dynamics on SO(2), SE(2), SO(3) and SE(3); the curve
//! construction (dual numbers) agrees with the helix's closed form.

use super::common::*;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_dynamics::trajectory::{
    Curve, CurveTrajectory, Helix, HelixTrajectory, Trajectory, body_twist, trajectory_residual,
};
use kirchhoff_lie::nalgebra::{Matrix1, Matrix3, Vector2, Vector3};
use kirchhoff_lie::{LieGroup, Real, SE2, SE3, SO2, SO3, Twist};
use proptest::prelude::*;

/// A figure-eight with a rolling, pitching attitude: nothing constant about it.
struct FigureEight;
impl Curve<6> for FigureEight {
    type Group<T: Real> = SE3<T>;
    fn at<T: Real>(&self, t: T) -> SE3<T> {
        let f = T::from_f64;
        let a = f(0.4) * t;
        let x = Vector3::new(f(3.0) * a.sin(), f(1.5) * (a + a).sin(), f(0.2) * t);
        let r = SO3::rot_z(a)
            .compose(&SO3::rot_x(f(0.3) * (f(0.7) * t).sin()))
            .compose(&SO3::rot_y(f(0.2) * a.cos()));
        SE3::new(r, x)
    }
}

/// A wobbling spin on SO(3).
struct Wobble;
impl Curve<3> for Wobble {
    type Group<T: Real> = SO3<T>;
    fn at<T: Real>(&self, t: T) -> SO3<T> {
        let f = T::from_f64;
        SO3::rot_z(f(0.5) * t).compose(&SO3::rot_x(f(0.4) * (f(0.8) * t).sin()))
    }
}

/// A lawnmower-like sweep for a planar vessel on SE(2), heading varying.
struct Sweep;
impl Curve<3> for Sweep {
    type Group<T: Real> = SE2<T>;
    fn at<T: Real>(&self, t: T) -> SE2<T> {
        let f = T::from_f64;
        let a = f(0.3) * t;
        SE2::new(
            SO2::from_angle(f(0.8) * a.sin() + f(0.1) * t),
            Vector2::new(f(2.0) * t, f(5.0) * a.sin()),
        )
    }
}

/// A heading that swings, on SO(2).
struct Swing;
impl Curve<1> for Swing {
    type Group<T: Real> = SO2<T>;
    fn at<T: Real>(&self, t: T) -> SO2<T> {
        let f = T::from_f64;
        SO2::from_angle(f(2.5) * (f(0.7) * t).sin() + f(0.3) * t)
    }
}

/// A helix whose feed-forward is wrong (zero): must fail the check.
struct NoFeedForward(HelixTrajectory);
impl Trajectory<SE3<f64>, 6> for NoFeedForward {
    fn desired(&self, t: f64) -> Desired<SE3<f64>, 6> {
        Desired {
            w: kirchhoff_lie::Momentum::zero(),
            ..self.0.desired(t)
        }
    }
}

fn helix() -> HelixTrajectory {
    Helix {
        radius: 2.0,
        rate: 0.2,
        climb_rate: 0.05,
        heading_offset: std::f64::consts::FRAC_PI_2,
    }
    .trajectory(&bluerov())
}

proptest! {
    #[test]
    fn trajectories_satisfy_the_dynamics(t in 0.0..60.0f64) {
        let inertia = bluerov();
        let (k, d) = trajectory_residual(&helix(), &inertia, t, 1e-4);
        prop_assert!(k < 1e-8 && d < 1e-7, "helix: {k:e} {d:e}");
        let curve = CurveTrajectory::new(FigureEight, inertia);
        let (k, d) = trajectory_residual(&curve, &inertia, t, 1e-4);
        prop_assert!(k < 1e-8 && d < 1e-6, "figure eight: {k:e} {d:e}");
        let j = Inertia::new(Matrix3::new(0.9, 0.05, 0.0, 0.05, 1.4, 0.1, 0.0, 0.1, 2.0)).unwrap();
        let (k, d) = trajectory_residual(&CurveTrajectory::new(Wobble, j), &j, t, 1e-4);
        prop_assert!(k < 1e-8 && d < 1e-7, "SO(3) wobble: {k:e} {d:e}");
        let m = Inertia::new(Matrix3::new(80.0, 0.0, 5.0, 0.0, 40.0, 0.0, 5.0, 0.0, 60.0)).unwrap();
        let (k, d) = trajectory_residual(&CurveTrajectory::new(Sweep, m), &m, t, 1e-4);
        prop_assert!(k < 1e-8 && d < 1e-5, "SE(2) sweep: {k:e} {d:e}");
        let i1 = Inertia::new(Matrix1::new(3.0)).unwrap();
        let (k, d) = trajectory_residual(&CurveTrajectory::new(Swing, i1), &i1, t, 1e-4);
        prop_assert!(k < 1e-8 && d < 1e-6, "SO(2) swing: {k:e} {d:e}");
        let (_, d) = trajectory_residual(&NoFeedForward(helix()), &inertia, t, 1e-4);
        prop_assert!(d > 1.0, "a trajectory without feed-forward passed: {d:e}");
    }

    /// The pose-curve construction reproduces the helix's closed form.
    #[test]
    fn pose_curve_construction_matches_helix(t in 0.0..60.0f64) {
        let h = helix();
        let a = h.desired(t);
        let b = CurveTrajectory::new(h, bluerov()).desired(t);
        assert_close(&se3_coords(&a.q), &se3_coords(&b.q), 1e-14, "Q_d");
        assert_close(&a.p.0.iter().copied().collect::<Vec<_>>(), &b.p.0.iter().copied().collect::<Vec<_>>(), 1e-13, "P_d");
        assert_close(&a.w.0.iter().copied().collect::<Vec<_>>(), &b.w.0.iter().copied().collect::<Vec<_>>(), 1e-12, "W_d");
    }
}

#[test]
fn helix_twist_is_constant_and_surges_along_the_tangent() {
    let h = helix();
    let u = h.helix.body_twist();
    let expected = [0.0, 0.0, 0.2, 0.4, 0.0, 0.05];
    assert_close(
        &u.0.iter().copied().collect::<Vec<_>>(),
        &expected,
        1e-15,
        "U_d",
    );
    // the body x axis is the horizontal tangent direction
    for t in [0.0, 3.0, 10.0] {
        let q = h.at(t);
        let tangent = Vector3::new(-(0.2f64 * t).sin(), (0.2f64 * t).cos(), 0.0);
        assert!((q.rotation.matrix().column(0) - tangent).norm() < 1e-14);
    }
    let _ = Twist::<f64, 6>::zero();
}

/// The body twist by dual numbers equals the closed form where one is known: the helix's
/// constant twist, and an SE(2) constant-twist curve `exp(t u)`.
#[test]
fn body_twist_by_dual_numbers_is_exact() {
    let h = helix();
    for t in [0.0, 1.7, 42.0] {
        let u = body_twist(&h.helix, t);
        assert_close(
            &u.0.iter().copied().collect::<Vec<_>>(),
            &h.helix.body_twist().0.iter().copied().collect::<Vec<_>>(),
            1e-15,
            "helix U_d",
        );
    }
    struct Steady;
    impl Curve<3> for Steady {
        type Group<T: Real> = SE2<T>;
        fn at<T: Real>(&self, t: T) -> SE2<T> {
            let f = T::from_f64;
            SE2::exp(&Twist(Vector3::new(f(0.3) * t, f(1.2) * t, f(-0.4) * t)))
        }
    }
    for t in [0.0, 2.0, 10.0] {
        let u = body_twist(&Steady, t);
        assert_close(
            &u.0.iter().copied().collect::<Vec<_>>(),
            &[0.3, 1.2, -0.4],
            1e-14,
            "SE(2) U_d",
        );
    }
}
