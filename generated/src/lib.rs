//! # kirchhoff-generated
//!
//! Unrolled, allocation-free Rust for embedded targets, produced at build time by
//! `kirchhoff-codegen` from the same generic code the rest of Kirchhoff runs (so it cannot drift
//! from it). `#![no_std]`, no `alloc`, no dependencies, no indexing, no possible panic: plain
//! arrays in, plain arrays out. [`f64`](mod@f64) and [`f32`](mod@f32) have the same functions:
//!
//! | function | computes |
//! | --- | --- |
//! | `control_law` | `u = (τ, f)` (`eq:tau_input`, `eq:f_input`) |
//! | `control_law_jacobian` | `u` and `∂u/∂(δθ, x, π, p)`, 6x12, `R exp(δθ^×)` |
//! | `lyapunov`, `lyapunov_gradient` | `L_E` and its gradient |
//! | `closed_loop`, `closed_loop_jacobian` | `(ω, R v, π̇, ṗ)` and its 12x12 Jacobian |
//! | `planar_law`, `planar_law_jacobian` | the planar vessel's law on SE(2) and its 3x6 Jacobian |
//!
//! `control_law` also comes in lanes form, `f64x2`, `f64x4`, `f64x8`, `f32x2`, `f32x4`,
//! `f32x8`: several states at once, each scalar a `Lanes` (structure of arrays), bit for bit the
//! scalar function per lane (`TrackingArgs::from_lanes` packs the states).
//!
//! ```
//! use kirchhoff_generated::f64::{LyapunovArgs, lyapunov};
//! let eye = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
//! let mut i_inv = [[0.0; 6]; 6];
//! for k in 0..6 {
//!     i_inv[k][k] = 0.5;
//! }
//! let on_track = LyapunovArgs {
//!     q: [0.0, 0.0, 0.0, 1.0], // [x, y, z, w]
//!     x: [1.0, 2.0, 3.0],
//!     pi: [0.1, 0.0, 0.0],
//!     p: [0.0, 0.4, 0.0],
//!     q_d: [0.0, 0.0, 0.0, 1.0],
//!     x_d: [1.0, 2.0, 3.0],
//!     pi_d: [0.1, 0.0, 0.0],
//!     p_d: [0.0, 0.4, 0.0],
//!     i_inv,
//!     k_rp: [400.0, 400.0, 400.0],
//!     k_xp: eye,
//! };
//! assert_eq!(lyapunov(&on_track), 0.0); // zero on the desired state
//! let off = LyapunovArgs { x: [1.0, 2.0, 4.0], ..on_track };
//! assert!(lyapunov(&off) > 0.0);
//! ```
//!
//! Each function's documentation states its operation count. To read the code, see
//! `generated/export/kirchhoff_generated_f64.rs` in the repository (kept current by a test), or
//! run `cargo run -p kirchhoff-generated-functions -- export --scalar f64 --out DIR`, which writes it anew.
#![no_std]
#![forbid(unsafe_code)]

include!(concat!(env!("OUT_DIR"), "/generated.rs"));
