//! The certified level `c*` (`docs/math.md`, section 13), exactly over ℚ: for rational gains the
//! potential's critical points other than the identity (half turns about the eigenvectors of
//! `K^R_p`, which are rational for `K = Rᵀ D R` with a Cayley rotation `R`) have `∇Φ = 0` and
//! `Φ = tr K - λᵢ` exactly, so `c* = min (tr K - λᵢ) = λ₁ + λ₂`; the library's `c*` for the same
//! gains in f64 agrees.

use kirchhoff_dynamics::certified::CertifiedLevel;
use kirchhoff_dynamics::controller::TrackingGains;
use kirchhoff_dynamics::gains::{SE2Gains, SE3Gains, SO3Gains};
use kirchhoff_lie::nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
use kirchhoff_lie::{SE2, SE3, SO2, SO3};
use kirchhoff_proofs::exact::Rng;
use kirchhoff_proofs::rational::Q;
use num_traits::{One, Zero};

/// `2 v vᵀ - I` for a unit vector `v`: the half turn about `v`.
fn half_turn(v: &Vector3<Q>) -> SO3<Q> {
    SO3::from_matrix_unchecked(v * v.transpose() * Q::new(2, 1) - Matrix3::identity())
}

fn min_exact(values: &[Q]) -> Q {
    *values
        .iter()
        .min_by(|a, b| a.value().cmp(&b.value()))
        .expect("values")
}

#[test]
fn certified_level_exact() {
    let mut rng = Rng::new(90);
    let points = kirchhoff_proofs::exact::points();
    for _ in 0..points {
        Q::scope(|| {
            let mut next = || rng.sample();
            // K = Rᵀ D R, D = diag(1 + tᵢ²): symmetric positive definite with rational
            // eigenvectors, the rows of R
            let d: [Q; 3] = std::array::from_fn(|_| {
                let t = next();
                Q::one() + t * t
            });
            let r = SO3::cayley(&Vector3::new(next(), next(), next()));
            let rm = *r.matrix();
            let k = rm.transpose() * Matrix3::from_diagonal(&Vector3::from(d)) * rm;
            let gains = SE3Gains {
                k_rp: k,
                k_rd: Matrix3::identity(),
                k_xp: Matrix3::identity(),
                k_xd: Matrix3::identity(),
            };
            let so3 = SO3Gains {
                k_rp: k,
                k_rd: Matrix3::identity(),
            };
            let trace = k.trace();
            let mut levels = Vec::new();
            for (i, &di) in d.iter().enumerate() {
                let v: Vector3<Q> = rm.row(i).transpose();
                let h = half_turn(&v);
                let q = SE3::new(h, Vector3::zeros());
                // a critical point, at the level tr K - λᵢ
                assert!(
                    gains
                        .potential_gradient(&q)
                        .0
                        .iter()
                        .all(|g| g.is_exactly_zero()),
                    "∇Φ ≠ 0 at the half turn about eigenvector {i}"
                );
                assert!(
                    so3.potential_gradient(&h)
                        .0
                        .iter()
                        .all(|g| g.is_exactly_zero())
                );
                assert_eq!(gains.potential(&q), trace - di);
                assert_eq!(so3.potential(&h), trace - di);
                levels.push(trace - di);
            }
            let exact = min_exact(&levels);
            // c* = λ₁ + λ₂: the sum of the two smallest
            let mut sorted = d;
            sorted.sort_by_key(|a| a.value());
            assert_eq!(exact, sorted[0] + sorted[1]);
            // the library's c* of the same gains in f64
            let f = SE3Gains::new(
                k.map(Q::to_f64),
                Matrix3::identity(),
                Matrix3::identity(),
                Matrix3::identity(),
            )
            .expect("positive definite");
            let ours = f.certified_level();
            let want = exact.to_f64();
            assert!(
                (ours - want).abs() <= 1e-12 * want,
                "library c* = {ours}, exact {want}"
            );
            let so3f = SO3Gains::new(k.map(Q::to_f64), Matrix3::identity()).unwrap();
            assert!((so3f.certified_level() - want).abs() <= 1e-12 * want);
            // SE(2): the half turn ψ = π, at Φ = 2 k^R_p
            let kp = d[0];
            let se2 = SE2Gains {
                k_rp: kp,
                k_rd: Q::one(),
                k_xp: Matrix2::identity(),
                k_xd: Matrix2::identity(),
            };
            let pi = SE2::new(
                SO2::from_complex_unchecked(-Q::one(), Q::zero()),
                Vector2::zeros(),
            );
            assert!(
                se2.potential_gradient(&pi)
                    .0
                    .iter()
                    .all(|g| g.is_exactly_zero())
            );
            assert_eq!(se2.potential(&pi), kp * Q::new(2, 1));
            let se2f =
                SE2Gains::new(kp.to_f64(), 1.0, Matrix2::identity(), Matrix2::identity()).unwrap();
            assert_eq!(se2f.certified_level(), 2.0 * kp.to_f64());
        });
    }
    println!(
        "c* exact at {points} random rational gains: the half turns about the eigenvectors are \
         critical at tr K - λᵢ, c* = λ₁ + λ₂, the library's f64 value within 1e-12"
    );
}
