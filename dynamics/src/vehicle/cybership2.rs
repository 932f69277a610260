//! CyberShip II, a 1:70 model of a supply ship (NTNU), as a planar vessel on `SE(2) ⋉ se(2)*`.
//!
//! Numbers from Skjetne, Smogeli and Fossen, *Modeling, Identification, and Adaptive Maneuvering
//! of CyberShip II: A Complete Design with Experiments* (IFAC CAMS 2004; also Modeling,
//! Identification and Control 25(1), 2004): mass `m = 23.8 kg`, yaw inertia `I_z = 1.76 kg m²`,
//! centre of gravity `x_g = 0.046 m` ahead of the origin, added mass `X_u̇ = -2.0`,
//! `Y_v̇ = -10.0`, `N_ṙ = -1.0` (`Y_ṙ = N_v̇ = 0`), linear damping `X_u = -0.72253`,
//! `Y_v = -0.88965`, `Y_r = -7.250`, `N_v = 0.03130`, `N_r = -1.900`; actuator limits 2 N surge,
//! 1.5 N sway, 1.5 N m yaw (fully actuated by a main propeller, a rudder and a bow thruster).
//! The quadratic and cubic damping terms of the identified model are not used here.
//!
//! Sign convention: Fossen's, `x` forward, `y` starboard, yaw `r` about `z` down; the
//! hydrodynamic derivatives are negative and enter as `M = M_RB - diag(X_u̇, Y_v̇, N_ṙ)` and
//! damping `-D ν` with `D = -[[X_u, 0, 0], [0, Y_v, Y_r], [0, N_v, N_r]]` on `ν = (u, v, r)`.
//! Kirchhoff orders twists rotation first, `(r, u, v)`: the matrices below are Fossen's with
//! rows and columns permuted. Fossen's rigid-body mass matrix about the origin,
//! `M_RB = [[m, 0, 0], [0, m, m x_g], [0, m x_g, I_z]]`, with the added mass, is the Kirchhoff
//! inertia: the planar Lie–Poisson equations then equal Fossen's `M ν̇ + C(ν) ν = τ` with the
//! Coriolis matrix of `m2c` (tested).

use crate::inertia::Inertia;
use kirchhoff_lie::nalgebra::Matrix3;

/// Mass `m` (kg).
pub const MASS: f64 = 23.8;
/// Yaw inertia about the centre of gravity's vertical through the origin, `I_z` (kg m²).
pub const I_Z: f64 = 1.76;
/// Centre of gravity ahead of the origin, `x_g` (m).
pub const X_G: f64 = 0.046;
/// Added mass `(-X_u̇, -Y_v̇, -N_ṙ)` (kg, kg, kg m²).
pub const ADDED_MASS: [f64; 3] = [2.0, 10.0, 1.0];
/// Fossen's linear damping derivatives `(X_u, Y_v, Y_r, N_v, N_r)`.
pub const DAMPING_DERIVATIVES: [f64; 5] = [-0.72253, -0.88965, -7.250, 0.03130, -1.900];
/// Actuator limits, rotation first: yaw (N m), surge, sway (N).
pub const WRENCH_LIMITS: [f64; 3] = [1.5, 2.0, 1.5];

/// The inertia, rotation first `(r, u, v)`:
/// `[[I_z - N_ṙ, 0, m x_g], [0, m - X_u̇, 0], [m x_g, 0, m - Y_v̇]]`.
///
/// # Panics
///
/// Never: the preset's matrix is symmetric positive definite (the crate's tests check it).
pub fn inertia() -> Inertia<f64, 3> {
    let c = MASS * X_G;
    Inertia::new(Matrix3::new(
        I_Z + ADDED_MASS[2],
        0.0,
        c,
        0.0,
        MASS + ADDED_MASS[0],
        0.0,
        c,
        0.0,
        MASS + ADDED_MASS[1],
    ))
    .expect("the CyberShip II inertia is symmetric positive definite")
}

/// The identified linear damping matrix `D`, rotation first (wrench `-D U`): Fossen's
/// `-[[X_u, 0, 0], [0, Y_v, Y_r], [0, N_v, N_r]]` permuted to `(r, u, v)`. It is not symmetric,
/// and its symmetric part is indefinite (the identified `Y_r` is large): at some combinations of
/// sway and yaw rate it adds energy. The identification is for forward motion;
/// [`diagonal_damping`] keeps only `X_u`, `Y_v`, `N_r`, which always dissipates.
pub fn linear_damping() -> Matrix3<f64> {
    let [xu, yv, yr, nv, nr] = DAMPING_DERIVATIVES;
    Matrix3::new(-nr, 0.0, -nv, 0.0, -xu, 0.0, -yr, 0.0, -yv)
}

/// The diagonal of [`linear_damping`]: `diag(-N_r, -X_u, -Y_v)`, positive definite.
pub fn diagonal_damping() -> Matrix3<f64> {
    Matrix3::from_diagonal(&linear_damping().diagonal())
}
