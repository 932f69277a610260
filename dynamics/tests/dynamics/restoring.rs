//! Gravity and buoyancy: Fossen's restoring vector, the potential conserved along the free
//! plant, the advected form along a simulation, the BlueROV2 Heavy's preset, validation.

use super::common::*;
use kirchhoff_dynamics::integrator::rkmk4_step;
use kirchhoff_dynamics::model::{Kirchhoff, ModelTerms};
use kirchhoff_dynamics::restoring::{
    Advected, Restoring, RestoringFeedback, RestoringLaw, gravity_direction,
};
use kirchhoff_dynamics::sampled::Held;
use kirchhoff_dynamics::validation::ParameterError;
use kirchhoff_dynamics::vehicle::bluerov2;
use kirchhoff_lie::nalgebra::{Matrix3, Vector3, Vector6};
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, SO3, Wrench};
use proptest::prelude::*;

/// Fossen's restoring vector `g(η)` for `R = R_z(ψ) R_y(θ) R_x(φ)`, in his order (force first),
/// written from his *Handbook of Marine Craft Hydrodynamics and Motion Control* (2011), eq. 4.6;
/// the restoring force on the body is `-g(η)`.
fn fossen_g(w: f64, b: f64, rg: [f64; 3], rb: [f64; 3], phi: f64, theta: f64) -> Vector6<f64> {
    let (sp, cp, st, ct) = (phi.sin(), phi.cos(), theta.sin(), theta.cos());
    let [xg, yg, zg] = rg;
    let [xb, yb, zb] = rb;
    Vector6::new(
        (w - b) * st,
        -(w - b) * ct * sp,
        -(w - b) * ct * cp,
        -(yg * w - yb * b) * ct * cp + (zg * w - zb * b) * ct * sp,
        (zg * w - zb * b) * st + (xg * w - xb * b) * ct * cp,
        -(xg * w - xb * b) * ct * sp - (yg * w - yb * b) * st,
    )
}

fn zyx(phi: f64, theta: f64, psi: f64) -> SO3<f64> {
    let rx = Matrix3::new(
        1.0,
        0.0,
        0.0,
        0.0,
        phi.cos(),
        -phi.sin(),
        0.0,
        phi.sin(),
        phi.cos(),
    );
    let ry = Matrix3::new(
        theta.cos(),
        0.0,
        theta.sin(),
        0.0,
        1.0,
        0.0,
        -theta.sin(),
        0.0,
        theta.cos(),
    );
    let rz = Matrix3::new(
        psi.cos(),
        -psi.sin(),
        0.0,
        psi.sin(),
        psi.cos(),
        0.0,
        0.0,
        0.0,
        1.0,
    );
    SO3::from_matrix(rz * ry * rx).expect("a product of rotations")
}

fn restoring_strategy() -> impl Strategy<Value = Restoring<f64>> {
    (
        0.0..200.0f64,
        0.0..200.0f64,
        proptest::array::uniform3(-0.3..0.3f64),
        proptest::array::uniform3(-0.3..0.3f64),
    )
        .prop_map(|(w, b, g, c)| Restoring {
            weight: w,
            buoyancy: b,
            centre_of_gravity: Vector3::from(g),
            centre_of_buoyancy: Vector3::from(c),
        })
}

proptest! {
    /// `eq:restoring`: `W_rest(Q) = (c × Γ, (W - B) Γ)` equals Fossen's `-g(η)` (blocks swapped)
    /// at random attitudes, weights, buoyancies and centres.
    #[test]
    fn fossen_restoring_cross_check(
        r in restoring_strategy(),
        phi in -3.1..3.1f64, theta in -1.5..1.5f64, psi in -3.1..3.1f64,
        x in proptest::array::uniform3(-50.0..50.0f64),
    ) {
        let q = SE3::new(zyx(phi, theta, psi), Vector3::from(x));
        let ours = r.wrench(&q);
        let g = fossen_g(
            r.weight, r.buoyancy, r.centre_of_gravity.into(), r.centre_of_buoyancy.into(), phi, theta,
        );
        let fossen = Vector6::from_fn(|i, _| -g[(i + 3) % 6]);
        prop_assert!((ours.0 - fossen).abs().max() < 1e-12 * (1.0 + fossen.abs().max()));
    }
}

