//! # kirchhoff-dynamics
//!
//! Mechanical systems on Lie groups and their energy-based tracking control, after Hampsey, van
//! Goor, Banavar and Mahony, *Tracking Control for a Dynamic Model of an Underwater Submersible*
//! (IFAC 2026): the Lie–Poisson model on any group (the Kirchhoff equations of a submersible on
//! SE(3)), the equivariant error, the tracker, desired trajectories, Lie-group integrators and
//! the paper's simulation. The math is in the repository's `docs/math.md`; the corrections of the
//! printed equations in `docs/errata.md`, tested in `kirchhoff-proofs`.
//!
//! ## What to call
//!
//! A controller is a [`Tracker`](controller::Tracker) (an inertia and gains that give a
//! potential and a damping, [`TrackingGains`](controller::TrackingGains)); at each instant it
//! takes the state `(Q, P)` and a [`Desired`](tracking_error::Desired) sample `(Q_d, P_d, W_d)` and
//! returns the wrench:
//!
//! ```
//! use kirchhoff_dynamics::controller::SE3Tracker;
//! use kirchhoff_dynamics::gains::SE3Gains;
//! use kirchhoff_dynamics::trajectory::{Helix, Trajectory};
//! use kirchhoff_dynamics::vehicle;
//! use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
//! use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, SO3, Twist};
//!
//! let inertia = vehicle::bluerov2::inertia(); // BlueROV2 Heavy, with added mass
//! let k = |v: f64| Matrix3::identity() * v;
//! let gains = SE3Gains::new(k(400.0), k(20.0), k(20.0), k(40.0)).unwrap();
//! let tracker = SE3Tracker::new(inertia, gains);
//! let helix = Helix { radius: 2.0, rate: 0.2, climb_rate: 0.05, heading_offset: 1.5708 }
//!     .trajectory(&inertia);
//!
//! let d = helix.desired(0.0);
//! // the vehicle a little off the helix, at rest
//! let q = d.q.compose(&SE3::new(SO3::exp(&Twist(Vector3::new(0.0, 0.0, 0.1))), Vector3::zeros()));
//! let x = SE3Cotangent::new(q, Momentum::zero());
//! let w = tracker.wrench(&x, &d); // body-frame (τ, f)
//! let out = tracker.control(&x, &d); // the same wrench and the error state
//! assert_eq!(w, out.wrench);
//! // L_E > 0 away from the trajectory, and it does not increase: L̇_E = -dissipation ≤ 0
//! assert!(tracker.lyapunov(&out.error) > 0.0 && tracker.dissipation(&out.error) >= 0.0);
//! ```
//!
//! To simulate, put a plant ([`LiePoisson`](model::LiePoisson) on any group, or
//! [`Kirchhoff`](model::Kirchhoff) with damping, current and disturbances), the tracker and a
//! [`Trajectory`](trajectory::Trajectory) (for any group from a curve written once,
//! [`CurveTrajectory`](trajectory::CurveTrajectory)) into a [`ClosedLoop`](closed_loop::ClosedLoop) and
//! call [`simulate`](closed_loop::simulate) or [`simulate_adaptive`](closed_loop::simulate_adaptive). The forms
//! in [`equal_forms`] equal these and are there to check them against.
//!
//! | module | what | paper |
//! | --- | --- | --- |
//! | [`inertia`] | `𝕀`, validated symmetric positive definite; `[[J, D], [Dᵀ, M]]` on SE(3) | `sec:dynamics_sub` |
//! | [`model`] | Lie–Poisson equations on any group; Kirchhoff's with damping, current, disturbance | `eq:se3_dynamics` |
//! | [`vehicle`] | BlueROV2 Heavy (inertia, damping, thrusters) and CyberShip II presets; thruster sets | `sec:simulation` |
//! | [`trajectory`] | desired trajectories on any group, the helix, the consistency check | |
//! | [`tracking_error`] | the equivariant error and its Lie–Poisson error system | `eq:err_def` … `eq:err_dynamics` |
//! | [`gains`] | validated gains | the theorem |
//! | [`controller`] | the tracker on any group, the Lyapunov function | `eq:tau_input`, `eq:f_input` |
//! | [`integrator`] | RKMK4 and the embedded RKMK 5(4) (Dormand–Prince) on `G × g*` | |
//! | [`closed_loop`] | closed loop, fixed-step and error-controlled drivers, divergence | |
//! | [`equal_forms`] | the paper's component forms and other equal forms of the law, to check against | `eq:tau_input`, `eq:err_states`, … |
//! | [`body_frame`] | the body-frame (left-invariant) tracker, independent of the inertial origin | `eq:body_law`, `eq:body_lyapunov` |
//! | [`certified`] | the certified level `c*`, the certificate and its hypotheses | |
//! | [`restoring`] | weight and buoyancy: the restoring wrench, its advected form, the laws for it | `eq:restoring` |
//! | [`allocation`] | wrench to thrusts: clipped pseudo-inverse, weighted box least squares | |
//! | [`sampled`] | sampled-data control through thrusters: noise, delay, the disturbance observer, re-anchoring | |
//! | [`linearization`] | perturbations for dual-number Jacobians; linearised loops and their spectra (feature `study`) | |
//! | [`validation`] | typed parameter errors and the checks behind them | |
//! | `serde_matrix` (feature `serde`) | matrices as lists of rows in files | |
#![cfg_attr(not(feature = "std"), no_std)]
#![cfg_attr(docsrs, feature(doc_cfg))]
#![forbid(unsafe_code)]

pub mod allocation;
pub mod body_frame;
pub mod certified;
pub mod closed_loop;
pub mod controller;
pub mod equal_forms;
pub mod gains;
pub mod inertia;
pub mod integrator;
pub mod linearization;
pub mod model;
pub mod restoring;
pub mod sampled;
#[cfg(feature = "serde")]
pub mod serde_matrix;
pub mod tracking_error;
pub mod trajectory;
pub mod validation;
pub mod vehicle;

pub use kirchhoff_lie;
