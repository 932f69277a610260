//! The body-frame tracker flown on the ideal plant: `L_B` decreases along the run (to the
//! integrator's accuracy), the run converges, and moving the whole problem 1000 m from the
//! inertial origin changes nothing but round-off.

use super::common::*;
use kirchhoff_dynamics::body_frame::BodyFrameTracker;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::integrator::{PhaseFlow, rkmk4_step};
use kirchhoff_dynamics::model::LiePoisson;
use kirchhoff_dynamics::trajectory::{Helix, HelixTrajectory, Trajectory};
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, SO3, Twist};

struct Loop {
    plant: LiePoisson<SE3<f64>, 6>,
    tracker: BodyFrameTracker<SE3<f64>, 6, SE3Gains<f64>>,
    helix: HelixTrajectory,
    shift: Vector3<f64>,
}

impl Loop {
    fn desired(&self, t: f64) -> kirchhoff_dynamics::tracking_error::Desired<SE3<f64>, 6> {
        let mut d = self.helix.desired(t);
        d.q.translation += self.shift;
        d
    }
}

impl PhaseFlow<SE3<f64>, 6> for Loop {
    fn rates(&self, t: f64, x: &SE3Cotangent<f64>) -> (Twist<f64, 6>, Momentum<f64, 6>) {
        let w = self.tracker.wrench(x, &self.desired(t));
        self.plant.lie_poisson(&x.p, &w)
    }
}

/// `(L_B along the run, final position error)` from the paper's perturbation.
fn fly(shift: f64) -> (Vec<f64>, f64) {
    let inertia = bluerov();
    let k = |v: f64| Matrix3::identity() * v;
    let l = Loop {
        plant: LiePoisson::new(inertia),
        tracker: BodyFrameTracker::new(
            inertia,
            SE3Gains::new(k(20.0), k(4.0), k(20.0), k(40.0)).unwrap(),
        ),
        helix: Helix {
            radius: 2.0,
            rate: 0.2,
            climb_rate: 0.05,
            heading_offset: core::f64::consts::FRAC_PI_2,
        }
        .trajectory(&inertia),
        shift: Vector3::new(shift, 0.0, 0.0),
    };
    let d0 = l.desired(0.0);
    let mut x = SE3Cotangent::new(
        SE3::new(
            d0.q.rotation
                .compose(&SO3::exp(&Twist(Vector3::new(1.5, 4.5, 0.6)))),
            d0.q.translation + Vector3::new(1.0, 1.5, 0.8),
        ),
        Momentum::zero(),
    );
    let h = 1e-3;
    let mut ls = Vec::new();
    for n in 0..30_000 {
        if n % 100 == 0 {
            ls.push(
                l.tracker
                    .lyapunov(&l.tracker.error(&x, &l.desired(n as f64 * h))),
            );
        }
        x = rkmk4_step(&l, n as f64 * h, &x, h);
    }
    let d = l.desired(30.0);
    (ls, (x.q.translation - d.q.translation).norm())
}

#[test]
fn the_body_frame_law_converges_with_l_b_decreasing_anywhere() {
    let (ls, e) = fly(0.0);
    assert!(e < 1e-4, "{e} m off the helix after 30 s");
    for w in ls.windows(2) {
        assert!(
            w[1] <= w[0] * (1.0 + 1e-9) + 1e-12,
            "L_B rose from {} to {}",
            w[0],
            w[1]
        );
    }
    assert!(ls.last().unwrap() / ls[0] < 1e-6);
    // 1000 m from the origin, at the same 1 kHz: the same run, to the rounding of the shift
    let (far, e_far) = fly(1000.0);
    assert!(e_far < 1e-4, "{e_far} m off at 1000 m");
    let worst = ls
        .iter()
        .zip(&far)
        .map(|(a, b)| (a - b).abs() / ls[0])
        .fold(0.0, f64::max);
    println!("L_B 1000 m away differs from L_B at the origin by {worst:e} of L_B(0)");
    // the shift costs the rounding of positions near 1000 m (an ulp is 1.1e-13 m), no more
    assert!(
        worst < 1e-11,
        "L_B 1000 m away apart by {worst:e} of L_B(0)"
    );
}
