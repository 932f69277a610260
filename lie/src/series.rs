//! Coefficient functions of exp, log and the Jacobians, stable at every angle.
//!
//! Each takes `θ²` (not `θ`), so that near zero no square root is taken and dual numbers keep a
//! finite derivative at the identity. Below a switch point a Taylor series in `θ²` is used, above
//! it the closed form. Two kinds of switch point:
//!
//! * functions whose closed form is accurate for every `θ > 0` (`sin θ / θ`) switch at
//!   [`Real::EPS_ROOT`]`[n]` for a series truncated after order `n`, where the first neglected
//!   term is below machine epsilon;
//! * functions whose closed form cancels (`(θ - sin θ)/θ³` loses `log₁₀(6/θ²)` digits) switch at
//!   [`CANCELLATION_SWITCH`] `= 1`, with enough terms that the series is exact to `f64` round-off
//!   up to there; just above it the closed forms keep a relative error below 4e-14 (tested).
//!
//! `(1 - cos θ)/θ²` is never computed by subtraction: it is `½ (sin(θ/2)/(θ/2))²`.

use crate::scalar::Real;

/// Angle below which the cancelling coefficient functions use their series.
pub const CANCELLATION_SWITCH: f64 = 1.0;

const fn inv_factorial(n: u32) -> f64 {
    let mut f = 1.0;
    let mut i = 2;
    while i <= n {
        f *= i as f64;
        i += 1;
    }
    1.0 / f
}

/// `(θ - sin θ)/θ³ = Σₖ (-1)ᵏ θ²ᵏ/(2k+3)!`, ten terms.
const C_SERIES: [f64; 10] = first_ten(alternating(3, false));

/// `(cos θ - 1 + θ²/2)/θ⁴ = Σₖ (-1)ᵏ θ²ᵏ/(2k+4)!`, ten terms.
const D_SERIES: [f64; 10] = first_ten(alternating(4, false));

/// `(2θ - 3 sin θ + θ cos θ)/(2θ⁵) = Σⱼ (-1)ʲ (j+1) θ²ʲ/(2j+5)!`, ten terms.
const F_SERIES: [f64; 10] = first_ten(alternating(5, true));

/// The first ten terms of a series (those the coefficient functions sum below
/// [`CANCELLATION_SWITCH`]).
const fn first_ten(c: [f64; 17]) -> [f64; 10] {
    let mut d = [0.0; 10];
    let mut k = 0;
    while k < 10 {
        d[k] = c[k];
        k += 1;
    }
    d
}

/// `(1 - (θ/2) cot(θ/2))/θ² = Σₙ |B₂ₙ| θ²⁽ⁿ⁻¹⁾/(2n)!` (`n ≥ 1`, Bernoulli numbers `B₂ₙ`);
/// radius of convergence `2π`, terms shrink by about `(θ/2π)²`.
const E_SERIES: [f64; 13] = {
    // |B_2n| for n = 1..=13 as (numerator, denominator).
    const B: [(f64, f64); 13] = [
        (1.0, 6.0),
        (1.0, 30.0),
        (1.0, 42.0),
        (1.0, 30.0),
        (5.0, 66.0),
        (691.0, 2730.0),
        (7.0, 6.0),
        (3617.0, 510.0),
        (43867.0, 798.0),
        (174611.0, 330.0),
        (854513.0, 138.0),
        (236364091.0, 2730.0),
        (8553103.0, 6.0),
    ];
    let mut c = [0.0; 13];
    let mut n = 0;
    while n < 13 {
        c[n] = B[n].0 / B[n].1 * inv_factorial(2 * (n as u32 + 1));
        n += 1;
    }
    c
};

