//! An attitude PD law on SO(3), declared for the generator.
use kirchhoff_codegen::kirchhoff_lie::{LieGroup, skew_part_vee};
use kirchhoff_codegen::types::*;
use kirchhoff_codegen::{Body, Function, Scalar, arguments};

arguments! {
    /// The attitude law's inputs.
    pub struct AttitudeArgs {
        /// Attitude `R` (body to inertial).
        r: SO3,
        /// Body rate `ω` (rad/s).
        omega: Vector3,
        /// Desired attitude `R_d`.
        r_d: SO3,
        /// Stiffness `K` (diagonal, N m).
        k: Vector3,
        /// Damping `k_ω` (N m s).
        k_w: Scalar,
    }
}

/// `τ = -ℙ(K R_E)^∨ - k_ω ω` with the body-frame error `R_E = R_dᵀ R`.
pub struct AttitudeLaw;

impl Body for AttitudeLaw {
    type Args<S: Scalar> = AttitudeArgs<S>;
    type Output<S: Scalar> = Vector3<S>;
    fn eval<S: Scalar>(a: &AttitudeArgs<S>) -> Vector3<S> {
        let r_e = a.r_d.inverse().compose(&a.r);
        let k = Matrix3::from_diagonal(&a.k);
        -skew_part_vee(&(k * r_e.matrix())) - a.omega * a.k_w
    }
}

/// What to generate: the law, and the law with its Jacobian in `(δθ, ω)`.
pub fn functions() -> Vec<Function> {
    vec![
        Function::new::<AttitudeLaw>("attitude_law", "The attitude PD law."),
        Function::new::<AttitudeLaw>("attitude_law_jacobian", "The law and its Jacobian.")
            .jacobian(&["r", "omega"]),
    ]
}
