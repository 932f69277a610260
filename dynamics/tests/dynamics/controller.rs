//! The tracking law: the generic form equals the paper's components (`eq:tau_input`,
//! `eq:f_input`); `dL/dt = -dissipation ≤ 0` (`eq:dot_H_id`, the theorem); gain validation.

use super::common::*;
use kirchhoff_dynamics::controller::{Tracker, half_trace_potential};
use kirchhoff_dynamics::equal_forms::{coordinate_free_law, se3_body_frame_law, se3_component_law};
use kirchhoff_dynamics::gains::{SE3Gains, SO3Gains};
use kirchhoff_dynamics::tracking_error::{equivariant_error, equivariant_error_with, se3};
use kirchhoff_dynamics::validation::ParameterError;
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{LieGroup, SO3, Twist};
use proptest::prelude::*;

proptest! {
    /// The coordinate-free law (`docs/math.md` §6) equals `eq:tau_input`, `eq:f_input`.
    #[test]
    fn generic_law_equals_component_law(x in state(), d in desired(), g in gains()) {
        let inertia = bluerov();
        let tracker = Tracker { inertia, gains: g };
        let w = tracker.control(&x, &d).wrench;
        let c = se3_component_law(&x, &d, &inertia, &g);
        assert_close(&w.0.iter().copied().collect::<Vec<_>>(), &c.0.iter().copied().collect::<Vec<_>>(), 1e-12, "τ, f");
        let r = coordinate_free_law(&tracker, &x, &d);
        assert_close(&w.0.iter().copied().collect::<Vec<_>>(), &r.0.iter().copied().collect::<Vec<_>>(), 1e-12, "as derived");
        let b = se3_body_frame_law(&x, &d, &inertia, &g);
        assert_close(&w.0.iter().copied().collect::<Vec<_>>(), &b.0.iter().copied().collect::<Vec<_>>(), 1e-12, "body-frame gains");
    }

    /// `Q_E` from the quaternion product equals `Q Q_d⁻¹` from the matrices, and the law with it
    /// supplied equals the law computing it.
    #[test]
    fn error_pose_from_quaternions(x in state(), d in desired(), g in gains()) {
        let (q, qd) = (x.q.rotation.to_quaternion(), d.q.rotation.to_quaternion());
        let e = se3::error_pose(&q, &x.q.translation, &qd, &d.q.translation);
        let m = x.q.compose(&d.q.inverse());
        assert_close(&se3_coords(&e), &se3_coords(&m), 1e-13, "Q_E");
        let tracker = Tracker { inertia: bluerov(), gains: g };
        let w = tracker.wrench(&x, &d);
        let v = tracker.wrench_with_error(&x, &d, &e);
        assert_close(w.0.as_slice(), v.0.as_slice(), 1e-12, "W with Q_E supplied");
        let (a, b) = (equivariant_error(&x, &d, &tracker.inertia), equivariant_error_with(&x, &d, &tracker.inertia, &e));
        assert_close(&[tracker.lyapunov(&a)], &[tracker.lyapunov(&b)], 1e-12, "L_E with Q_E supplied");
        assert_close(&[tracker.lyapunov(&a)], &[tracker.lyapunov_with_error(&x, &d, &e)], 1e-12, "L_E from ½⟨ΔP, 𝕀⁻¹ΔP⟩");
    }

    /// Along the closed loop, `dL_E/dt = -ω_Eᵀ K^R_d ω_E - v_Eᵀ K^x_d v_E`, with `dL/dt` taken by
    /// dual numbers along the vector field (independent of the claimed formula).
    #[test]
    fn lyapunov_derivative_is_minus_dissipation(x in state(), d in desired(), g in gains()) {
        let inertia = bluerov();
        let tracker = Tracker { inertia, gains: g };
        let out = tracker.control(&x, &d);
        let diss = tracker.dissipation(&out.error);
        let dual = Tracker { inertia: inertia.cast(), gains: g.cast() };
        let ed = equivariant_error(&lift_state(&x, &inertia, &out.wrench), &lift_desired(&d, &inertia), &dual.inertia);
        let ldot = dual.lyapunov(&ed).du;
        prop_assert!(diss >= 0.0);
        prop_assert!((ldot + diss).abs() < 1e-11 * (1.0 + diss + tracker.lyapunov(&out.error)), "L̇ = {ldot}, -D = {}", -diss);
    }

    /// `½ tr(K(I - R)) = ¼ tr(K (I-R)ᵀ(I-R))` for symmetric K.
    #[test]
    fn potential_sum_of_squares(r in rotation(), k in spd(3.0)) {
        let direct = 0.5 * (k * (Matrix3::identity() - r.matrix())).trace();
        prop_assert!((half_trace_potential(&k, r.matrix()) - direct).abs() < 1e-13 * (1.0 + direct.abs()));
    }
}

