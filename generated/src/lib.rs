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
//!
//! | `planar_law`, `planar_law_jacobian` | the planar vessel's law on SE(2) and its 3x6 Jacobian |
//!
//! `control_law` also comes in lanes form, `f64x2`, `f64x4`, `f64x8`, `f32x2`, `f32x4`,
//! `f32x8`: several states at once, each scalar a `Lanes` (structure of arrays), bit for bit the
//! scalar function per lane (`TrackingArgs::from_lanes` packs the states).
//!
//! Each function's documentation states its operation count. To read the code, see
//! `generated/export/kirchhoff_generated_f64.rs` in the repository (kept current by a test), or
//! run `cargo run -p kirchhoff-generated-functions -- export --scalar f64 --out DIR`, which writes it anew.
#![no_std]
#![forbid(unsafe_code)]

include!(concat!(env!("OUT_DIR"), "/generated.rs"));
