//! Confidence intervals for the fractions a sweep reports, and attitude errors sampled by the
//! Haar measure.
//!
//! A converged fraction `k/n` estimates a probability `p` over the sampled distribution. The
//! Clopper–Pearson interval inverts the binomial test exactly: its lower end is the `p` at which
//! `P(X ≥ k) = α/2`, its upper end the `p` at which `P(X ≤ k) = α/2`, that is, quantiles of
//! beta distributions,
//!
//! ```text
//! lower = B⁻¹(α/2; k, n - k + 1),    upper = B⁻¹(1 - α/2; k + 1, n - k),
//! ```
//!
//! with `lower = 0` for `k = 0` and `upper = 1` for `k = n`. It never covers less than its
//! nominal level, at any `n` (for `k = n = 10 000`, `[0.99963, 1]`: "every sample converged"
//! bounds the failure probability by 3.7e-4, not by 0).
//!
//! ```
//! use kirchhoff_sim::stats::clopper_pearson;
//! let (lo, hi) = clopper_pearson(10, 10, 0.95);
//! assert!((lo - 0.6915028921812392).abs() < 1e-12 && hi == 1.0);
//! ```

/// `ln Γ(x)` for `x > 0`.
fn ln_gamma(x: f64) -> f64 {
    libm::lgamma(x)
}

/// The continued fraction of the incomplete beta function (modified Lentz).
fn beta_fraction(a: f64, b: f64, x: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let (qab, qap, qam) = (a + b, a + 1.0, a - 1.0);
    let mut c = 1.0;
    let mut d = 1.0 - qab * x / qap;
    if d.abs() < TINY {
        d = TINY;
    }
    d = 1.0 / d;
    let mut h = d;
    for m in 1..100_000 {
        let m = m as f64;
        let m2 = 2.0 * m;
        for aa in [
            m * (b - m) * x / ((qam + m2) * (a + m2)),
            -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2)),
        ] {
            d = 1.0 + aa * d;
            if d.abs() < TINY {
                d = TINY;
            }
            c = 1.0 + aa / c;
            if c.abs() < TINY {
                c = TINY;
            }
            d = 1.0 / d;
            h *= d * c;
        }
        if (d * c - 1.0).abs() < 1e-16 {
            break;
        }
    }
    h
}

/// The regularised incomplete beta function `I_x(a, b)`, `a, b > 0`, `x ∈ [0, 1]`. Its
/// prefactor `Γ(a+b)/(Γ(a)Γ(b)) xᵃ(1-x)ᵇ` is taken through `ln Γ`, whose values of order
/// `n ln n` limit the relative accuracy to about `n ln n · ε` (1e-10 at `a = b = 10⁵`; the
/// intervals are printed to four digits).
pub fn incomplete_beta(a: f64, b: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let front = (ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (-x).ln_1p()).exp();
    // the fraction converges fast on this side of the mean; the other by symmetry
    if x < (a + 1.0) / (a + b + 2.0) {
        front * beta_fraction(a, b, x) / a
    } else {
        1.0 - front * beta_fraction(b, a, 1.0 - x) / b
    }
}

/// `x` with `I_x(a, b) = p`, by bisection to the last bit (`I` is increasing in `x`).
fn beta_quantile(p: f64, a: f64, b: f64) -> f64 {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if incomplete_beta(a, b, mid) < p {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The Clopper–Pearson interval of a binomial fraction `k/n` at `confidence` (0.95 for 95 %);
/// `(0, 1)` when `n = 0`.
pub fn clopper_pearson(k: usize, n: usize, confidence: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let k = k.min(n);
    let alpha = 1.0 - confidence;
    let (kf, nf) = (k as f64, n as f64);
    let lower = if k == 0 {
        0.0
    } else {
        beta_quantile(alpha / 2.0, kf, nf - kf + 1.0)
    };
    let upper = if k == n {
        1.0
    } else {
        beta_quantile(1.0 - alpha / 2.0, kf + 1.0, nf - kf)
    };
    (lower, upper)
}

/// A fraction with its 95 % interval, for summaries: `0.9990 [0.9984, 0.9994]`.
pub fn fraction_with_interval(k: usize, n: usize) -> String {
    let (lo, hi) = clopper_pearson(k, n, 0.95);
    let f = if n == 0 {
        f64::NAN
    } else {
        k as f64 / n as f64
    };
    format!("{f:.4} [{lo:.4}, {hi:.4}]")
}

/// The rotation angle of a Haar-uniform rotation, conditioned on at most `max_angle`, from a
/// uniform `u ∈ [0, 1)`: the angle's density on `[0, π]` is `(1 - cos θ)/π`, its distribution
/// `F(θ) = (θ - sin θ)/π`, inverted by bisection (`F` is increasing).
pub fn haar_angle(u: f64, max_angle: f64) -> f64 {
    let top = max_angle.clamp(0.0, core::f64::consts::PI);
    if u <= 0.0 {
        return 0.0;
    }
    if u >= 1.0 {
        return top;
    }
    let f = angle_distribution;
    let target = u * f(top);
    let (mut lo, mut hi) = (0.0f64, top);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// `θ - sin θ`, by its series below 0.5 (where the difference cancels), to full precision.
fn angle_distribution(t: f64) -> f64 {
    if t < 0.5 {
        // Σ (-1)^(k+1) t^(2k+1)/(2k+1)!, k ≥ 1, through t^17 (the next term is below 1e-19 of
        // the sum)
        let t2 = t * t;
        let mut term = t * t2 / 6.0;
        let mut sum = term;
        for k in 2..=8 {
            let n = (2 * k) as f64;
            term *= -t2 / (n * (n + 1.0));
            sum += term;
        }
        sum
    } else {
        t - libm::sin(t)
    }
}