/// The series of [`inv_jacobian_coeff`] taken further, for its derivatives: `|B₂ₙ|/(2n)!` for
/// `n = 1..=40`, the first 13 from [`E_SERIES`] and the rest as `2 ζ(2n)/(2π)²ⁿ` (Euler's
/// formula; `ζ(2n)` from its first ten terms, exact to round-off from `n = 14`).
const E_LONG: [f64; 40] = {
    let mut c = [0.0; 40];
    let mut n = 0;
    while n < 40 {
        c[n] = if n < 13 {
            E_SERIES[n]
        } else {
            let m = 2 * (n + 1);
            let mut zeta = 0.0;
            let mut k = 1;
            while k <= 10 {
                let mut p = 1.0;
                let mut i = 0;
                while i < m {
                    p /= k as f64;
                    i += 1;
                }
                zeta += p;
                k += 1;
            }
            let mut tau = 1.0;
            let mut i = 0;
            while i < m {
                tau *= core::f64::consts::TAU;
                i += 1;
            }
            2.0 * zeta / tau
        };
        n += 1;
    }
    c
};

/// The first and second derivatives in `θ²` of [`inv_jacobian_coeff`] switch at `θ = π`: their
/// closed forms cancel below it (the second loses four digits at `θ = 1`, two at `θ = 2`, and
/// keeps a relative error below 1e-15 from `π`; tested). Their series, 38 terms with ratio
/// `(θ/2π)²`, leave a first neglected term below `1e-20` of the value there.
pub const INV_DERIVATIVE_SWITCH: f64 = core::f64::consts::PI;

/// `c'ⱼ = (j + 1) eⱼ₊₁` and `c''ⱼ = (j + 1)(j + 2) eⱼ₊₂` of the series `Σ eₙ θ²ⁿ` of
/// [`inv_jacobian_coeff`] ([`E_LONG`]), 38 terms each.
const E_DERIVATIVE: [[f64; 38]; 2] = {
    let mut d = [[0.0; 38]; 2];
    let mut j = 0;
    while j < 38 {
        let k = j as f64;
        d[0][j] = (k + 1.0) * E_LONG[j + 1];
        d[1][j] = (k + 1.0) * (k + 2.0) * E_LONG[j + 2];
        j += 1;
    }
    d
};

/// The derivatives in `θ²` of the cancelling coefficient functions (for the derivative of the
/// left Jacobian, [`crate::JacobianDerivative`]) switch at this angle: their closed forms cancel
/// more than the functions' own (`d/dθ² (2θ - 3 sin θ + θ cos θ)/(2θ⁵)` loses four digits at
/// `θ = 1`, two at `θ = 2`), so their series, with 16 terms, run up to `θ = 2`, where the first
/// neglected term is below `1e-21` of the value.
pub const DERIVATIVE_SWITCH: f64 = 2.0;

/// `Σₖ (-1)ᵏ mₖ θ²ᵏ/(2k + n)!` for `k < 17`, `mₖ = k + 1` if `weighted`, else 1: the series of
/// `sin θ/θ` (`n = 1`), `(1 - cos θ)/θ²` (2), `(θ - sin θ)/θ³` (3), `(cos θ - 1 + θ²/2)/θ⁴`
/// (4) and, weighted, `(2θ - 3 sin θ + θ cos θ)/(2θ⁵)` (5).
const fn alternating(n: u32, weighted: bool) -> [f64; 17] {
    let mut c = [0.0; 17];
    let mut k = 0;
    while k < 17 {
        let s = if k % 2 == 0 { 1.0 } else { -1.0 };
        let m = if weighted { k as f64 + 1.0 } else { 1.0 };
        c[k] = s * m * inv_factorial(2 * k as u32 + n);
        k += 1;
    }
    c
}

/// The series of the derivative in `θ²`: `c'ⱼ = (j + 1) cⱼ₊₁`.
const fn derivative(c: [f64; 17]) -> [f64; 16] {
    let mut d = [0.0; 16];
    let mut j = 0;
    while j < 16 {
        d[j] = (j as f64 + 1.0) * c[j + 1];
        j += 1;
    }
    d
}

