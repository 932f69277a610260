//! The README's quick start: the SE(3) tracker on the helix, and the paper's scenario
//! (`cargo run --release -p kirchhoff-sim --example quick_start`). The README quotes this file;
//! a test keeps the two equal.

use kirchhoff_dynamics::controller::SE3Tracker;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::trajectory::{Helix, Trajectory};
use kirchhoff_dynamics::vehicle;
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, SO3, Twist};
use std::f64::consts::FRAC_PI_2;

fn main() {
    let inertia = vehicle::bluerov2::inertia(); // BlueROV2 Heavy, with added mass
    let k = |v: f64| Matrix3::identity() * v;
    let gains = SE3Gains::new(k(400.0), k(20.0), k(20.0), k(40.0)).unwrap(); // validated
    let tracker = SE3Tracker::new(inertia, gains);
    let helix = Helix {
        radius: 2.0,
        rate: 0.2,
        climb_rate: 0.05,
        heading_offset: FRAC_PI_2,
    }
    .trajectory(&inertia);

    let d = helix.desired(0.0);
    let yawed = SE3::new(
        SO3::exp(&Twist(Vector3::new(0.0, 0.0, 0.1))),
        Vector3::zeros(),
    );
    let x = SE3Cotangent::new(d.q.compose(&yawed), Momentum::zero()); // off the helix, at rest
    let out = tracker.control(&x, &d); // the wrench (τ, f) and the error state
    assert!(tracker.lyapunov(&out.error) > 0.0 && tracker.dissipation(&out.error) >= 0.0);

    // the paper's whole scenario, every parameter validated once
    let mut s = kirchhoff_sim::scenario::Scenario::paper();
    s.integrator.horizon = 1.0;
    let samples = s.build().unwrap().samples().unwrap();
    assert!(samples.last().unwrap().lyapunov < samples[0].lyapunov);
    println!("ok");
}
