//! A pointing step over `Real`, declared for the generator: the attitude error through `log`,
//! the attitude a step ahead through `exp`, the thrust direction through a square root and the
//! heading through `atan2`; each branch of the library's `exp` and `log` is traced.
use kirchhoff_codegen::kirchhoff_lie::{LieGroup, Twist};
use kirchhoff_codegen::types::*;
use kirchhoff_codegen::{Function, Real, RealBody, arguments};

arguments! {
    /// The pointing step's inputs.
    pub struct PointingArgs {
        /// Attitude `R` (body to inertial).
        r: SO3,
        /// Desired attitude `R_d`.
        r_d: SO3,
        /// Body rate `ω` (rad/s).
        omega: Vector3,
        /// Step `h` (s).
        h: Scalar,
        /// Thrust `F` (N, inertial; not zero).
        f: Vector3,
    }
}

/// `(log(R_dᵀ R exp(h ω)), F/|F|, atan2(F₂, F₁))`: the attitude error a step ahead, the thrust
/// direction and its heading.
pub struct Pointing;

impl RealBody for Pointing {
    type Args<S: Real> = PointingArgs<S>;
    type Output<S: Real> = SVector<S, 7>;
    fn eval<S: Real>(a: &PointingArgs<S>) -> SVector<S, 7> {
        let ahead = a.r.compose(&SO3::exp(&Twist(a.omega * a.h)));
        let e = a.r_d.inverse().compose(&ahead).log().0;
        let b3 = a.f / a.f.dot(&a.f).sqrt();
        let heading = a.f[1].atan2(a.f[0]);
        SVector::<S, 7>::from_fn(|i, _| match i {
            0..=2 => e[i],
            3..=5 => b3[i - 3],
            _ => heading,
        })
    }
}

/// What to generate: the step, and the step with its Jacobian in `(δθ, ω)`.
pub fn functions() -> Vec<Function> {
    vec![
        Function::real::<Pointing>("pointing", "The pointing step."),
        Function::real::<Pointing>("pointing_jacobian", "The pointing step and its Jacobian.")
            .jacobian(&["r", "omega"]),
    ]
}