const SINC_DERIVATIVE: [f64; 16] = derivative(alternating(1, false));
const VERSINE_DERIVATIVE: [f64; 16] = derivative(alternating(2, false));
const D_DERIVATIVE: [f64; 16] = derivative(alternating(4, false));
const F_DERIVATIVE: [f64; 16] = derivative(alternating(5, true));

/// `Σ cᵢ xⁱ` by Horner's rule.
#[inline]
fn horner<S: Real>(x: S, c: &[f64]) -> S {
    c.iter()
        .rev()
        .fold(S::zero(), |acc, &ci| acc * x + S::from_f64(ci))
}

#[inline]
fn below<S: Real>(theta_sq: S, switch: f64) -> bool {
    theta_sq < S::from_f64(switch * switch)
}

/// `sin θ / θ`; series `1 - θ²/6 + θ⁴/120` below `EPS_ROOT[5]`.
#[inline]
pub fn sinc<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, S::EPS_ROOT[5]) {
            S::one() - theta_sq * (S::one() - theta_sq / S::from_i32(20)) / S::from_i32(6)
        } else {
            let t = theta_sq.sqrt();
            t.sin() / t
        }]
    });
    v
}

/// `cos θ` from `θ²`: the series `1 - θ²/2 + θ⁴/24 - θ⁶/720` below `EPS_ROOT[7]` (where it
/// is exact to rounding), `cos √θ²` above; smooth in `θ²` at 0, where `√θ²` is not.
#[inline]
pub fn cos_of_sq<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, S::EPS_ROOT[7]) {
            let x = theta_sq;
            S::one()
                - x / S::two() * (S::one() - x / S::from_i32(12) * (S::one() - x / S::from_i32(30)))
        } else {
            theta_sq.sqrt().cos()
        }]
    });
    v
}

/// `(1 - cos θ)/θ² = ½ (sin(θ/2)/(θ/2))²`, without cancellation.
#[inline]
pub fn one_minus_cos_by_sq<S: Real>(theta_sq: S) -> S {
    let s = sinc(theta_sq / S::from_i32(4));
    S::half() * s * s
}

/// `(θ - sin θ)/θ³` (the `ω^×²` coefficient of the SO(3) left Jacobian).
#[inline]
pub fn theta_minus_sin_by_cube<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, CANCELLATION_SWITCH) {
            horner(theta_sq, &C_SERIES)
        } else {
            let t = theta_sq.sqrt();
            (t - t.sin()) / (theta_sq * t)
        }]
    });
    v
}

/// `(cos θ - 1 + θ²/2)/θ⁴` (a coefficient of the SE(3) Jacobian's coupling block).
#[inline]
pub fn cos_taylor2_by_quartic<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, CANCELLATION_SWITCH) {
            horner(theta_sq, &D_SERIES)
        } else {
            let h = (theta_sq.sqrt() * S::half()).sin();
            (S::half() * theta_sq - S::two() * h * h) / (theta_sq * theta_sq)
        }]
    });
    v
}

/// `(2θ - 3 sin θ + θ cos θ)/(2θ⁵)` (a coefficient of the SE(3) Jacobian's coupling block).
#[inline]
pub fn sin_taylor_by_quintic<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, CANCELLATION_SWITCH) {
            horner(theta_sq, &F_SERIES)
        } else {
            let t = theta_sq.sqrt();
            (S::two() * t - S::from_i32(3) * t.sin() + t * t.cos())
                / (S::two() * theta_sq * theta_sq * t)
        }]
    });
    v
}

/// `(1 - (θ/2) cot(θ/2))/θ²` (the `ω^×²` coefficient of the inverse left Jacobian); finite for
/// `θ < 2π`.
#[inline]
pub fn inv_jacobian_coeff<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, CANCELLATION_SWITCH) {
            horner(theta_sq, &E_SERIES)
        } else {
            let t = theta_sq.sqrt();
            let h = t * S::half();
            (S::one() - h * h.cos() / h.sin()) / theta_sq
        }]
    });
    v
}

