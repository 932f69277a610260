//! The Kirchhoff equations: Fossen's Coriolis cross-check, conserved quantities, damping.

use super::common::*;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::model::{Kirchhoff, LiePoisson, ModelTerms, Plant};
use kirchhoff_dynamics::validation::ParameterError;
use kirchhoff_dynamics::vehicle;
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, Twist, skew};
use proptest::prelude::*;

/// Fossen's `m2c` (MSS toolbox): the rigid-body/added-mass Coriolis matrix from the inertia in
/// Fossen's order `ν = (v, ω)`.
fn fossen_m2c(m: &Matrix6<f64>, nu: &Vector6<f64>) -> Matrix6<f64> {
    let m = (m + m.transpose()) * 0.5;
    let m11 = m.fixed_view::<3, 3>(0, 0);
    let m12 = m.fixed_view::<3, 3>(0, 3);
    let m21 = m12.transpose();
    let m22 = m.fixed_view::<3, 3>(3, 3);
    let nu1 = nu.fixed_rows::<3>(0);
    let nu2 = nu.fixed_rows::<3>(3);
    let dt1: Vector3<f64> = m11 * nu1 + m12 * nu2;
    let dt2: Vector3<f64> = m21 * nu1 + m22 * nu2;
    let mut c = Matrix6::zeros();
    c.fixed_view_mut::<3, 3>(0, 3).copy_from(&-skew(&dt1));
    c.fixed_view_mut::<3, 3>(3, 0).copy_from(&-skew(&dt1));
    c.fixed_view_mut::<3, 3>(3, 3).copy_from(&-skew(&dt2));
    c
}

/// Block-swaps `[[J, D], [Dᵀ, M]]` into Fossen's `[[M, Dᵀ], [D, J]]`.
fn swap(a: &Matrix6<f64>) -> Matrix6<f64> {
    Matrix6::from_fn(|r, c| a[((r + 3) % 6, (c + 3) % 6)])
}

proptest! {
    /// `eq:se3_dynamics` with zero input equals `-C(ν)ν` of Fossen's `m2c` (`docs/math.md` §4).
    #[test]
    fn fossen_coriolis_cross_check(u in six(3.0)) {
        let inertia = bluerov();
        let plant = LiePoisson::<SE3<f64>, 6>::new(inertia);
        let u = Twist::<f64, 6>::from_fn(|i| u[i]);
        let p = inertia.momentum(&u);
        let (_, pdot) = plant.lie_poisson(&p, &Momentum::zero());
        let nu = Vector6::from_fn(|i, _| u.get((i + 3) % 6));
        let fossen = -fossen_m2c(&swap(inertia.matrix()), &nu) * nu; // (ṗ, π̇)
        let ours = Vector6::from_fn(|i, _| pdot.get((i + 3) % 6));
        prop_assert!((fossen - ours).abs().max() < 4e-14 * (1.0 + fossen.abs().max()));
    }

    /// With zero input, `dh/dt = Uᵀ ad*_U P = 0`, and Kirchhoff's integrals `|p|²`, `π·p` are
    /// constant (`d/dt` by the vector field).
    #[test]
    fn energy_and_casimirs_are_conserved(x in state()) {
        let inertia = bluerov();
        let plant = Kirchhoff::ideal(inertia);
        let (u, pdot) = plant.rates(&x, &Momentum::zero());
        let (pi, p) = x.p.split();
        let (pid, pdd) = pdot.split();
        let scale = 1.0 + x.p.0.norm_squared();
        prop_assert!(pdot.pair(&u).abs() < 1e-13 * scale);
        prop_assert!(p.dot(&pdd).abs() < 1e-13 * scale);
        prop_assert!((pid.dot(&p) + pi.dot(&pdd)).abs() < 1e-13 * scale);
    }

    /// Damping only removes energy: `dh/dt = Uᵀ W_damping ≤ 0` (no current, no disturbance).
    #[test]
    fn damping_dissipates(x in state()) {
        let plant = Kirchhoff { terms: Some(vehicle::bluerov2::damping()), ..Kirchhoff::ideal(bluerov()) };
        let (u, pdot) = plant.rates(&x, &Momentum::zero());
        prop_assert!(pdot.pair(&u) <= 1e-12 * (1.0 + x.p.0.norm_squared()));
        let terms = vehicle::bluerov2::damping();
        let d = terms.wrench(&x.q, &u);
        prop_assert!(d.pair(&u) < 0.0 || u.0.norm() == 0.0);
    }

    /// A constant inertial disturbance force appears in the body frame as `Rᵀ f`.
    #[test]
    fn disturbance_is_inertial(x in state(), f in proptest::array::uniform3(-5.0..5.0f64)) {
        let terms = ModelTerms { disturbance_force: Vector3::from(f), ..ModelTerms::default() };
        let w = terms.wrench(&x.q, &Twist::zero());
        let (tau, fb) = w.split();
        prop_assert!(tau.norm() == 0.0);
        prop_assert!((x.q.rotation.matrix() * fb - Vector3::from(f)).norm() < 1e-13 * 10.0);
    }
}

