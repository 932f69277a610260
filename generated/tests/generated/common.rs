//! Arguments of the generated functions from the generic types; strategies from the reference
//! suite (`kirchhoff-proofs`).

pub use kirchhoff_proofs::strategies::{desired, spd, state};

use kirchhoff_dynamics::controller::Tracker;
use kirchhoff_dynamics::error::Desired;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::vehicle;
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{SE3, SE3Cotangent, SO3};
use proptest::prelude::*;

/// The benchmark signature's arguments.
#[derive(Clone, Copy, Debug)]
pub struct Args {
    pub q: [f64; 4],
    pub x: [f64; 3],
    pub pi: [f64; 3],
    pub p: [f64; 3],
    pub q_d: [f64; 4],
    pub x_d: [f64; 3],
    pub pi_d: [f64; 3],
    pub p_d: [f64; 3],
    pub tau_d: [f64; 3],
    pub f_d: [f64; 3],
    pub i_inv: [[f64; 6]; 6],
    pub k_rp: [f64; 3],
    pub k_rd: [[f64; 3]; 3],
    pub k_xp: [[f64; 3]; 3],
    pub k_xd: [[f64; 3]; 3],
}

fn v3(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}
fn m3(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}
fn quat(r: &SO3<f64>) -> [f64; 4] {
    let q = r.to_quaternion();
    [q.coords[0], q.coords[1], q.coords[2], q.coords[3]]
}

impl Args {
    /// The arguments at a state, desired sample and controller.
    pub fn new(
        x: &SE3Cotangent<f64>,
        d: &Desired<SE3<f64>, 6>,
        t: &Tracker<f64, 6, SE3Gains<f64>>,
    ) -> Self {
        let (pi, p) = x.p.split();
        let (pi_d, p_d) = d.p.split();
        let (tau_d, f_d) = d.w.split();
        let inv = t.inertia.inverse();
        Self {
            q: quat(&x.q.rotation),
            x: v3(&x.q.translation),
            pi: v3(&pi),
            p: v3(&p),
            q_d: quat(&d.q.rotation),
            x_d: v3(&d.q.translation),
            pi_d: v3(&pi_d),
            p_d: v3(&p_d),
            tau_d: v3(&tau_d),
            f_d: v3(&f_d),
            i_inv: std::array::from_fn(|i| std::array::from_fn(|j| inv[(i, j)])),
            k_rp: v3(&t.gains.k_rp.diagonal()),
            k_rd: m3(&t.gains.k_rd),
            k_xp: m3(&t.gains.k_xp),
            k_xd: m3(&t.gains.k_xd),
        }
    }

    /// `u` from the generated f64 code.
    pub fn control_law(&self) -> [f64; 6] {
        let a = self;
        kirchhoff_generated::f64::control_law(
            &a.q, &a.x, &a.pi, &a.p, &a.q_d, &a.x_d, &a.pi_d, &a.p_d, &a.tau_d, &a.f_d, &a.i_inv,
            &a.k_rp, &a.k_rd, &a.k_xp, &a.k_xd,
        )
    }
}

/// A random controller on the BlueROV2 (diagonal `K^R_p`, as in the benchmark signature).
pub fn tracker() -> impl Strategy<Value = Tracker<f64, 6, SE3Gains<f64>>> {
    (
        proptest::array::uniform3(0.5..10.0f64),
        spd(5.0),
        spd(5.0),
        spd(5.0),
    )
        .prop_map(|(k, a, b, c)| Tracker {
            inertia: vehicle::inertia(),
            gains: SE3Gains::new(Matrix3::from_diagonal(&Vector3::from(k)), a, b, c)
                .expect("valid gains"),
        })
}

/// `|a - b| ≤ tol · (1 + max|b|)`.
pub fn close(a: &[f64], b: &[f64], tol: f64) -> Result<(), String> {
    let scale = 1.0 + b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let d = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    if d <= tol * scale {
        Ok(())
    } else {
        Err(format!("difference {d:e} > {:e}", tol * scale))
    }
}