/// `d/dθ² c(θ²)` of [`inv_jacobian_coeff`] `c`: with `h = θ/2`,
/// `(1/sin²h + cot h/h - 2/h²)/(8θ²)`; series below [`INV_DERIVATIVE_SWITCH`].
#[inline]
pub fn inv_jacobian_coeff_derivative<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, INV_DERIVATIVE_SWITCH) {
            horner(theta_sq, &E_DERIVATIVE[0])
        } else {
            let h = theta_sq.sqrt() * S::half();
            let (sin, cos) = (h.sin(), h.cos());
            (S::one() / (sin * sin) + cos / (sin * h) - S::two() / (h * h))
                / (S::from_i32(8) * theta_sq)
        }]
    });
    v
}

/// `d²/d(θ²)² c(θ²)` of [`inv_jacobian_coeff`] `c`: with `h = θ/2` and
/// `N(h) = 1/sin²h + cot h/h - 2/h²` (so that `c' = N/(8θ²)`),
/// `(N'(h)/(8h) - N(h)/(4h²))/(32h²)`,
/// `N'(h) = -2 cos h/sin³h - 1/(h sin²h) - cot h/h² + 4/h³`; series below
/// [`INV_DERIVATIVE_SWITCH`].
#[inline]
pub fn inv_jacobian_coeff_second_derivative<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, INV_DERIVATIVE_SWITCH) {
            horner(theta_sq, &E_DERIVATIVE[1])
        } else {
            let h = theta_sq.sqrt() * S::half();
            let (sin, cos) = (h.sin(), h.cos());
            let (s2, h2) = (sin * sin, h * h);
            let n = S::one() / s2 + cos / (sin * h) - S::two() / h2;
            let dn = -(S::two() * cos) / (s2 * sin) - S::one() / (h * s2) - cos / (sin * h2)
                + S::from_i32(4) / (h2 * h);
            (dn / (S::from_i32(8) * h) - n / (S::from_i32(4) * h2)) / (S::from_i32(32) * h2)
        }]
    });
    v
}

/// `2 atan(n / w) / n` for `w ≥ 0` (the SO(3) log from a quaternion `(w, v)`, `n = |v|`); series in
/// `n²/w²` below `EPS_ROOT[3]`. At `w = 0` (angle exactly π) this is `π / n`.
#[inline]
pub fn two_atan_by<S: Real>(n_sq: S, w: S) -> S {
    let [v] = S::branch(|| {
        [
            if n_sq < S::from_f64(S::EPS_ROOT[3] * S::EPS_ROOT[3]) * w * w {
                let r = n_sq / (w * w);
                S::two() / w * (S::one() - r / S::from_i32(3))
            } else {
                let n = n_sq.sqrt();
                S::two() * n.atan2(w) / n
            },
        ]
    });
    v
}

/// `θ²` from which exp switches to its large-angle form ([`large_angle`]): `θ = 1e100`. Below it
/// the `θ²`-coefficient forms are exact to round-off (`θ³`, the largest power they form, stays
/// below `1e300`); above it they overflow, `θ²` itself from `θ ≈ 1.3e154`.
pub const LARGE_ANGLE_SQ: f64 = 1e200;

/// Whether `θ²` is at or above [`LARGE_ANGLE_SQ`] (or not a number: an overflowed `θ²`).
#[inline]
pub fn is_large<S: Real>(theta_sq: S) -> bool {
    !matches!(
        theta_sq.partial_cmp(&S::from_f64(LARGE_ANGLE_SQ)),
        Some(core::cmp::Ordering::Less)
    )
}

