//! Helpers: run an exact check and report it.

use kirchhoff_proofs::exact::{Identity, check};

/// Proves an identity exactly at random points (panics with the verdict otherwise).
pub fn prove<I: Identity>(name: &str, seed: u64) {
    let v = check::<I>(seed);
    println!(
        "{name}: zero at {}/{} exact points; degree ≤ {}; P(false identity passes) ≤ 10^{:.0}",
        v.zero_at,
        v.points,
        v.degree,
        v.log10_false_positive()
    );
    assert_eq!(
        v.zero_at,
        v.points,
        "{name} fails exactly at {} of {} points",
        v.points - v.zero_at,
        v.points
    );
    assert!(
        v.log10_false_positive() < -20.0,
        "{name}: the degree bound {} is too large for a proof",
        v.degree
    );
}

/// Refutes a (printed) identity: an exact counterexample at the first point, and at most all.
pub fn refute<I: Identity>(name: &str, seed: u64) {
    let v = check::<I>(seed);
    println!(
        "{name} (as printed): nonzero at {}/{} exact points",
        v.points - v.zero_at,
        v.points
    );
    assert!(
        v.zero_at < v.points,
        "{name} as printed holds at every point: not an erratum"
    );
}
