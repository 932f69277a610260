//! # kirchhoff-sim
//!
//! The simulator built on [`kirchhoff_dynamics`]: the paper's scenario with every parameter in
//! one place, its planar and realistic variants, scenario files and run manifests, and sweeps
//! over sampled variations. The `kirchhoff` command (feature `cli`, on by default) runs them and
//! writes CSV, JSON and plots; everything it does is also a library call:
//!
//! ```
//! use kirchhoff_sim::scenario::Scenario;
//!
//! let mut s = Scenario::paper(); // the BlueROV2 Heavy on the helix, from the 1.5 rad attitude error
//! s.integrator.horizon = 2.0;
//! let run = s.build().unwrap(); // every parameter validated once, with typed errors
//! let samples = run.samples().unwrap();
//! assert_eq!(samples.len(), 201); // t = 0, every 10 ms, the horizon
//! // L_E does not increase on the ideal plant the theorem covers
//! assert!(samples.windows(2).all(|w| w[1].lyapunov <= w[0].lyapunov * (1.0 + 1e-9)));
//! ```
//!
//! | module | what | paper |
//! | --- | --- | --- |
//! | [`scenario`] | the paper's scenario (`bluerov2-helix`), every parameter in one place | `sec:simulation` |
//! | [`planar`] | CyberShip II along a figure-eight on SE(2) (`cybership2-figure-eight`) | |
//! | [`realistic`] | the paper's vehicle with thrusters, sampled control, noise and a current (`bluerov2-realistic`) | |
//! | [`record`] | what a run records of each sample: the CSV columns, the summary's numbers | |
//! | [`report`] | a run's summary as one struct, printed by the command and returned by Python | |
//! | [`config`] | scenario files (TOML) and run manifests (JSON), typed errors | |
//! | [`schema`] | what each field of a scenario file and a sweep spec means (units, allowed values) | |
//! | [`sweep`] | many runs over sampled variations, deterministic in `(seed, index)`, in shards | |
#![forbid(unsafe_code)]

/// The repository's README and guides, whose examples run as doctests.
#[cfg(doctest)]
mod guides {
    #[doc = include_str!("../../README.md")]
    struct Readme;
    #[doc = include_str!("../../docs/guide.md")]
    struct Guide;
    #[doc = include_str!("../../docs/cli.md")]
    struct Cli;
    #[doc = include_str!("../../docs/studies.md")]
    struct Studies;
    #[doc = include_str!("../../docs/embedding.md")]
    struct Embedding;
    #[doc = include_str!("../../docs/generator.md")]
    struct Generator;
    #[doc = include_str!("../../docs/performance.md")]
    struct Performance;
    #[doc = include_str!("../../docs/checking-the-paper.md")]
    struct CheckingThePaper;
}

pub mod config;
pub mod files;
pub mod planar;
pub mod realistic;
pub mod record;
pub mod report;
pub mod scenario;
pub mod schema;
pub mod stats;
pub mod sweep;

pub use kirchhoff_dynamics;
pub use kirchhoff_lie;