/// A rotation vector of any finite length as its angle and unit axis, `ω = θ u`, without
/// overflow: `ω` is divided by its largest component before its norm is taken.
#[inline]
pub fn large_angle<S: Real>(w: &nalgebra::Vector3<S>) -> (S, nalgebra::Vector3<S>) {
    let [theta, a, b, c] = S::branch(|| {
        let m = w
            .iter()
            .fold(S::zero(), |m, x| if x.abs() > m { x.abs() } else { m });
        let scaled = w / m;
        let n = scaled.dot(&scaled).sqrt();
        // beyond the scalar's range (`|ω|` up to `√3` times its largest finite value) the angle
        // is not representable, and its remainder modulo 2π was lost long before (an ulp there
        // is about 1e292): the axis is kept exactly and the angle saturates at the largest
        // component
        let theta = m * n;
        let axis = scaled / n;
        [
            if theta.is_finite() { theta } else { m },
            axis[0],
            axis[1],
            axis[2],
        ]
    });
    (theta, nalgebra::Vector3::new(a, b, c))
}

/// `(sin θ, 1 - cos θ)` for the large-angle forms: `1 - cos θ = 2 sin²(θ/2)`, no cancellation.
#[inline]
pub fn sin_versine<S: Real>(theta: S) -> (S, S) {
    let h = (theta * S::half()).sin();
    (theta.sin(), S::two() * h * h)
}

/// `d/dθ² (sin θ/θ) = (θ cos θ - sin θ)/(2θ³)`.
#[inline]
pub fn sinc_derivative<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, DERIVATIVE_SWITCH) {
            horner(theta_sq, &SINC_DERIVATIVE)
        } else {
            let t = theta_sq.sqrt();
            (t * t.cos() - t.sin()) / (S::two() * theta_sq * t)
        }]
    });
    v
}

/// `d/dθ² ((1 - cos θ)/θ²) = (θ sin θ - 2(1 - cos θ))/(2θ⁴)`.
#[inline]
pub fn one_minus_cos_by_sq_derivative<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, DERIVATIVE_SWITCH) {
            horner(theta_sq, &VERSINE_DERIVATIVE)
        } else {
            let t = theta_sq.sqrt();
            let h = (t * S::half()).sin();
            (t * t.sin() - S::from_i32(4) * h * h) / (S::two() * theta_sq * theta_sq)
        }]
    });
    v
}

/// `d/dθ² ((θ - sin θ)/θ³) = -(2θ - 3 sin θ + θ cos θ)/(2θ⁵)`, minus
/// [`sin_taylor_by_quintic`] (the two series agree term by term).
#[inline]
pub fn theta_minus_sin_by_cube_derivative<S: Real>(theta_sq: S) -> S {
    -sin_taylor_by_quintic(theta_sq)
}

/// `d/dθ² ((cos θ - 1 + θ²/2)/θ⁴) = (θ(θ - sin θ) - 4(cos θ - 1 + θ²/2))/(2θ⁶)`.
#[inline]
pub fn cos_taylor2_by_quartic_derivative<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, DERIVATIVE_SWITCH) {
            horner(theta_sq, &D_DERIVATIVE)
        } else {
            let t = theta_sq.sqrt();
            let h = (t * S::half()).sin();
            let taylor2 = S::half() * theta_sq - S::two() * h * h;
            (t * (t - t.sin()) - S::from_i32(4) * taylor2)
                / (S::two() * theta_sq * theta_sq * theta_sq)
        }]
    });
    v
}

/// `d/dθ² ((2θ - 3 sin θ + θ cos θ)/(2θ⁵)) = (15 sin θ - 8θ - 7θ cos θ - θ² sin θ)/(4θ⁷)`.
#[inline]
pub fn sin_taylor_by_quintic_derivative<S: Real>(theta_sq: S) -> S {
    let [v] = S::branch(|| {
        [if below(theta_sq, DERIVATIVE_SWITCH) {
            horner(theta_sq, &F_DERIVATIVE)
        } else {
            let t = theta_sq.sqrt();
            let (sin, cos) = (t.sin(), t.cos());
            (S::from_i32(15) * sin - S::from_i32(8) * t - S::from_i32(7) * t * cos - theta_sq * sin)
                / (S::from_i32(4) * theta_sq * theta_sq * theta_sq * t)
        }]
    });
    v
}
