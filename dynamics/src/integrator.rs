//! Structure-preserving integrators on the phase space `G × g*`: Runge–Kutta–Munthe-Kaas of
//! order 4 (RKMK4, Munthe-Kaas 1999) and, for error control, RKMK with the Dormand–Prince 5(4)
//! pair ([`rkmk45_step`]).
//!
//! For `Q̇ = Q U(t, Q, P)^∧`, `Ṗ = F(t, Q, P)`, write `Q(t) = Qₙ exp(Ω(t))`; then
//! `Ω̇ = J_r(Ω)⁻¹ U(t, Qₙ exp Ω, P)`, a differential equation on the vector space `g`, solved by
//! the classical RK4 together with `P`. Since every stage has `Ω = O(h)`, `J_r(Ω)⁻¹ u` is
//! truncated to `u + ½[Ω, u] + (1/12)[Ω, [Ω, u]]` without lowering the order. The configuration
//! stays on the group (round-off is removed after each step by renormalisation), and a motion
//! with constant body twist, `Q(t) = Q₀ exp(t U)`, is integrated exactly: all brackets vanish
//! when `Ω ∥ U`.

use kirchhoff_lie::{Cotangent, LieGroup, Momentum, Real, Scalar, Twist};

/// A vector field on the phase space: `(U, Ṗ)` at `(t, Q, P)` with `Q̇ = Q U^∧`.
pub trait PhaseFlow<G: LieGroup<N>, const N: usize, const M: usize> {
    /// `(U, Ṗ)` at time `t` and state `x`.
    fn rates(
        &self,
        t: G::Scalar,
        x: &Cotangent<G, N, M>,
    ) -> (Twist<G::Scalar, N>, Momentum<G::Scalar, N>);
}

/// Projects a configuration back onto its group after round-off drift.
pub trait Renormalize {
    /// The nearest element (to first order) of the group.
    fn renormalized(&self) -> Self;
}

impl<S: Scalar> Renormalize for kirchhoff_lie::SO3<S> {
    fn renormalized(&self) -> Self {
        self.renormalized()
    }
}
impl<S: Scalar> Renormalize for kirchhoff_lie::SE3<S> {
    fn renormalized(&self) -> Self {
        kirchhoff_lie::SE3::new(self.rotation.renormalized(), self.translation)
    }
}

/// `J_r(Ω)⁻¹ u = u + ½[Ω, u] + (1/12)[Ω, [Ω, u]] + O(|Ω|⁴ |u|)`.
#[inline]
pub fn dexp_inv<G: LieGroup<N>, const N: usize>(
    omega: &Twist<G::Scalar, N>,
    u: &Twist<G::Scalar, N>,
) -> Twist<G::Scalar, N> {
    let a = G::bracket(omega, u);
    let b = G::bracket(omega, &a);
    *u + a * <G::Scalar as Scalar>::half() + b * <G::Scalar as Scalar>::ratio(1, 12)
}

/// One RKMK4 step of size `h` from `(t, x)`.
pub fn rkmk4_step<G, F, const N: usize, const M: usize>(
    flow: &F,
    t: G::Scalar,
    x: &Cotangent<G, N, M>,
    h: G::Scalar,
) -> Cotangent<G, N, M>
where
    G: LieGroup<N> + Renormalize,
    G::Scalar: Real,
    F: PhaseFlow<G, N, M>,
{
    let half = h * <G::Scalar as Scalar>::half();
    let sixth = h / <G::Scalar as Scalar>::from_i32(6);
    let two = <G::Scalar as Scalar>::two();
    let stage = |omega: &Twist<G::Scalar, N>, p: Momentum<G::Scalar, N>, ts: G::Scalar| {
        let xs = Cotangent::new(x.q.compose(&G::exp(omega)), p);
        let (u, pdot) = flow.rates(ts, &xs);
        (dexp_inv::<G, N>(omega, &u), pdot)
    };
    let (k1, l1) = flow.rates(t, x);
    let (k2, l2) = stage(&(k1 * half), x.p + l1 * half, t + half);
    let (k3, l3) = stage(&(k2 * half), x.p + l2 * half, t + half);
    let (k4, l4) = stage(&(k3 * h), x.p + l3 * h, t + h);
    let omega = (k1 + k2 * two + k3 * two + k4) * sixth;
    let p = x.p + (l1 + l2 * two + l3 * two + l4) * sixth;
    Cotangent::new(x.q.compose(&G::exp(&omega)).renormalized(), p)
}

