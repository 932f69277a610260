//! Desired trajectories satisfy the dynamics; the pose-curve construction (dual numbers) agrees
//! with the helix's closed form.

use super::common::*;
use kirchhoff_dynamics::error::Desired;
use kirchhoff_dynamics::trajectory::{
    CurveTrajectory, Helix, PoseCurve, Trajectory, trajectory_residual,
};
use kirchhoff_lie::nalgebra::Vector3;
use kirchhoff_lie::{LieGroup, Real, SE3, SO3, Twist};
use proptest::prelude::*;

/// A figure-eight with a rolling, pitching attitude: nothing constant about it.
struct FigureEight;
impl PoseCurve for FigureEight {
    fn pose<T: Real>(&self, t: T) -> SE3<T> {
        let f = T::from_f64;
        let a = f(0.4) * t;
        let x = Vector3::new(f(3.0) * a.sin(), f(1.5) * (a + a).sin(), f(0.2) * t);
        let r = SO3::rot_z(a)
            .compose(&SO3::rot_x(f(0.3) * (f(0.7) * t).sin()))
            .compose(&SO3::rot_y(f(0.2) * a.cos()));
        SE3::new(r, x)
    }
}

/// A helix whose feed-forward is wrong (zero): must fail the check.
struct NoFeedForward(Helix);
impl Trajectory<SE3<f64>, 6> for NoFeedForward {
    fn desired(&self, t: f64) -> Desired<SE3<f64>, 6> {
        Desired {
            w: kirchhoff_lie::Momentum::zero(),
            ..self.0.desired(t)
        }
    }
}

fn helix() -> Helix {
    Helix::new(2.0, 0.2, 0.05, std::f64::consts::FRAC_PI_2, &bluerov())
}

proptest! {
    #[test]
    fn trajectories_satisfy_the_dynamics(t in 0.0..60.0f64) {
        let inertia = bluerov();
        let (k, d) = trajectory_residual(&helix(), &inertia, t, 1e-4);
        prop_assert!(k < 1e-8 && d < 1e-7, "helix: {k:e} {d:e}");
        let curve = CurveTrajectory { curve: FigureEight, inertia };
        let (k, d) = trajectory_residual(&curve, &inertia, t, 1e-4);
        prop_assert!(k < 1e-8 && d < 1e-6, "figure eight: {k:e} {d:e}");
        let (_, d) = trajectory_residual(&NoFeedForward(helix()), &inertia, t, 1e-4);
        prop_assert!(d > 1.0, "a trajectory without feed-forward passed: {d:e}");
    }

    /// The pose-curve construction reproduces the helix's closed form.
    #[test]
    fn pose_curve_construction_matches_helix(t in 0.0..60.0f64) {
        let h = helix();
        let a = h.desired(t);
        let b = CurveTrajectory { curve: h, inertia: bluerov() }.desired(t);
        assert_close(&se3_coords(&a.q), &se3_coords(&b.q), 1e-14, "Q_d");
        assert_close(&a.p.0.iter().copied().collect::<Vec<_>>(), &b.p.0.iter().copied().collect::<Vec<_>>(), 1e-13, "P_d");
        assert_close(&a.w.0.iter().copied().collect::<Vec<_>>(), &b.w.0.iter().copied().collect::<Vec<_>>(), 1e-12, "W_d");
    }
}

#[test]
fn helix_twist_is_constant_and_surges_along_the_tangent() {
    let h = helix();
    let u = h.body_twist();
    let expected = [0.0, 0.0, 0.2, 0.4, 0.0, 0.05];
    assert_close(
        &u.0.iter().copied().collect::<Vec<_>>(),
        &expected,
        1e-15,
        "U_d",
    );
    // the body x axis is the horizontal tangent direction
    for t in [0.0, 3.0, 10.0] {
        let q = h.pose(t);
        let tangent = Vector3::new(-(0.2f64 * t).sin(), (0.2f64 * t).cos(), 0.0);
        assert!((q.rotation.matrix().column(0) - tangent).norm() < 1e-14);
    }
    let _ = Twist::<f64, 6>::zero();
}
