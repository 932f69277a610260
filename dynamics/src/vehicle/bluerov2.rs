//! The BlueROV2 Heavy preset.
//!
//! Numbers from Wu, *6-DoF Modelling and Control of a Remotely Operated Vehicle* (Flinders
//! University, 2018), as used by the paper (section `sec:simulation`):
//! `J = 0.28 I₃` (rigid 0.16 + added 0.12), `D = (0, 0, 0.23)^×` (`m S(r_g)`, `m = 11.5 kg`,
//! centre of gravity 2 cm below the origin), `M = diag(17, 24.2, 26.07)` (`m + (5.5, 12.7, 14.57)`).
//!
//! Frame convention: Wu's body frame, `x` forward, `y` starboard, `z` down; the inertial frame
//! is likewise `z` down, so `D`'s sign is as printed. (In a `z`-up frame `D` flips sign.)

use crate::inertia::Inertia;
use crate::model::ModelTerms;
use crate::restoring::Restoring;
use crate::vehicle::thrusters::{Thruster, Thrusters};
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::skew;

/// `J = 0.28 I₃`.
pub const J: f64 = 0.28;
/// The coupling `D = d^×` with `d = (0, 0, 0.23)`.
pub const D_VECTOR: [f64; 3] = [0.0, 0.0, 0.23];
/// `M = diag(17, 24.2, 26.07)`.
pub const M: [f64; 3] = [17.0, 24.2, 26.07];

/// Wu's linear damping, rotation first: `(K_p, M_q, N_r, X_u, Y_v, Z_w)`.
pub const LINEAR_DAMPING: [f64; 6] = [0.07, 0.07, 0.07, 4.03, 6.22, 5.18];
/// Wu's quadratic damping, rotation first.
pub const QUADRATIC_DAMPING: [f64; 6] = [1.55, 1.55, 1.55, 18.18, 21.66, 36.99];

/// Wrench bounds implied by eight T200 thrusters at about ±40 N with Wu's allocation, rotation
/// first: roll, pitch, yaw (N m), surge, sway, heave (N).
pub const WRENCH_LIMITS: [f64; 6] = [44.5, 28.8, 30.2, 113.0, 113.0, 160.0];

/// The paper's inertia `[[J, D], [Dᵀ, M]]`.
///
/// # Panics
///
/// Never: the preset's blocks are symmetric positive definite (the crate's tests check it).
pub fn inertia() -> Inertia<f64, 6> {
    let d = skew(&Vector3::from(D_VECTOR));
    Inertia::from_blocks(
        Matrix3::identity() * J,
        d,
        Matrix3::from_diagonal(&Vector3::from(M)),
    )
    .expect("the BlueROV2 Heavy inertia is symmetric positive definite")
}

/// Wu's damping as optional model terms (the paper omits them).
pub fn damping() -> ModelTerms<f64> {
    ModelTerms {
        linear_damping: LINEAR_DAMPING,
        quadratic_damping: QUADRATIC_DAMPING,
        ..ModelTerms::default()
    }
}

/// Wu's weight `W = m g = 11.5 kg · 9.81 m/s²` (N).
pub const WEIGHT: f64 = 11.5 * 9.81;
/// Wu's buoyancy (N): 2 N above the weight, the vehicle slightly positively buoyant.
pub const BUOYANCY: f64 = WEIGHT + 2.0;
/// Wu's centre of gravity (m, body frame, `z` down): 2 cm below the origin, the same `r_g` that
/// gives the inertia's coupling `D = m S(r_g)`.
pub const CENTRE_OF_GRAVITY: [f64; 3] = [0.0, 0.0, 0.02];
/// Wu's centre of buoyancy: the body origin.
pub const CENTRE_OF_BUOYANCY: [f64; 3] = [0.0, 0.0, 0.0];

