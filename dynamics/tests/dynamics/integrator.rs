//! RKMK4 and RKMK 5(4): exact for constant twists, orders 4 and 5 (and 4 for the continuous
//! extension), and the rotation stays orthonormal over an
//! hour of simulated time.

use super::common::*;
use kirchhoff_dynamics::integrator::{PhaseFlow, rkmk4_step, rkmk45_step};
use kirchhoff_dynamics::model::{Kirchhoff, Plant};
use kirchhoff_lie::nalgebra::Matrix3;
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, SO3, SO3Cotangent, Twist};

/// `Q̇ = Q U^∧` with a constant `U` and `P` held.
struct ConstantTwist(Twist<f64, 6>);
impl PhaseFlow<SE3<f64>, 6> for ConstantTwist {
    fn rates(&self, _t: f64, _x: &SE3Cotangent<f64>) -> (Twist<f64, 6>, Momentum<f64, 6>) {
        (self.0, Momentum::zero())
    }
}

struct Free(Kirchhoff<f64>);
impl PhaseFlow<SE3<f64>, 6> for Free {
    fn rates(&self, _t: f64, x: &SE3Cotangent<f64>) -> (Twist<f64, 6>, Momentum<f64, 6>) {
        self.0.rates(x, &Momentum::zero())
    }
}

/// The BlueROV2 coasting in an ideal fluid from a generic twist (never a constant twist).
fn free_body() -> (Free, SE3Cotangent<f64>) {
    let inertia = bluerov();
    let x0 = SE3Cotangent::new(
        SE3::identity(),
        inertia.momentum(&Twist::from_fn(|i| [1.5, -1.0, 2.0, 0.5, 0.2, -0.3][i])),
    );
    (Free(Kirchhoff::ideal(inertia)), x0)
}

/// A torque-free asymmetric rigid body on SO(3) (tumbling, never a constant twist).
struct Tumble(Matrix3<f64>);
impl PhaseFlow<SO3<f64>, 3> for Tumble {
    fn rates(&self, _t: f64, x: &SO3Cotangent<f64>) -> (Twist<f64, 3>, Momentum<f64, 3>) {
        let u = Twist(self.0 * x.p.0);
        (u, SO3::coad(&u, &x.p))
    }
}

#[test]
fn constant_twist_motion_is_exact() {
    let u = Twist::from_fn(|i| [0.9, -1.3, 0.4, 1.0, -0.5, 2.0][i]);
    let flow = ConstantTwist(u);
    let q0 = SE3::exp(&Twist::from_fn(|i| [0.2, 0.1, -0.3, 1.0, 2.0, 3.0][i]));
    let mut x = SE3Cotangent::new(q0, Momentum::zero());
    let (h, n) = (0.01, 1000);
    for k in 0..n {
        x = rkmk4_step(&flow, k as f64 * h, &x, h);
    }
    let exact = q0.compose(&SE3::exp(&(u * (h * n as f64))));
    assert_close(&se3_coords(&x.q), &se3_coords(&exact), 1e-12, "Q(10 s)");
}

#[test]
fn fourth_order_convergence() {
    let (flow, x0) = free_body();
    let run = |h: f64| {
        let mut x = x0;
        let n = (2.0 / h).round() as usize;
        for k in 0..n {
            x = rkmk4_step(&flow, k as f64 * h, &x, h);
        }
        x
    };
    let reference = run(1e-4);
    let err = |h: f64| {
        let x = run(h);
        let dq = x.q.inverse().compose(&reference.q).log().0.norm();
        dq + (x.p - reference.p).0.norm()
    };
    let (e1, e2) = (err(0.04), err(0.02));
    let order = (e1 / e2).log2();
    assert!(
        (3.6..4.6).contains(&order),
        "observed order {order} (errors {e1:e}, {e2:e})"
    );
}

