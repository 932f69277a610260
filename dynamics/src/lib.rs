//! # kirchhoff-dynamics
//!
//! The submersible model, the equivariant error, the tracking controller and the simulator of
//! Hampsey, van Goor, Banavar and Mahony, *Tracking Control for a Dynamic Model of an Underwater
//! Submersible* (IFAC 2026), built on [`kirchhoff_lie`], with the corrections of the project's
//! math notes (the errata are tested in `kirchhoff-proofs`).
//!
//! | module | what | paper |
//! | --- | --- | --- |
//! | [`inertia`] | `𝕀 = [[J, D], [Dᵀ, M]]`, validated SPD | `sec:dynamics_sub` |
//! | [`model`] | Lie–Poisson / Kirchhoff equations, optional damping, current, disturbance | `eq:se3_dynamics` |
//! | [`vehicle`] | BlueROV2 Heavy preset | `sec:simulation` |
//! | [`trajectory`] | desired trajectories, helix, pose curves, consistency check | |
//! | [`error`] | the equivariant error and its Lie–Poisson error system | `eq:err_def` … `eq:err_dynamics` |
//! | [`gains`] | validated gains | the theorem |
//! | [`controller`] | the tracking law (generic and SE(3) components), Lyapunov function | `eq:tau_input`, `eq:f_input` |
//! | [`integrator`] | RKMK4 and the embedded RKMK 5(4) (Dormand–Prince) on `G × g*` | |
//! | [`sim`] | closed loop, fixed-step and error-controlled drivers | |
//! | [`scenario`] | the paper's scenario, every parameter in one place | `sec:simulation` |
//! | [`reference`] | the paper's component forms and other equal forms of the law, to check against | `eq:tau_input`, `eq:err_states`, … |
//! | `config` (feature `config`) | scenario files (TOML) and run manifests (JSON), typed errors | |
#![forbid(unsafe_code)]

#[cfg(feature = "config")]
pub mod config;
pub mod controller;
pub mod error;
pub mod gains;
pub mod inertia;
pub mod integrator;
pub mod model;
pub mod reference;
pub mod scenario;
pub mod sim;
pub mod trajectory;
pub mod validation;
pub mod vehicle;

pub use kirchhoff_lie;