#[test]
fn potential_has_no_cancellation_near_identity() {
    // At θ = 1e-9 the potential is k θ²/2 = 5e-19 k; the naive trace loses it entirely.
    let k = Matrix3::identity() * 2.0;
    let r = SO3::exp(&Twist(Vector3::new(1e-9, 0.0, 0.0)));
    let got = half_trace_potential(&k, r.matrix());
    let want: f64 = 2.0 * 1e-18 / 2.0;
    assert!((got - want).abs() < 1e-6 * want, "{got:e} vs {want:e}");
    let naive = 0.5 * (k * (Matrix3::identity() - r.matrix())).trace();
    assert!(
        (naive - want).abs() > 1e-2 * want,
        "the naive form should have lost accuracy here"
    );
}

fn diag(a: f64, b: f64, c: f64) -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(a, b, c))
}

#[test]
fn gain_validation_both_sides_of_the_boundary() {
    let i = Matrix3::identity();
    // λ = (2, 2, -1.9): sums 4, 0.1, 0.1 > 0: accepted although indefinite
    assert!(SE3Gains::new(diag(2.0, 2.0, -1.9), i, i, i).is_ok());
    // λ = (2, 2, -2.1): 2 - 2.1 < 0: refused, naming the eigenvalues
    match SE3Gains::new(diag(2.0, 2.0, -2.1), i, i, i) {
        Err(ParameterError::RotationGainEigenvalues { lambda, .. }) => {
            assert_eq!(lambda, (-2.1, 2.0))
        }
        other => panic!("{other:?}"),
    }
    // exactly on the boundary λ₁ + λ₂ = 0: refused
    assert!(SE3Gains::new(diag(1.0, 3.0, -1.0), i, i, i).is_err());
    // a non-diagonal K^R_p with the same spectrum behaves the same
    let r = SO3::exp(&Twist(Vector3::new(0.3, -0.8, 0.5)));
    let rot = |d: Matrix3<f64>| {
        let k = r.matrix() * d * r.matrix().transpose();
        (k + k.transpose()) * 0.5
    };
    assert!(SE3Gains::new(rot(diag(2.0, 2.0, -1.9)), i, i, i).is_ok());
    assert!(SE3Gains::new(rot(diag(2.0, 2.0, -2.1)), i, i, i).is_err());
    // positive definiteness of the others, named
    for (which, res) in [
        ("K^R_d", SE3Gains::new(i, diag(1.0, 1.0, 0.0), i, i)),
        ("K^x_p", SE3Gains::new(i, i, diag(1.0, -1.0, 1.0), i)),
        ("K^x_d", SE3Gains::new(i, i, i, diag(0.0, 0.0, 0.0))),
    ] {
        match res {
            Err(ParameterError::GainNotPositiveDefinite { gain, .. }) => assert_eq!(gain, which),
            other => panic!("{which}: {other:?}"),
        }
    }
    let mut asym = i;
    asym[(0, 1)] = 0.5;
    let err = SE3Gains::new(i, asym, i, i).unwrap_err();
    assert!(
        matches!(err, ParameterError::GainNotSymmetric { gain: "K^R_d", .. }),
        "{err}"
    );
    assert!(err.to_string().contains("K^R_d"));
    assert!(matches!(
        SE3Gains::new(diag(f64::NAN, 1.0, 1.0), i, i, i),
        Err(ParameterError::NonFinite { .. })
    ));
    assert!(SO3Gains::new(diag(2.0, 2.0, -2.1), i).is_err());
    assert!(SO3Gains::new(i, i).is_ok());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// The law over `Lanes<f64, 4>` (four states, desired samples, inertias and gains side by
    /// side) is, lane by lane and bit for bit, the law over `f64`; so is the Lyapunov function.
    #[test]
    fn law_over_lanes_equals_the_law_lane_by_lane(
        x in proptest::array::uniform4(state()),
        d in proptest::array::uniform4(desired()),
        g in proptest::array::uniform4(gains()),
        s in proptest::array::uniform4(0.5..2.0f64),
    ) {
        use kirchhoff_dynamics::inertia::Inertia;
        use kirchhoff_lie::Pack;
        let trackers: [_; 4] = core::array::from_fn(|l| Tracker {
            inertia: Inertia::new(bluerov().matrix() * s[l]).expect("a scaled inertia"),
            gains: g[l],
        });
        let packed = Tracker::pack(&trackers);
        let (px, pd) = (Pack::pack(&x), Pack::pack(&d));
        let w = packed.wrench(&px, &pd);
        let q_e = px.q.compose(&pd.q.inverse());
        let lyapunov = packed.lyapunov_with_error(&px, &pd, &q_e);
        for l in 0..4 {
            let scalar = trackers[l].wrench(&x[l], &d[l]);
            let lanes = kirchhoff_lie::Momentum::unpack(&w, l);
            prop_assert_eq!(lanes.0.map(f64::to_bits), scalar.0.map(f64::to_bits));
            let q_e = x[l].q.compose(&d[l].q.inverse());
            let scalar = trackers[l].lyapunov_with_error(&x[l], &d[l], &q_e);
            prop_assert_eq!(lyapunov.lane(l).to_bits(), scalar.to_bits());
        }
    }
}
