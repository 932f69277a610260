//! Helpers: run an exact check and report it.

use kirchhoff_proofs::exact::{Identity, IdentityOn, Space, Spatial, check_on};

/// Proves an SE(3) identity exactly at random points (panics with the verdict otherwise).
pub fn prove<I: Identity>(name: &str, seed: u64) {
    prove_on::<Spatial, I>(name, seed)
}

/// Proves an identity on the points of any [`Space`] exactly at random points.
pub fn prove_on<P: Space, I: IdentityOn<P>>(name: &str, seed: u64) {
    let v = check_on::<P, I>(seed);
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

/// Refutes a (printed) SE(3) identity: an exact counterexample at the first point, and at most
/// all.
pub fn refute<I: Identity>(name: &str, seed: u64) {
    refute_on::<Spatial, I>(&format!("{name} (as printed)"), seed)
}

/// Refutes an identity on the points of any [`Space`]: nonzero at some exact point.
pub fn refute_on<P: Space, I: IdentityOn<P>>(name: &str, seed: u64) {
    let v = check_on::<P, I>(seed);
    println!(
        "{name}: nonzero at {}/{} exact points",
        v.points - v.zero_at,
        v.points
    );
    assert!(
        v.zero_at < v.points,
        "{name} holds at every point: no counterexample"
    );
}
