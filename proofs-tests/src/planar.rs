//! Exact sample points on `SE(2) ⋉ se(2)*`, the phase space of a planar vessel: the same
//! randomised proofs as for SE(3) ([`exact`](crate::exact)), on a second group.
//!
//! Rotations are the Cayley transform in the plane, `z = ((1 - a²) + 2a i)/(1 + a²)`, exactly of
//! unit modulus over ℚ; inertias are drawn as for SE(3) ([`inertia`]).

use crate::exact::{Space, constant, inertia, lifted};
use kirchhoff_dynamics::gains::SE2Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_lie::nalgebra::{Matrix2, Vector2};
use kirchhoff_lie::{Dual, Momentum, SE2, SE2Cotangent, SO2, Scalar, Wrench};

/// Everything a planar identity is evaluated at.
#[derive(Clone, Copy, Debug)]
pub struct PlanarPoint<S: Scalar> {
    /// The state `(Q, P)`.
    pub x: SE2Cotangent<S>,
    /// The desired sample `(Q_d, P_d, W_d)`.
    pub d: Desired<SE2<S>, 3>,
    /// The inertia (with its exact inverse), coupled in every entry.
    pub inertia: Inertia<S, 3>,
    /// Gains (`K^x_p`, `K^x_d` symmetric, not diagonal).
    pub gains: SE2Gains<S>,
    /// An input wrench.
    pub w: Wrench<S, 3>,
}

/// The SE(2) sample points.
pub struct Planar;

fn pose<S: Scalar>(next: &mut impl FnMut() -> S) -> SE2<S> {
    let a = next();
    let n = S::one() + a * a;
    let z = SO2::from_complex_unchecked((S::one() - a * a) / n, (a + a) / n);
    SE2::new(z, Vector2::new(next(), next()))
}

fn sym2<S: Scalar>(next: &mut impl FnMut() -> S) -> Matrix2<S> {
    let (a, b, c) = (next(), next(), next());
    Matrix2::new(a, b, b, c)
}

impl Space for Planar {
    type Point<S: Scalar> = PlanarPoint<S>;
    fn point<S: Scalar>(next: &mut impl FnMut() -> S) -> PlanarPoint<S> {
        let x = SE2Cotangent::new(pose(next), Momentum::from_fn(|_| next()));
        let d = Desired {
            q: pose(next),
            p: Momentum::from_fn(|_| next()),
            w: Momentum::from_fn(|_| next()),
        };
        PlanarPoint {
            x,
            d,
            inertia: inertia(next),
            gains: SE2Gains {
                k_rp: next(),
                k_rd: next(),
                k_xp: sym2(next),
                k_xd: sym2(next),
            },
            w: Momentum::from_fn(|_| next()),
        }
    }
}

impl<S: Scalar> PlanarPoint<S> {
    /// The state along the ideal dynamics under `w` and the desired sample along its own.
    pub fn lifted(&self, w: &Wrench<S, 3>) -> (SE2Cotangent<Dual<S>>, Desired<SE2<Dual<S>>, 3>) {
        lifted(&self.x, &self.d, w, &self.inertia)
    }

    /// The inertia and gains as dual constants.
    pub fn dual_parts(&self) -> (Inertia<Dual<S>, 3>, SE2Gains<Dual<S>>) {
        let c = |m: &Matrix2<S>| m.map(constant);
        (
            Inertia::from_parts_unchecked(
                self.inertia.matrix().map(constant),
                self.inertia.inverse().map(constant),
            ),
            SE2Gains {
                k_rp: constant(self.gains.k_rp),
                k_rd: constant(self.gains.k_rd),
                k_xp: c(&self.gains.k_xp),
                k_xd: c(&self.gains.k_xd),
            },
        )
    }
}

/// Coordinates of an SE(2) element: `(cos ψ, sin ψ, x₁, x₂)`.
pub fn se2_coords<S: Scalar>(q: &SE2<S>) -> Vec<S> {
    vec![
        q.rotation.re(),
        q.rotation.im(),
        q.translation[0],
        q.translation[1],
    ]
}