/// The Dormand–Prince 5(4) tableau (Dormand & Prince 1980): `A` (lower triangular, row `i` has
/// `i` entries), the nodes `c`, the fifth-order weights `b` (equal to the last row of `A`), and
/// `e = b - b̂`, the difference to the embedded fourth-order weights.
const DP_A: [&[(i32, i32)]; 7] = [
    &[],
    &[(1, 5)],
    &[(3, 40), (9, 40)],
    &[(44, 45), (-56, 15), (32, 9)],
    &[(19372, 6561), (-25360, 2187), (64448, 6561), (-212, 729)],
    &[
        (9017, 3168),
        (-355, 33),
        (46732, 5247),
        (49, 176),
        (-5103, 18656),
    ],
    &[
        (35, 384),
        (0, 1),
        (500, 1113),
        (125, 192),
        (-2187, 6784),
        (11, 84),
    ],
];
const DP_C: [(i32, i32); 7] = [(0, 1), (1, 5), (3, 10), (4, 5), (8, 9), (1, 1), (1, 1)];
const DP_E: [(i32, i32); 7] = [
    (71, 57600),
    (0, 1),
    (-71, 16695),
    (71, 1920),
    (-17253, 339200),
    (22, 525),
    (-1, 40),
];

/// One step of RKMK with the Dormand–Prince 5(4) pair: the fifth-order solution and the
/// estimate of its local error, `(ΔΩ, ΔP)` (fifth minus embedded fourth order, `O(h⁵)`), in the
/// coordinates `Q_{n+1} = Qₙ exp(Ω)`. The truncated `dexp⁻¹` of [`dexp_inv`] keeps order 5 (the
/// next Bernoulli term, of `Ω³`, vanishes). Seven evaluations of the vector field.
#[allow(clippy::type_complexity)]
pub fn rkmk45_step<G, F, const N: usize, const M: usize>(
    flow: &F,
    t: G::Scalar,
    x: &Cotangent<G, N, M>,
    h: G::Scalar,
) -> (
    Cotangent<G, N, M>,
    (Twist<G::Scalar, N>, Momentum<G::Scalar, N>),
)
where
    G: LieGroup<N> + Renormalize,
    G::Scalar: Real,
    F: PhaseFlow<G, N, M>,
{
    let r = |(n, d): (i32, i32)| <G::Scalar as Scalar>::ratio(n, d);
    let mut k = [Twist::<G::Scalar, N>::zero(); 7];
    let mut l = [Momentum::<G::Scalar, N>::zero(); 7];
    for i in 0..7 {
        let mut omega = Twist::zero();
        let mut p = x.p;
        for (j, a) in DP_A[i].iter().enumerate() {
            let a = r(*a) * h;
            omega += k[j] * a;
            p += l[j] * a;
        }
        let xs = Cotangent::new(x.q.compose(&G::exp(&omega)), p);
        let (u, pdot) = flow.rates(t + r(DP_C[i]) * h, &xs);
        k[i] = dexp_inv::<G, N>(&omega, &u);
        l[i] = pdot;
    }
    let mut omega = Twist::zero();
    let mut p = x.p;
    let (mut de, mut dp) = (Twist::zero(), Momentum::zero());
    for i in 0..7 {
        if let Some(b) = DP_A[6].get(i) {
            let b = r(*b) * h;
            omega += k[i] * b;
            p += l[i] * b;
        }
        let e = r(DP_E[i]) * h;
        de += k[i] * e;
        dp += l[i] * e;
    }
    (
        Cotangent::new(x.q.compose(&G::exp(&omega)).renormalized(), p),
        (de, dp),
    )
}