/// The free plant with the potential conserves `H + V` (RKMK4: the drift is the method's,
/// shrinking like `h⁴`), and the advected form, integrated on its own in `(P, Γ)` by classical
/// RK4, follows the same motion: its `P` and `Γ` stay with the plant's `P` and `Rᵀe₃` to the two
/// methods' fourth-order difference.
#[test]
fn energy_with_the_potential_is_conserved_and_the_advected_form_agrees() {
    let inertia = bluerov();
    let terms = ModelTerms {
        restoring: bluerov2::restoring(),
        ..ModelTerms::default()
    };
    let plant = Kirchhoff {
        terms: Some(terms),
        ..Kirchhoff::ideal(inertia)
    };
    let advected = Advected {
        inertia,
        restoring: terms.restoring,
    };
    let energy = |x: &SE3Cotangent<f64>| inertia.energy(&x.p) + terms.restoring.potential(&x.q);
    let run = |h: f64| {
        // tipped 1 rad, spinning and moving
        let mut x = SE3Cotangent::new(
            SE3::new(
                SO3::exp(&kirchhoff_lie::Twist(Vector3::new(1.0, 0.3, 0.0))),
                Vector3::zeros(),
            ),
            Momentum::from_fn(|i| [0.1, -0.2, 0.3, 2.0, 1.0, -1.0][i]),
        );
        let flow = Held {
            plant: &plant,
            w: Wrench::zero(),
        };
        let e0 = energy(&x);
        // the advected state, by RK4 in ℝ⁶ × ℝ³
        let (mut p, mut gamma) = (x.p, gravity_direction(&x.q));
        let f = |p: &Momentum<f64, 6>, g: &Vector3<f64>| {
            let (_, pdot, gdot) = advected.rates(p, g, &Wrench::zero());
            (pdot, gdot)
        };
        let steps = (10.0 / h).round() as usize;
        let (mut drift, mut gap) = (0.0f64, 0.0f64);
        for k in 0..steps {
            let (p1, g1) = f(&p, &gamma);
            let (p2, g2) = f(&(p + p1 * (h / 2.0)), &(gamma + g1 * (h / 2.0)));
            let (p3, g3) = f(&(p + p2 * (h / 2.0)), &(gamma + g2 * (h / 2.0)));
            let (p4, g4) = f(&(p + p3 * h), &(gamma + g3 * h));
            p += (p1 + p2 * 2.0 + p3 * 2.0 + p4) * (h / 6.0);
            gamma += (g1 + g2 * 2.0 + g3 * 2.0 + g4) * (h / 6.0);
            x = rkmk4_step(&flow, k as f64 * h, &x, h);
            drift = drift.max((energy(&x) - e0).abs() / e0.abs());
            gap = gap
                .max((p - x.p).0.amax())
                .max((gamma - gravity_direction(&x.q)).amax());
        }
        (drift, gap)
    };
    let (coarse, coarse_gap) = run(1e-2);
    let (fine, fine_gap) = run(1e-3);
    println!(
        "energy drift {coarse:e} -> {fine:e}; advected vs direct {coarse_gap:e} -> {fine_gap:e}"
    );
    assert!(fine < 1e-8, "relative energy drift {fine:e} at h = 1 ms");
    // fourth order: ten times smaller step, at least 1000 times smaller difference
    assert!(
        fine < coarse * 1e-3,
        "drift {coarse:e} -> {fine:e}: not fourth order"
    );
    assert!(
        fine_gap < 1e-8,
        "advected and direct forms apart by {fine_gap:e}"
    );
    assert!(
        fine_gap < coarse_gap * 1e-3,
        "advected vs direct {coarse_gap:e} -> {fine_gap:e}: not fourth order"
    );
}

