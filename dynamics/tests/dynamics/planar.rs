//! The planar vessel (CyberShip II on SE(2) ⋉ se(2)*): its Lie–Poisson equations are Fossen's
//! 3-DOF model, and the same generic tracker that flies the submersible drives it along a
//! figure-eight written once as a curve.

use kirchhoff_dynamics::closed_loop::{ClosedLoop, StepSettings, simulate};
use kirchhoff_dynamics::controller::SE2Tracker;
use kirchhoff_dynamics::gains::SE2Gains;
use kirchhoff_dynamics::model::{LiePoisson, PlanarTerms, PlanarVessel, Plant};
use kirchhoff_dynamics::trajectory::{CurveTrajectory, FigureEight, Trajectory};
use kirchhoff_dynamics::vehicle::cybership2;
use kirchhoff_lie::nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
use kirchhoff_lie::{LieGroup, Momentum, SE2, SE2Cotangent, SO2, Twist};
use proptest::prelude::*;

/// Fossen's 3-DOF Coriolis–centripetal matrix of a symmetric `M` (`m2c` for 3x3, `M₁₂ = M₁₃ = 0`)
/// on `ν = (u, v, r)`.
fn fossen_coriolis(m: &Matrix3<f64>, nu: &Vector3<f64>) -> Matrix3<f64> {
    let (u, v, r) = (nu[0], nu[1], nu[2]);
    let c13 = -m[(1, 1)] * v - m[(1, 2)] * r;
    let c23 = m[(0, 0)] * u;
    Matrix3::new(0.0, 0.0, c13, 0.0, 0.0, c23, -c13, -c23, 0.0)
}

/// `(r, u, v)` ↔ `(u, v, r)`.
fn to_fossen(a: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(a[1], a[2], a[0])
}

proptest! {
    /// With no input, `Ṗ = ad*_U P` on SE(2) equals Fossen's `M ν̇ = -C(ν) ν` for the vessel's
    /// inertia (reordered), so the Kirchhoff form and the marine-craft form agree, Munk moment
    /// included.
    #[test]
    fn lie_poisson_on_se2_is_fossens_3dof_model(u in proptest::array::uniform3(-2.0..2.0f64)) {
        let inertia = cybership2::inertia();
        let plant = LiePoisson::<SE2<f64>, 3>::new(inertia);
        let twist = Twist(Vector3::from(u));
        let x = SE2Cotangent::new(SE2::identity(), inertia.momentum(&twist));
        let (_, pdot) = plant.rates(&x, &Momentum::zero());
        let m = inertia.matrix();
        // M in Fossen's order
        let perm = Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0);
        let mf = perm * m * perm.transpose();
        let nu = to_fossen(&twist.0);
        let fossen = -(fossen_coriolis(&mf, &nu) * nu);
        prop_assert!((to_fossen(&pdot.0) - fossen).abs().max() < 1e-12, "{} vs {}", to_fossen(&pdot.0), fossen);
    }
}

/// The library's figure-eight, 4 m by 2 m, a loop in about 126 s.
const EIGHT: FigureEight = FigureEight {
    half_length: 2.0,
    half_width: 1.0,
    rate: 0.05,
};

fn gains() -> SE2Gains<f64> {
    SE2Gains::new(
        20.0,
        10.0,
        Matrix2::identity() * 10.0,
        Matrix2::identity() * 20.0,
    )
    .unwrap()
}

/// The ideal planar scenario: the generic tracker on SE(2), a figure-eight with feed-forward by
/// dual numbers, RKMK4 at 100 Hz for 160 s. `L_E` is non-increasing at every sample (within
/// 1e-12 of the larger value) and falls at least 15 orders of magnitude (to about 2e-15; below
/// about 1e-18 the round-off of the state makes it fluctuate, as on SE(3) over long runs).
#[test]
fn planar_vessel_tracks_a_figure_eight() {
    let inertia = cybership2::inertia();
    let tracker = SE2Tracker::new(inertia, gains());
    let plant = PlanarVessel {
        ideal: LiePoisson::new(inertia),
        terms: None,
    };
    let eight = CurveTrajectory::new(EIGHT, inertia);
    let d0 = eight.desired(0.0);
    let q0 =
        d0.q.compose(&SE2::new(SO2::from_angle(2.5), Vector2::new(1.0, -1.5)));
    let x0 = SE2Cotangent::new(q0, Momentum::zero());
    let cl = ClosedLoop::new(&plant, &tracker, &eight);
    let settings = StepSettings::new(0.01, 160.0, 10).unwrap();
    let mut samples = Vec::new();
    simulate(&cl, x0, &settings, |s| samples.push(*s)).expect("the planar loop integrates");
    let l0 = samples[0].lyapunov;
    for w in samples.windows(2) {
        let (a, b) = (w[0].lyapunov, w[1].lyapunov);
        assert!(
            b - a <= 1e-12 * a.max(b),
            "L rose at t = {}: {a:e} -> {b:e}",
            w[1].t
        );
    }
    let last = samples.last().unwrap();
    let orders = (l0 / last.lyapunov.max(f64::MIN_POSITIVE)).log10();
    assert!(
        orders >= 15.0,
        "L fell only {orders:.1} orders ({l0:e} -> {:e})",
        last.lyapunov
    );
    let pos = (last.x.q.translation - last.desired.q.translation).norm();
    assert!(pos < 1e-6, "final position error {pos:e}");
}

/// With the identified damping (unknown to the controller) and a current the loop stays bounded
/// but keeps an offset: the tracker has no integral action.
#[test]
fn planar_vessel_with_damping_and_current_keeps_an_offset() {
    let inertia = cybership2::inertia();
    let tracker = SE2Tracker::new(inertia, gains());
    let plant = PlanarVessel {
        ideal: LiePoisson::new(inertia),
        terms: Some(PlanarTerms {
            linear_damping: cybership2::diagonal_damping(),
            quadratic_damping: [0.0; 3],
            current: Vector2::new(0.1, 0.05),
            disturbance_force: Vector2::zeros(),
            disturbance_torque: 0.0,
        }),
    };
    let eight = CurveTrajectory::new(EIGHT, inertia);
    let x0 = SE2Cotangent::new(eight.desired(0.0).q, Momentum::zero());
    let cl = ClosedLoop::new(&plant, &tracker, &eight);
    let settings = StepSettings::new(0.01, 150.0, 100).unwrap();
    let mut last = None;
    simulate(&cl, x0, &settings, |s| last = Some(*s)).expect("bounded");
    let last = last.unwrap();
    let pos = (last.x.q.translation - last.desired.q.translation).norm();
    assert!(pos.is_finite() && pos < 0.5, "position error {pos}");
    assert!(
        pos > 1e-4,
        "an unmodelled current should leave an offset: {pos:e}"
    );
}
