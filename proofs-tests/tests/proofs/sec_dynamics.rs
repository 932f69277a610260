//! Section `sec:dynamics_sub`: the Kirchhoff equations (`eq:se3_dynamics`) conserve the energy
//! and Kirchhoff's integrals exactly with zero input.

use super::common::prove;
use kirchhoff_dynamics::model::LiePoisson;
use kirchhoff_lie::{Momentum, SE3, Scalar};
use kirchhoff_proofs::exact::{Identity, Point, du};

/// With `W = 0`: `d/dt h(P) = 0`, `d/dt |p|² = 0`, `d/dt π·p = 0`, and the component form of
/// `eq:se3_dynamics` (`π̇ = -ω × π - v × p + τ`, `ṗ = -ω × p + f`) equals `ad*_U P + W`.
struct Conservation;
impl Identity for Conservation {
    fn residual<S: Scalar>(p: &Point<S>) -> Vec<S> {
        let (xl, _) = p.lifted(&Momentum::zero());
        let (inertia, _) = p.dual_parts();
        let (pi, pp) = xl.p.split();
        let mut r = vec![inertia.energy(&xl.p).du, pp.dot(&pp).du, pi.dot(&pp).du];
        let plant = LiePoisson::<SE3<S>, 6>::new(p.inertia);
        let (u, pdot) = plant.lie_poisson(&p.x.p, &p.w);
        let (w, v) = u.split();
        let (pi, pp) = p.x.p.split();
        let (tau, f) = p.w.split();
        let (a, b) = pdot.split();
        r.extend((a - (-w.cross(&pi) - v.cross(&pp) + tau)).iter().copied());
        r.extend((b - (-w.cross(&pp) + f)).iter().copied());
        let _ = du::<S>(&[]);
        r
    }
}

#[test]
fn eq_se3_dynamics_conservation() {
    prove::<Conservation>("eq:se3_dynamics: energy and Kirchhoff's integrals", 31);
}
