//! Equations as the paper prints them, where the print is wrong: kept only so that the errata
//! tests can refute them (`docs/errata.md`). Nothing outside the tests should call these.

use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_lie::{SE3, SE3Cotangent, Scalar, Wrench};

/// `eq:err_inputs` exactly as printed (without `x_d × f_E`): kept only to show that it does
/// not give `Ṗ_E = ad*_{U_E} P_E + W_E` (see the errata tests).
pub fn error_input_as_printed<S: Scalar>(
    x: &SE3Cotangent<S>,
    d: &Desired<SE3<S>, 6>,
    inertia: &Inertia<S, 6>,
    w: &Wrench<S, 6>,
) -> Wrench<S, 6> {
    let corrected = kirchhoff_dynamics::equal_forms::se3_error_input(x, d, inertia, w);
    let (te, fe) = corrected.split();
    Wrench::join(te - d.q.translation.cross(&fe), fe)
}
