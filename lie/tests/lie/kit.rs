//! Every group of the crate through the test kit (`kirchhoff_lie::testing`), in f64 and f32:
//! the same one call a user makes for a group of their own.

use kirchhoff_lie::testing::{test_group_axioms, test_suite};
use kirchhoff_lie::{SE2, SE2Cotangent, SE3, SE3Cotangent, SO2, SO2Cotangent, SO3, SO3Cotangent};

/// Cases per group (`PROPTEST_CASES` overrides, as for the rest of the suite).
fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(256)
}

macro_rules! kit {
    ($name:ident, $s:ty) => {
        mod $name {
            use super::*;
            #[test]
            fn so2() {
                test_suite::<SO2<$s>, 1>(cases());
            }
            #[test]
            fn se2() {
                test_suite::<SE2<$s>, 3>(cases());
            }
            #[test]
            fn so3() {
                test_suite::<SO3<$s>, 3>(cases());
            }
            #[test]
            fn se3() {
                test_suite::<SE3<$s>, 6>(cases());
            }
            #[test]
            fn cotangents() {
                test_group_axioms::<SO2Cotangent<$s>, 2>(cases());
                test_group_axioms::<SE2Cotangent<$s>, 6>(cases());
                test_group_axioms::<SO3Cotangent<$s>, 6>(cases());
                test_group_axioms::<SE3Cotangent<$s>, 12>(cases());
            }
        }
    };
}

kit!(f64_kit, f64);
kit!(f32_kit, f32);
