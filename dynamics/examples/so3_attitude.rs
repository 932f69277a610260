//! Attitude tracking of a free rigid body on SO(3) with the same generic tracker that drives the
//! submersible on SE(3): the library serves other Lie-group controllers.
//!
//! The phase space is `SO(3) ⋉ so(3)* ≅ SO(3) × ℝ³`, the dynamics `Ṙ = R ω^×`,
//! `π̇ = π × ω + τ`, `ω = J⁻¹ π`. The reference is a wobbling spin written once as a generic
//! function of time; its body rate, momentum and feed-forward come from dual numbers.
//!
//! Run with `cargo run --release -p kirchhoff-dynamics --example so3_attitude`.

use kirchhoff_dynamics::closed_loop::{ClosedLoop, StepSettings, simulate};
use kirchhoff_dynamics::controller::Tracker;
use kirchhoff_dynamics::gains::SO3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::model::LiePoisson;
use kirchhoff_dynamics::trajectory::{Curve, CurveTrajectory, Trajectory};
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{LieGroup, Momentum, Real, SO3, SO3Cotangent, Twist};

/// `R_d(t) = R_z(0.5 t) R_x(0.4 sin 0.8t)`, written once for every scalar: its body rate,
/// momentum and feed-forward come from dual numbers ([`CurveTrajectory`]).
struct Wobble;

impl Curve<3> for Wobble {
    type Group<T: Real> = SO3<T>;
    fn at<T: Real>(&self, t: T) -> SO3<T> {
        let f = T::from_f64;
        SO3::rot_z(f(0.5) * t).compose(&SO3::rot_x(f(0.4) * (f(0.8) * t).sin()))
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let inertia = Inertia::new(Matrix3::new(0.9, 0.05, 0.0, 0.05, 1.4, 0.1, 0.0, 0.1, 2.0))?;
    let gains = SO3Gains::new(
        Matrix3::from_diagonal(&Vector3::new(6.0, 8.0, 10.0)),
        Matrix3::identity() * 4.0,
    )?;
    let tracker = Tracker::new(inertia, gains);
    let plant = LiePoisson::<SO3<f64>, 3>::new(inertia);
    let reference = CurveTrajectory::new(Wobble, inertia);
    let x0 = SO3Cotangent::new(
        SO3::exp(&Twist(Vector3::new(2.0, -1.0, 1.5))),
        Momentum::zero(),
    );
    let settings = StepSettings::new(1e-3, 20.0, 1000)?;
    let cl = ClosedLoop::new(&plant, &tracker, &reference);
    let mut last_l = f64::INFINITY;
    let mut monotone = true;
    println!("    t      L_E          attitude error (rad)");
    let end = simulate(&cl, x0, &settings, |s| {
        monotone &= s.lyapunov <= last_l || s.lyapunov < 1e-22;
        last_l = s.lyapunov;
        let err = s.desired.q.inverse().compose(&s.x.q).log().0.norm();
        println!("{:5.1}  {:.3e}    {:.3e}", s.t, s.lyapunov, err);
    })?;
    let err = reference
        .desired(20.0)
        .q
        .inverse()
        .compose(&end.q)
        .log()
        .0
        .norm();
    println!("final attitude error {err:.2e} rad; L non-increasing: {monotone}");
    Ok(())
}
