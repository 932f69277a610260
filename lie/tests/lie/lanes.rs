//! `Lanes`: every group operation over `Lanes<f64, L>` equals, lane by lane and bit for bit, the
//! operation over `f64`, for every group (`Pack` round trips included), at widths 1, 3 and 4;
//! `cast` is exact for lanes and dual numbers.

use kirchhoff_lie::testing::GroupUnderTest;
use kirchhoff_lie::{Lanes, LieGroup, Momentum, Pack, SE2, SE3, SO2, SO3, Twist};
use proptest::prelude::*;

/// Bit patterns, so that `-0.0` and `0.0` differ and a NaN equals itself.
fn bits<G: GroupUnderTest<N>, const N: usize>(g: &G) -> Vec<u64>
where
    G::Scalar: kirchhoff_lie::Real,
{
    g.coords().iter().map(|x| x.to_bits()).collect()
}
fn vbits<const N: usize>(v: &kirchhoff_lie::nalgebra::SVector<f64, N>) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// The operations of `L` elements at once against each alone.
fn check<G, const N: usize, const L: usize>(
    a: [G; L],
    b: [G; L],
    u: [Twist<f64, N>; L],
    p: [Momentum<f64, N>; L],
) -> Result<(), TestCaseError>
where
    G: GroupUnderTest<N, Scalar = f64> + Pack<L>,
    G::Packed: LieGroup<N, Scalar = Lanes<f64, L>>,
{
    let (pa, pb) = (G::pack(&a), G::pack(&b));
    let (pu, pp) = (Twist::pack(&u), Momentum::pack(&p));
    let ab = pa.compose(&pb);
    let inv = pa.inverse();
    let ad = pa.adjoint(&pu);
    let coad = pa.coadjoint(&pp);
    let bracket = G::Packed::bracket(&pu, &pu.map_lanes_reversed());
    let star = G::Packed::coad(&pu, &pp);
    for l in 0..L {
        prop_assert_eq!(bits(&G::unpack(&pa, l)), bits(&a[l]), "pack round trip");
        prop_assert_eq!(
            bits(&G::unpack(&ab, l)),
            bits(&a[l].compose(&b[l])),
            "compose"
        );
        prop_assert_eq!(bits(&G::unpack(&inv, l)), bits(&a[l].inverse()), "inverse");
        prop_assert_eq!(
            vbits(&Twist::unpack(&ad, l).0),
            vbits(&a[l].adjoint(&u[l]).0),
            "Ad"
        );
        prop_assert_eq!(
            vbits(&Momentum::unpack(&coad, l).0),
            vbits(&a[l].coadjoint(&p[l]).0),
            "Ad*"
        );
        prop_assert_eq!(
            vbits(&Twist::unpack(&bracket, l).0),
            vbits(&G::bracket(&u[l], &u[L - 1 - l]).0),
            "ad"
        );
        prop_assert_eq!(
            vbits(&Momentum::unpack(&star, l).0),
            vbits(&G::coad(&u[l], &p[l]).0),
            "ad*"
        );
    }
    Ok(())
}

/// Lane `l` of the result is lane `L - 1 - l` of the input (so that lanes differ in a bracket).
trait Reversed {
    fn map_lanes_reversed(&self) -> Self;
}
impl<const N: usize, const L: usize> Reversed for Twist<Lanes<f64, L>, N> {
    fn map_lanes_reversed(&self) -> Self {
        Twist(self.0.map(|x| Lanes::from_fn(|l| x.lane(L - 1 - l))))
    }
}

/// Two elements, a twist and a momentum per lane.
type Case<G, const N: usize, const L: usize> =
    ([G; L], [G; L], [Twist<f64, N>; L], [Momentum<f64, N>; L]);

fn elements<G: GroupUnderTest<N, Scalar = f64>, const N: usize, const L: usize>()
-> impl Strategy<Value = Case<G, N, L>> {
    let g = || proptest::array::uniform::<_, L>(G::elements());
    let t = || proptest::array::uniform::<_, L>(G::tangents());
    (g(), g(), t(), t()).prop_map(|(a, b, u, p)| (a, b, u, p.map(|v| Momentum(v.0))))
}

macro_rules! lanes_tests {
    ($($name:ident: $g:ty, $n:literal;)*) => {$(
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(64))]
            #[test]
            fn $name(
                (a, b, u, p) in elements::<$g, $n, 3>(),
                (a4, b4, u4, p4) in elements::<$g, $n, 4>(),
                (a1, b1, u1, p1) in elements::<$g, $n, 1>(),
            ) {
                check::<$g, $n, 3>(a, b, u, p)?;
                check::<$g, $n, 4>(a4, b4, u4, p4)?;
                check::<$g, $n, 1>(a1, b1, u1, p1)?;
            }
        }
    )*};
}
lanes_tests! {
    so2_operations_lane_by_lane: SO2<f64>, 1;
    se2_operations_lane_by_lane: SE2<f64>, 3;
    so3_operations_lane_by_lane: SO3<f64>, 3;
    se3_operations_lane_by_lane: SE3<f64>, 6;
}

#[test]
fn lanes_arithmetic_is_element_wise() {
    use kirchhoff_lie::Scalar;
    use num_traits::Zero;
    let a = Lanes([1.5, -0.0, 3.0]);
    let b = Lanes([2.0, 4.0, 0.0]);
    assert_eq!((a + b).0, [3.5, 4.0, 3.0]);
    assert_eq!((a - b).0, [-0.5, -4.0, 3.0]);
    assert_eq!((a * b).0, [3.0, -0.0, 0.0]);
    let q = (a / b).0;
    assert_eq!(q[..2], [0.75, -0.0]);
    assert_eq!(q[2], f64::INFINITY);
    assert_eq!((-a).0[1].to_bits(), 0.0f64.to_bits());
    assert_eq!(Lanes::<f64, 3>::ratio(1, 3).0, [1.0 / 3.0; 3]);
    assert!(Lanes::<f64, 2>::zero().is_zero());
    assert!(!Lanes([0.0, 1e-300]).is_zero());
}

proptest! {
    /// `cast` to lanes puts the same value in every lane, bit for bit (as `Pack` of copies),
    /// and to dual numbers gives constants of the same value.
    #[test]
    fn cast_is_exact_for_lanes_and_dual_numbers(
        g in SE3::<f64>::elements(),
        h in SE2::<f64>::elements(),
        u in SE3::<f64>::tangents(),
    ) {
        prop_assert_eq!(g.cast::<Lanes<f64, 3>>(), SE3::pack(&[g; 3]));
        prop_assert_eq!(h.cast::<Lanes<f64, 2>>(), SE2::pack(&[h; 2]));
        prop_assert_eq!(u.cast::<Lanes<f64, 4>>(), Twist::pack(&[u; 4]));
        let d = g.cast::<kirchhoff_lie::Dual<f64>>();
        prop_assert!(d.rotation.matrix().iter().zip(g.rotation.matrix().iter()).all(|(a, b)| a.re.to_bits() == b.to_bits() && a.du == 0.0));
        prop_assert!(d.translation.iter().zip(g.translation.iter()).all(|(a, b)| a.re.to_bits() == b.to_bits() && a.du == 0.0));
    }
}
