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
pub trait PhaseFlow<G: LieGroup<N>, const N: usize> {
    /// `(U, Ṗ)` at time `t` and state `x`.
    fn rates(
        &self,
        t: G::Scalar,
        x: &Cotangent<G, N>,
    ) -> (Twist<G::Scalar, N>, Momentum<G::Scalar, N>);
}

/// Projects a configuration back onto its group after round-off drift (defined in
/// `kirchhoff-lie`, so that a group's own crate implements it).
pub use kirchhoff_lie::Renormalize;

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

/// One RKMK stage: `(J_r(Ω)⁻¹ U, Ṗ)` at `(t, Qₙ exp(Ω), P)`, the rates in the chart at `Qₙ`.
#[inline]
fn stage<G, F, const N: usize>(
    flow: &F,
    t: G::Scalar,
    x: &Cotangent<G, N>,
    omega: &Twist<G::Scalar, N>,
    p: Momentum<G::Scalar, N>,
) -> (Twist<G::Scalar, N>, Momentum<G::Scalar, N>)
where
    G: LieGroup<N>,
    G::Scalar: Real,
    F: PhaseFlow<G, N>,
{
    let (u, pdot) = flow.rates(t, &Cotangent::new(x.q.compose(&G::exp(omega)), p));
    (dexp_inv::<G, N>(omega, &u), pdot)
}

/// One RKMK4 step of size `h` from `(t, x)`.
pub fn rkmk4_step<G, F, const N: usize>(
    flow: &F,
    t: G::Scalar,
    x: &Cotangent<G, N>,
    h: G::Scalar,
) -> Cotangent<G, N>
where
    G: LieGroup<N> + Renormalize,
    G::Scalar: Real,
    F: PhaseFlow<G, N>,
{
    let half = h * <G::Scalar as Scalar>::half();
    let sixth = h / <G::Scalar as Scalar>::from_i32(6);
    let two = <G::Scalar as Scalar>::two();
    let stage = |omega: &Twist<G::Scalar, N>, p: Momentum<G::Scalar, N>, ts: G::Scalar| {
        stage(flow, ts, x, omega, p)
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

/// Shampine's dense-output weights for the Dormand–Prince pair (Hairer, Nørsett & Wanner,
/// *Solving ODEs I*, `dopri5`).
const DP_D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// One RKMK 5(4) step (see [`rkmk45_step`]): the fifth-order solution, its error estimate and
/// a continuous extension of order 4 over the step.
#[derive(Clone, Copy, Debug)]
pub struct DenseStep<G: LieGroup<N>, const N: usize> {
    /// The state at the end of the step.
    pub next: Cotangent<G, N>,
    /// The local error estimate `(ΔΩ, ΔP)`: fifth minus embedded fourth order, `O(h⁵)`.
    pub error: (Twist<G::Scalar, N>, Momentum<G::Scalar, N>),
    start: Cotangent<G, N>,
    omega: [Twist<G::Scalar, N>; 4],
    p: [Momentum<G::Scalar, N>; 4],
}

impl<G: LieGroup<N> + Renormalize, const N: usize> DenseStep<G, N>
where
    G::Scalar: Real,
{
    /// The state at the fraction `θ ∈ [0, 1]` of the step: `Qₙ exp(Ω(θ))`, `P(θ)`, with
    /// `y(θ) = yₙ + θ(r₂ + (1-θ)(r₃ + θ(r₄ + (1-θ) r₅)))` for `y = (Ω, P)` (Shampine's
    /// interpolant, order 4, matching `y` and `ẏ` at both ends).
    pub fn at(&self, theta: G::Scalar) -> Cotangent<G, N> {
        let one = <G::Scalar as Scalar>::from_i32(1);
        let rest = one - theta;
        let w = &self.omega;
        let omega = (w[0] + (w[1] + (w[2] + w[3] * rest) * theta) * rest) * theta;
        let p = &self.p;
        let dp = (p[0] + (p[1] + (p[2] + p[3] * rest) * theta) * rest) * theta;
        Cotangent::new(
            self.start.q.compose(&G::exp(&omega)).renormalized(),
            self.start.p + dp,
        )
    }
}

/// One step of RKMK with the Dormand–Prince 5(4) pair: the fifth-order solution, the estimate
/// of its local error in the coordinates `Q_{n+1} = Qₙ exp(Ω)`, and a continuous extension
/// ([`DenseStep`]). The truncated `dexp⁻¹` of [`dexp_inv`] keeps order 5 (the next Bernoulli
/// term, of `Ω³`, vanishes). Seven evaluations of the vector field.
pub fn rkmk45_step<G, F, const N: usize>(
    flow: &F,
    t: G::Scalar,
    x: &Cotangent<G, N>,
    h: G::Scalar,
) -> DenseStep<G, N>
where
    G: LieGroup<N> + Renormalize,
    G::Scalar: Real,
    F: PhaseFlow<G, N>,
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
        (k[i], l[i]) = stage(flow, t + r(DP_C[i]) * h, x, &omega, p);
    }
    let mut omega = Twist::zero();
    let mut dp = Momentum::zero();
    let (mut e_omega, mut e_p) = (Twist::zero(), Momentum::zero());
    let (mut d_omega, mut d_p) = (Twist::zero(), Momentum::zero());
    for i in 0..7 {
        if let Some(b) = DP_A[6].get(i) {
            let b = r(*b) * h;
            omega += k[i] * b;
            dp += l[i] * b;
        }
        let e = r(DP_E[i]) * h;
        e_omega += k[i] * e;
        e_p += l[i] * e;
        let d = <G::Scalar as Scalar>::from_f64(DP_D[i]) * h;
        d_omega += k[i] * d;
        d_p += l[i] * d;
    }
    // Ω(0) = 0, Ω(1) = Ω, Ω'(0) = h k₁, Ω'(1) = h k₇ (k₇ is at the new state); the same for P
    let r3w = k[0] * h - omega;
    let r3p = l[0] * h - dp;
    DenseStep {
        next: Cotangent::new(x.q.compose(&G::exp(&omega)).renormalized(), x.p + dp),
        error: (e_omega, e_p),
        start: *x,
        omega: [omega, r3w, omega - k[6] * h - r3w, d_omega],
        p: [dp, r3p, dp - l[6] * h - r3p, d_p],
    }
}