#[test]
fn energy_is_conserved_along_a_simulated_free_motion() {
    use kirchhoff_dynamics::integrator::{PhaseFlow, rkmk4_step};
    struct Free(Kirchhoff<f64>);
    impl PhaseFlow<SE3<f64>, 6> for Free {
        fn rates(&self, _t: f64, x: &SE3Cotangent<f64>) -> (Twist<f64, 6>, Momentum<f64, 6>) {
            self.0.rates(x, &Momentum::zero())
        }
    }
    let inertia = bluerov();
    let flow = Free(Kirchhoff::ideal(inertia));
    let mut x = SE3Cotangent::new(
        SE3::identity(),
        inertia.momentum(&Twist::from_fn(|i| [0.7, -0.4, 1.1, 0.5, 0.2, -0.3][i])),
    );
    let h0 = inertia.energy(&x.p);
    let (pi0, p0) = x.p.split();
    for k in 0..20_000 {
        x = rkmk4_step(&flow, k as f64 * 1e-3, &x, 1e-3);
    }
    let (pi, p) = x.p.split();
    assert!(
        (inertia.energy(&x.p) - h0).abs() < 1e-10 * h0,
        "energy drift"
    );
    assert!((p.norm_squared() - p0.norm_squared()).abs() < 1e-10 * p0.norm_squared());
    assert!((pi.dot(&p) - pi0.dot(&p0)).abs() < 1e-10 * (1.0 + pi0.dot(&p0).abs()));
}

#[test]
fn inertia_validation() {
    let good = *bluerov().matrix();
    let mut asym = good;
    asym[(0, 4)] += 0.1;
    assert!(matches!(
        Inertia::new(asym),
        Err(ParameterError::InertiaNotSymmetric { .. })
    ));
    let mut indefinite = good;
    indefinite[(5, 5)] = -1.0;
    assert!(matches!(
        Inertia::new(indefinite),
        Err(ParameterError::InertiaNotPositiveDefinite { .. })
    ));
    let mut nan = good;
    nan[(2, 2)] = f64::NAN;
    let err = Inertia::new(nan).unwrap_err();
    assert!(
        matches!(
            err,
            ParameterError::NonFinite {
                what: "inertia",
                index: Some(14),
                value,
            } if value.is_nan()
        ),
        "{err:?}"
    );
    assert_eq!(err.to_string(), "inertia[14] = NaN is not finite");
    // a coupling so large that the matrix is indefinite although every block is fine
    let big_d = skew(&Vector3::new(0.0, 0.0, 5.0));
    let err = Inertia::from_blocks(
        Matrix3::identity() * 0.28,
        big_d,
        Matrix3::identity() * 17.0,
    )
    .unwrap_err();
    assert!(
        matches!(err, ParameterError::InertiaNotPositiveDefinite { .. }),
        "{err}"
    );
    assert!(err.to_string().contains("positive definite"));
    // the preset is valid and its inverse is the inverse
    let i = bluerov();
    assert!((i.matrix() * i.inverse() - Matrix6::identity()).abs().max() < 1e-14);
    assert_eq!(i.matrix()[(0, 4)], -vehicle::bluerov2::D_VECTOR[2]);
    assert_eq!(i.matrix()[(1, 3)], vehicle::bluerov2::D_VECTOR[2]);
}