#[test]
fn rotation_stays_orthonormal_for_an_hour() {
    let flow = Tumble(Matrix3::from_diagonal(
        &kirchhoff_lie::nalgebra::Vector3::new(1.0 / 0.2, 1.0 / 0.3, 1.0 / 0.5),
    ));
    let mut x = SO3Cotangent::new(
        SO3::identity(),
        Momentum(kirchhoff_lie::nalgebra::Vector3::new(0.3, 0.05, 0.4)),
    );
    let h = 0.01;
    let mut worst = 0.0f64;
    for k in 0..360_000 {
        x = rkmk4_step(&flow, k as f64 * h, &x, h);
        if k % 1000 == 0 {
            let r = x.q.matrix();
            worst = worst.max((r.transpose() * r - Matrix3::identity()).abs().max());
        }
    }
    let r = x.q.matrix();
    worst = worst.max((r.transpose() * r - Matrix3::identity()).abs().max());
    assert!(worst < 1e-12, "|RᵀR - I| reached {worst:e}");
    assert!((r.determinant() - 1.0).abs() < 1e-12);
}

/// RKMK 5(4): the solution converges with order 5, the error estimate is `O(h⁵)`, and the
/// constant-twist motion is exact.
#[test]
fn dormand_prince_pair_orders() {
    let (flow, x0) = free_body();
    let run = |h: f64| {
        let mut x = x0;
        for k in 0..(2.0 / h).round() as usize {
            x = rkmk45_step(&flow, k as f64 * h, &x, h).next;
        }
        x
    };
    let reference = run(2e-3);
    let err = |h: f64| {
        let x = run(h);
        x.q.inverse().compose(&reference.q).log().0.norm() + (x.p - reference.p).0.norm()
    };
    let (e1, e2) = (err(0.08), err(0.04));
    let order = (e1 / e2).log2();
    assert!(
        (4.5..5.6).contains(&order),
        "observed order {order} ({e1:e}, {e2:e})"
    );
    // the local error estimate of one step
    let est = |h: f64| {
        let (de, dp) = rkmk45_step(&flow, 0.0, &x0, h).error;
        de.0.norm() + dp.0.norm()
    };
    let local = (est(0.1) / est(0.05)).log2();
    assert!((4.5..5.6).contains(&local), "estimate scales as h^{local}");

    let u = Twist::from_fn(|i| [0.9, -1.3, 0.4, 1.0, -0.5, 2.0][i]);
    let q0 = SE3::exp(&Twist::from_fn(|i| [0.2, 0.1, -0.3, 1.0, 2.0, 3.0][i]));
    let step = rkmk45_step(
        &ConstantTwist(u),
        0.0,
        &SE3Cotangent::new(q0, Momentum::zero()),
        0.7,
    );
    let (x, de) = (step.next, step.error.0);
    let exact = q0.compose(&SE3::exp(&(u * 0.7)));
    assert_close(&se3_coords(&x.q), &se3_coords(&exact), 1e-13, "Q(0.7 s)");
    assert!(
        de.0.norm() < 1e-14,
        "no error to estimate: {:e}",
        de.0.norm()
    );
    // the continuous extension is exact too, at every fraction of the step
    let mid = step.at(0.3);
    let exact = q0.compose(&SE3::exp(&(u * 0.21)));
    assert_close(&se3_coords(&mid.q), &se3_coords(&exact), 1e-13, "Q(0.21 s)");
}

/// The continuous extension of one RKMK 5(4) step: exact at both ends, and its error inside the
/// step shrinks like `h⁵` (an interpolant of order 4).
#[test]
fn dense_output_order() {
    let (flow, x0) = free_body();
    // the reference at t: many small steps
    let reference = |t: f64| {
        let n = 200;
        let mut x = x0;
        for k in 0..n {
            x = rkmk45_step(&flow, k as f64 * t / n as f64, &x, t / n as f64).next;
        }
        x
    };
    let distance = |a: &SE3Cotangent<f64>, b: &SE3Cotangent<f64>| {
        a.q.inverse().compose(&b.q).log().0.norm() + (a.p - b.p).0.norm()
    };
    let err = |h: f64| {
        let s = rkmk45_step(&flow, 0.0, &x0, h);
        assert!(distance(&s.at(0.0), &x0) < 1e-15);
        assert!(distance(&s.at(1.0), &s.next) < 1e-14);
        distance(&s.at(0.4), &reference(0.4 * h))
    };
    // pre-asymptotic above: the ratio is 67, 51, 39 for h = 0.2, 0.1, 0.05
    let (e1, e2) = (err(0.025), err(0.0125));
    let order = (e1 / e2).log2();
    assert!(
        (4.4..5.8).contains(&order),
        "interpolation error scales as h^{order} ({e1:e}, {e2:e})"
    );
}
