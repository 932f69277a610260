//! Arguments of the generated functions from the generic types; strategies from the reference
//! suite (`kirchhoff-proofs`).

pub use kirchhoff_proofs::strategies::{desired, spd, state};

use kirchhoff_dynamics::controller::{SE3Tracker, Tracker};
use kirchhoff_dynamics::error::{Desired, se3::error_pose};
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::vehicle;
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6, Quaternion, Vector3};
use kirchhoff_lie::{Momentum, SE3, SE3Cotangent, SO3, Scalar};
use kirchhoff_proofs::rational::Q;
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
    pub fn new(x: &SE3Cotangent<f64>, d: &Desired<SE3<f64>, 6>, t: &SE3Tracker<f64>) -> Self {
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

    /// `u` and its 6x12 Jacobian from the generated f64 code.
    pub fn control_law_jacobian(&self) -> ([f64; 6], [[f64; 12]; 6]) {
        let a = self;
        kirchhoff_generated::f64::control_law_jacobian(
            &a.q, &a.x, &a.pi, &a.p, &a.q_d, &a.x_d, &a.pi_d, &a.p_d, &a.tau_d, &a.f_d, &a.i_inv,
            &a.k_rp, &a.k_rd, &a.k_xp, &a.k_xd,
        )
    }

    /// `u` from the generated f32 code, the arguments rounded to f32.
    pub fn control_law_f32(&self) -> [f32; 6] {
        let v = |v: &[f64; 3]| v.map(|x| x as f32);
        let q = |v: &[f64; 4]| v.map(|x| x as f32);
        let m = |m: &[[f64; 3]; 3]| m.map(|r| r.map(|x| x as f32));
        let a = self;
        kirchhoff_generated::f32::control_law(
            &q(&a.q),
            &v(&a.x),
            &v(&a.pi),
            &v(&a.p),
            &q(&a.q_d),
            &v(&a.x_d),
            &v(&a.pi_d),
            &v(&a.p_d),
            &v(&a.tau_d),
            &v(&a.f_d),
            &a.i_inv.map(|r| r.map(|x| x as f32)),
            &v(&a.k_rp),
            &m(&a.k_rd),
            &m(&a.k_xp),
            &m(&a.k_xd),
        )
    }

    /// The arguments rounded to f32 (as f64 values): what [`Args::control_law_f32`] computes
    /// with.
    pub fn rounded_to_f32(&self) -> Self {
        let r = |x: f64| x as f32 as f64;
        let m = |m: [[f64; 3]; 3]| m.map(|row| row.map(r));
        Self {
            q: self.q.map(r),
            x: self.x.map(r),
            pi: self.pi.map(r),
            p: self.p.map(r),
            q_d: self.q_d.map(r),
            x_d: self.x_d.map(r),
            pi_d: self.pi_d.map(r),
            p_d: self.p_d.map(r),
            tau_d: self.tau_d.map(r),
            f_d: self.f_d.map(r),
            i_inv: self.i_inv.map(|row| row.map(r)),
            k_rp: self.k_rp.map(r),
            k_rd: m(self.k_rd),
            k_xp: m(self.k_xp),
            k_xd: m(self.k_xd),
        }
    }

    /// `u` of these very arguments, computed exactly over the rationals by the generic
    /// `Tracker::wrench_with_error` (with `Q_E` from `error::se3::error_pose`, as the
    /// generator traces it) and rounded once to f64: the reference the floating-point
    /// evaluations are measured against.
    pub fn exact_control_law(&self) -> [f64; 6] {
        Q::scope(|| {
            let v = |v: &[f64; 3]| Vector3::from(v.map(Q::from_f64));
            let quat = |q: &[f64; 4]| {
                let [x, y, z, w] = q.map(Q::from_f64);
                Quaternion::new(w, x, y, z)
            };
            let m = |m: &[[f64; 3]; 3]| Matrix3::from_fn(|i, j| Q::from_f64(m[i][j]));
            let inv = Matrix6::from_fn(|i, j| Q::from_f64(self.i_inv[i][j]));
            let tracker = Tracker {
                // `wrench_with_error` reads only the inverse
                inertia: Inertia::from_parts_unchecked(inv, inv),
                gains: SE3Gains {
                    k_rp: Matrix3::from_diagonal(&v(&self.k_rp)),
                    k_rd: m(&self.k_rd),
                    k_xp: m(&self.k_xp),
                    k_xd: m(&self.k_xd),
                },
            };
            let pose = |q: &[f64; 4], x: &[f64; 3]| {
                SE3::new(SO3::from_unit_quaternion_unchecked(&quat(q)), v(x))
            };
            let x = SE3Cotangent::new(
                pose(&self.q, &self.x),
                Momentum::join(v(&self.pi), v(&self.p)),
            );
            let d = Desired {
                q: pose(&self.q_d, &self.x_d),
                p: Momentum::join(v(&self.pi_d), v(&self.p_d)),
                w: Momentum::join(v(&self.tau_d), v(&self.f_d)),
            };
            let q_e = error_pose(&quat(&self.q), &v(&self.x), &quat(&self.q_d), &v(&self.x_d));
            let w = tracker.wrench_with_error(&x, &d, &q_e);
            std::array::from_fn(|i| w.0[i].to_f64())
        })
    }
}

/// `max|a - b| / (ε max|b|)`: the error of `a` in units of the last place of `b`'s largest
/// component (`ε` the machine epsilon `a` was computed with).
pub fn ulps_of_scale(a: &[f64], b: &[f64], eps: f64) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let d = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    d / (eps * scale)
}

/// A random controller on the BlueROV2 (diagonal `K^R_p`, as in the benchmark signature).
pub fn tracker() -> impl Strategy<Value = SE3Tracker<f64>> {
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