/// Wu's weight and buoyancy: `W = 112.8 N` at `r_g = (0, 0, 0.02)` m, `B = 114.8 N` at the
/// origin (body frame `x` forward, `y` starboard, `z` down), so `c = W r_g - B r_b =
/// (0, 0, 2.26)` N m: a righting moment of 2.26 N m/rad in roll and pitch, and a net 2 N
/// upwards. (The benchmark simulator of von Benzon et al. (2022) has another Heavy:
/// `m = 13.5 kg`, `∇ = 0.0134 m³`, `r_g = 0`, `r_b = (0, 0, -0.01)` m; give it as a scenario's
/// `model_terms.restoring` to fly it.)
pub fn restoring() -> Restoring<f64> {
    Restoring {
        weight: WEIGHT,
        buoyancy: BUOYANCY,
        centre_of_gravity: Vector3::from(CENTRE_OF_GRAVITY),
        centre_of_buoyancy: Vector3::from(CENTRE_OF_BUOYANCY),
    }
}

/// The T200's largest forward thrust at 16 V (N): 5.25 kgf, Blue Robotics' published
/// performance data.
pub const T200_FORWARD_16V: f64 = 5.25 * 9.80665;
/// The T200's largest reverse thrust at 16 V (N): 4.1 kgf.
pub const T200_REVERSE_16V: f64 = 4.1 * 9.80665;

/// The Heavy's eight T200 thrusters at 16 V (forward 51.5 N, reverse 40.2 N), instantaneous
/// response and no deadband (set `time_constant`, `deadband` for more).
///
/// Geometry from Wu (2018), as in the BlueROV2 benchmark simulator of von Benzon et al.
/// (*J. Mar. Sci. Eng.* 10, 1898, 2022), body frame `x` forward, `y` starboard, `z` down:
///
/// | thruster | where | position (m) | positive thrust along |
/// | --- | --- | --- | --- |
/// | T1 | front right, horizontal | (0.156, 0.111, 0.085) | (cos 45°, -sin 45°, 0) |
/// | T2 | front left, horizontal | (0.156, -0.111, 0.085) | (cos 45°, sin 45°, 0) |
/// | T3 | rear right, horizontal | (-0.156, 0.111, 0.085) | (-cos 45°, -sin 45°, 0) |
/// | T4 | rear left, horizontal | (-0.156, -0.111, 0.085) | (-cos 45°, sin 45°, 0) |
/// | T5 | front right, vertical | (0.120, 0.218, 0) | (0, 0, -1), up |
/// | T6 | front left, vertical | (0.120, -0.218, 0) | (0, 0, -1) |
/// | T7 | rear right, vertical | (-0.120, 0.218, 0) | (0, 0, -1) |
/// | T8 | rear left, vertical | (-0.120, -0.218, 0) | (0, 0, -1) |
///
/// The numbering and the sign of positive thrust are this crate's (the forward direction of a
/// T200 is the stronger one). At ±40 N per thruster the single-axis capabilities are the
/// published [`WRENCH_LIMITS`] (tested).
pub fn thrusters() -> Thrusters<8> {
    let c = core::f64::consts::FRAC_1_SQRT_2;
    let t = |position: [f64; 3], direction: [f64; 3]| Thruster {
        position,
        direction,
        max_forward: T200_FORWARD_16V,
        max_reverse: T200_REVERSE_16V,
    };
    Thrusters {
        thrusters: [
            t([0.156, 0.111, 0.085], [c, -c, 0.0]),
            t([0.156, -0.111, 0.085], [c, c, 0.0]),
            t([-0.156, 0.111, 0.085], [-c, -c, 0.0]),
            t([-0.156, -0.111, 0.085], [-c, c, 0.0]),
            t([0.120, 0.218, 0.0], [0.0, 0.0, -1.0]),
            t([0.120, -0.218, 0.0], [0.0, 0.0, -1.0]),
            t([-0.120, 0.218, 0.0], [0.0, 0.0, -1.0]),
            t([-0.120, -0.218, 0.0], [0.0, 0.0, -1.0]),
        ],
        time_constant: 0.0,
        deadband: 0.0,
    }
}
