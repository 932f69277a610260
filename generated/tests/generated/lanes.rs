//! The lanes form of `control_law`: lane `l` of every output is the scalar function of lane `l`
//! of the arguments, bit for bit, for 2, 4 and 8 lanes in f64 and f32.

use super::common::{Args, desired, state, tracker};
use kirchhoff_generated::{f32 as g32, f64 as g64};
use proptest::prelude::*;

macro_rules! check {
    ($m:ident, $s:ident, $ty:ty, $w:literal, $args:expr) => {{
        use kirchhoff_generated::$m as lanes;
        let states: [$s::TrackingArgs; $w] = core::array::from_fn(|l| {
            let st = $args[l].0.map(|x| x as $ty);
            $s::TrackingArgs::from_storage(&st)
        });
        let u = lanes::control_law(&lanes::TrackingArgs::from_lanes(&states));
        for (l, s) in states.iter().enumerate() {
            let one = $s::control_law(s);
            for i in 0..6 {
                prop_assert_eq!(
                    u[i].0[l].to_bits(),
                    one[i].to_bits(),
                    "lane {} output {}",
                    l,
                    i
                );
            }
        }
    }};
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn every_lane_is_the_scalar_function(v in proptest::collection::vec((state(), desired(), tracker()), 8)) {
        let args: Vec<Args> = v.iter().map(|(x, d, t)| Args::new(x, d, t)).collect();
        check!(f64x2, g64, f64, 2, args);
        check!(f64x4, g64, f64, 4, args);
        check!(f64x8, g64, f64, 8, args);
        check!(f32x2, g32, f32, 2, args);
        check!(f32x4, g32, f32, 4, args);
        check!(f32x8, g32, f32, 8, args);
    }
}
