//! The generic tracker of `kirchhoff-dynamics` in `f32`, on the same arguments as the generated
//! `control_law`: what the firmware runs beside the generated code, and the host test again
//! (`no_std`, no allocation).

use kirchhoff_dynamics::controller::Tracker;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_generated::f32::TrackingArgs;
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6, Quaternion, Vector3};
use kirchhoff_lie::{Momentum, SE3, SE3Cotangent, SO3};

/// `Tracker::wrench` in `f32` at the state, desired sample and gains of `a`.
pub fn generic_wrench(a: &TrackingArgs) -> [f32; 6] {
    let rot =
        |q: [f32; 4]| SO3::from_unit_quaternion_unchecked(&Quaternion::new(q[3], q[0], q[1], q[2]));
    let v = |v: [f32; 3]| Vector3::from(v);
    let m = |m: [[f32; 3]; 3]| Matrix3::from_fn(|i, j| m[i][j]);
    let x = SE3Cotangent::new(SE3::new(rot(a.q), v(a.x)), Momentum::join(v(a.pi), v(a.p)));
    let d = Desired {
        q: SE3::new(rot(a.q_d), v(a.x_d)),
        p: Momentum::join(v(a.pi_d), v(a.p_d)),
        w: Momentum::join(v(a.tau_d), v(a.f_d)),
    };
    // the law reads only 𝕀⁻¹
    let inertia =
        Inertia::from_parts_unchecked(Matrix6::zeros(), Matrix6::from_fn(|i, j| a.i_inv[i][j]));
    let gains = SE3Gains {
        k_rp: Matrix3::from_diagonal(&v(a.k_rp)),
        k_rd: m(a.k_rd),
        k_xp: m(a.k_xp),
        k_xd: m(a.k_xd),
    };
    let w = Tracker::new(inertia, gains).wrench(&x, &d);
    core::array::from_fn(|i| w.0[i])
}