#[test]
fn the_heavy_is_slightly_positively_buoyant_with_a_righting_moment() {
    let r = bluerov2::restoring();
    assert!((r.weight - 112.815).abs() < 1e-9 && (r.buoyancy - 114.815).abs() < 1e-9);
    // c = W r_g - B r_b = (0, 0, 2.26) N m
    assert!((r.righting_stiffness() - 0.02 * 112.815).abs() < 1e-12);
    // upright: 2 N up, no moment; rolled 90° to starboard: the moment rights it (negative roll)
    let w = r.wrench(&SE3::identity());
    assert_eq!(w.0.as_slice(), &[0.0, 0.0, 0.0, 0.0, 0.0, -2.0]);
    let rolled = SE3::new(
        SO3::exp(&kirchhoff_lie::Twist(Vector3::new(
            core::f64::consts::FRAC_PI_2,
            0.0,
            0.0,
        ))),
        Vector3::zeros(),
    );
    assert!(r.wrench(&rolled).0[0] < -2.2);
    // the coupling D = m S(r_g) of the inertia comes from the same r_g
    assert!((bluerov2::D_VECTOR[2] - 11.5 * bluerov2::CENTRE_OF_GRAVITY[2]).abs() < 1e-12);
    assert!(r.check().is_ok());
}

#[test]
fn restoring_parameters_are_validated() {
    let mut r = bluerov2::restoring();
    r.weight = -1.0;
    assert!(matches!(
        r.check(),
        Err(ParameterError::OutOfRange {
            what: "restoring.weight",
            ..
        })
    ));
    let mut r = bluerov2::restoring();
    r.centre_of_buoyancy[1] = f64::NAN;
    assert!(matches!(
        r.check(),
        Err(ParameterError::NonFinite {
            what: "restoring.centre_of_buoyancy",
            index: Some(1),
            ..
        })
    ));
    let mut r = bluerov2::restoring();
    r.weight = f64::MAX;
    r.centre_of_gravity[0] = 10.0;
    assert!(r.check().is_err(), "W r_g overflows");
    // the credit law needs the centre of gravity below the centre of buoyancy
    let mut top_heavy = bluerov2::restoring();
    top_heavy.centre_of_gravity[2] = -0.02;
    assert!(RestoringFeedback::new(RestoringLaw::Credit, top_heavy).is_err());
    assert!(RestoringFeedback::new(RestoringLaw::Compensate, top_heavy).is_ok());
}

/// The three laws on the helix at rest: ignore adds nothing, compensate cancels the wrench at the
/// measured attitude, credit leaves the torque to the righting moment on a level trajectory.
#[test]
fn restoring_laws_on_the_helix() {
    use kirchhoff_dynamics::trajectory::{Helix, Trajectory};
    let inertia = bluerov();
    let d = Helix {
        radius: 2.0,
        rate: 0.2,
        climb_rate: 0.05,
        heading_offset: core::f64::consts::FRAC_PI_2,
    }
    .trajectory(&inertia)
    .desired(2.0);
    // tipped 0.3 rad in roll
    let q = d.q.compose(&SE3::new(
        SO3::exp(&kirchhoff_lie::Twist(Vector3::new(0.3, 0.0, 0.0))),
        Vector3::zeros(),
    ));
    let x = SE3Cotangent::new(q, Momentum::zero());
    let model = bluerov2::restoring();
    let law = |l| RestoringFeedback::new(l, model).unwrap().wrench(&x, &d);
    assert_eq!(law(RestoringLaw::Ignore), Wrench::zero());
    assert_eq!(law(RestoringLaw::Compensate), -model.wrench(&q));
    let credit = law(RestoringLaw::Credit);
    assert!(
        credit.split().0.norm() < 1e-12,
        "credit cancels no torque: {:?}",
        credit.split().0
    );
    assert!((credit.split().1 + model.wrench(&q).split().1).norm() < 1e-12);
}
